#pragma once
// One exception type for every user-facing failure: the message alone must tell the user
// what was wrong (file, field, value, what was expected), so callers print what() and exit.
#include <stdexcept>
#include <string>

namespace wbtune {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wbtune
