#pragma once
// Typed access to the fields of one JSON object read from a results file. Every failure names
// where the object came from (file, line) and the dotted field path, so a user can fix the file.
// Also the one way a whole results JSON file is read (read_json_file) and written
// (write_json_file, replaced at once), shared by the records of record/.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wbtune::record {

// (Kept in record/, below report/ and optim/, so that the trials.jsonl reader of trial_record.hpp
// shares it with report/.)

// Parses a whole JSON file; a syntax error names the file, line and column.
nlohmann::json read_json_file(const std::filesystem::path& file);

// Parses `text`, one JSON value (a line of a .jsonl file, a work item sent to a worker); a
// syntax error is an Error "WHERE: not JSON (...)".
nlohmann::json parse_json_text(const std::string& text, const std::string& where);

// Writes `j` as a results file is written (two-space indent, keys sorted, a newline at the end;
// text that is not UTF-8, a scenario's name, with replacement characters rather than an
// exception), replacing FILE at once (io/atomic_file.hpp). The one writer of summary.json,
// surrogate.json and run.json.
void write_json_file(const std::filesystem::path& file, const nlohmann::json& j);

class JsonFields {
 public:
  // `where` names the source for messages, e.g. "/r/summary.json" or "/r/trials.jsonl line 4".
  JsonFields(const nlohmann::json& object, std::string where, std::string path = "");

  // Present and not null.
  bool has(std::string_view key) const;
  // Present, null or not.
  bool contains(std::string_view key) const;

  double number(std::string_view key) const;
  std::optional<double> optional_number(std::string_view key) const;
  // Required key whose value is a number or null (JSON's form of NaN): nullopt for null.
  std::optional<double> nullable_number(std::string_view key) const;
  int integer(std::string_view key) const;
  std::optional<int> optional_integer(std::string_view key) const;
  // A whole number in [0, 2^64) (a seed).
  std::uint64_t unsigned_integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  std::optional<bool> optional_boolean(std::string_view key) const;
  std::string string(std::string_view key) const;
  std::optional<std::string> optional_string(std::string_view key) const;
  std::vector<double> numbers(std::string_view key) const;
  std::vector<std::string> strings(std::string_view key) const;
  // Array of equally long arrays of numbers.
  std::vector<std::vector<double>> matrix(std::string_view key) const;
  JsonFields object(std::string_view key) const;
  std::optional<JsonFields> optional_object(std::string_view key) const;

  const nlohmann::json& json() const { return *object_; }
  const std::string& where() const { return where_; }
  std::string field_name(std::string_view key) const;

 private:
  const nlohmann::json& required(std::string_view key) const;
  [[noreturn]] void fail(std::string_view key, std::string_view expected, const nlohmann::json& got) const;

  const nlohmann::json* object_;
  std::string where_;
  std::string path_;
};

}  // namespace wbtune::record
