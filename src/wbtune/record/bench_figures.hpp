#pragma once
// The figures a benchmark prints (`wbtune bench ...`): one value per name, a number, a whole
// number, a flag, a text or null (a figure that could not be measured, e.g. no success). With
// --json they are one JSON object on the very last line, names sorted, so scripts read them with
// `tail -n 1`; otherwise one "  name = value" line each, values in their JSON spelling.
// from_json_line reads such a line back (flat objects only); a nested value, or a line that is
// not a JSON object, throws wbtune::Error naming the figure.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>

namespace wbtune::record {

class BenchFigures {
 public:
  using Value = std::variant<std::monostate, bool, std::int64_t, double, std::string>;

  void set(const std::string& name, double value) { values_[name] = value; }
  void set(const std::string& name, std::int64_t value) { values_[name] = value; }
  void set(const std::string& name, int value) { values_[name] = std::int64_t{value}; }
  void set(const std::string& name, long long value) { values_[name] = std::int64_t(value); }
  void set(const std::string& name, std::size_t value) { values_[name] = static_cast<std::int64_t>(value); }
  void set(const std::string& name, bool value) { values_[name] = value; }
  void set(const std::string& name, std::string value) { values_[name] = std::move(value); }
  void set(const std::string& name, const char* value) { values_[name] = std::string(value); }
  // Null when the figure has no value.
  void set(const std::string& name, const std::optional<double>& value) {
    if (value) set(name, *value); else values_[name] = std::monostate{};
  }

  const std::map<std::string, Value>& values() const { return values_; }
  bool operator==(const BenchFigures&) const = default;

  std::string json_line() const;  // without the newline
  std::string text() const;       // "  name = value\n" per figure
  static BenchFigures from_json_line(const std::string& line);

 private:
  std::map<std::string, Value> values_;
};

}  // namespace wbtune::record
