#pragma once
// Text for messages, defined once: numbers as the user wrote them, lists joined with commas,
// and enum <-> name tables. Used by every module's error messages and logs.
//   number_text(0.1)  -> "0.1", number_text(-1e-9) -> "-1e-09" (12 significant digits; unlike
//                        std::to_string, which prints -1e-9 as "-0.000000")
//   joined({"a", "b"}) -> "a, b"; joined(tasks, [](const T& t) { return t.name; }) -> "x, y"
//   EnumNames<E>{{E::x, "x"}, ...}: name(E::x) -> "x", value("x") -> E::x (nothing when unknown),
//                        parse("w", "bo: kernel") -> throws Error "bo: kernel 'w' is unknown;
//                        expected x, y or z"; choices() -> "x, y or z".
#include "wbtune/common/error.hpp"

#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wbtune {

inline std::string number_text(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

// The items' text (anything streamable) separated by `separator`.
template <class Range>
std::string joined(const Range& items, std::string_view separator = ", ") {
  std::ostringstream out;
  bool first = true;
  for (const auto& item : items) {
    if (!first) out << separator;
    out << item;
    first = false;
  }
  return out.str();
}
// The same with each item passed through `project` first (e.g. a member's name). Written as a
// loop, not with std::views: clang 14, which builds the fuzzer, rejects libstdc++ 12's ranges.
template <class Range, class Projection>
std::string joined(const Range& items, Projection project, std::string_view separator = ", ") {
  std::ostringstream out;
  bool first = true;
  for (const auto& item : items) {
    if (!first) out << separator;
    out << project(item);
    first = false;
  }
  return out.str();
}
inline std::string joined(std::initializer_list<std::string_view> items, std::string_view separator = ", ") {
  return joined<std::initializer_list<std::string_view>>(items, separator);
}

template <class Enum>
class EnumNames {
 public:
  EnumNames(std::initializer_list<std::pair<Enum, const char*>> table) : table_(table) {}
  std::string name(Enum value) const {
    for (const auto& [v, n] : table_)
      if (v == value) return n;
    return "unknown (" + std::to_string(static_cast<long long>(value)) + ")";
  }
  std::optional<Enum> value(std::string_view name) const {
    for (const auto& [v, n] : table_)
      if (name == n) return v;
    return std::nullopt;
  }
  std::vector<std::string> list() const {
    std::vector<std::string> out;
    for (const auto& entry : table_) out.emplace_back(entry.second);
    return out;
  }
  std::string names() const { return joined(list()); }
  // "a, b or c".
  std::string choices() const {
    std::vector<std::string> all = list();
    if (all.size() < 2) return joined(all);
    const std::string last = all.back();
    all.pop_back();
    return joined(all) + " or " + last;
  }
  // The value named `name`; throws Error("<what> '<name>' is unknown; expected a, b or c").
  Enum parse(std::string_view name, const std::string& what) const {
    if (const auto v = value(name)) return *v;
    throw Error(what + " '" + std::string(name) + "' is unknown; expected " + choices());
  }

 private:
  std::vector<std::pair<Enum, const char*>> table_;
};

}  // namespace wbtune
