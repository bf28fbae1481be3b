#pragma once
// Numbers in cost error messages: 12 significant digits, so the user sees the value they gave.
#include <sstream>
#include <string>

namespace wbtune::cost {

inline std::string number_text(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

}  // namespace wbtune::cost
