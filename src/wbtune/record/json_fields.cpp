#include "wbtune/record/json_fields.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/io/atomic_file.hpp"

#include <cmath>
#include <fstream>
#include <limits>

namespace wbtune::record {

nlohmann::json read_json_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error("cannot open " + file.string());
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's message carries "at line L, column C".
    throw Error(file.string() + ": malformed JSON: " + e.what());
  }
}

nlohmann::json parse_json_text(const std::string& text, const std::string& where) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(where + ": not JSON (" + e.what() + ")");
  }
}

void write_json_file(const std::filesystem::path& file, const nlohmann::json& j) {
  io::write_file_atomically(file.string(), j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

JsonFields::JsonFields(const nlohmann::json& object, std::string where, std::string path)
    : object_(&object), where_(std::move(where)), path_(std::move(path)) {
  if (!object.is_object())
    throw Error(where_ + ": " + (path_.empty() ? std::string("the top level") : "field '" + path_ + "'") +
                " must be a JSON object, got " + object.dump());
}

std::string JsonFields::field_name(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool JsonFields::has(std::string_view key) const {
  const auto it = object_->find(key);
  return it != object_->end() && !it->is_null();
}

bool JsonFields::contains(std::string_view key) const { return object_->find(key) != object_->end(); }

std::optional<double> JsonFields::nullable_number(std::string_view key) const {
  if (!contains(key)) throw Error(where_ + ": missing field '" + field_name(key) + "'");
  return optional_number(key);
}

const nlohmann::json& JsonFields::required(std::string_view key) const {
  const auto it = object_->find(key);
  if (it == object_->end() || it->is_null())
    throw Error(where_ + ": missing field '" + field_name(key) + "'");
  return *it;
}

void JsonFields::fail(std::string_view key, std::string_view expected, const nlohmann::json& got) const {
  std::string shown = got.dump();
  if (shown.size() > 80) shown = shown.substr(0, 77) + "...";
  throw Error(where_ + ": field '" + field_name(key) + "' must be " + std::string(expected) + ", got " + shown);
}

double JsonFields::number(std::string_view key) const {
  const nlohmann::json& value = required(key);
  if (!value.is_number()) fail(key, "a number", value);
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(key, "a finite number", value);
  return x;
}

std::optional<double> JsonFields::optional_number(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return number(key);
}

int JsonFields::integer(std::string_view key) const {
  const nlohmann::json& value = required(key);
  if (!value.is_number_integer() || value.get<long long>() < std::numeric_limits<int>::min() ||
      value.get<long long>() > std::numeric_limits<int>::max())
    fail(key, "an integer", value);
  return value.get<int>();
}

std::uint64_t JsonFields::unsigned_integer(std::string_view key) const {
  const nlohmann::json& value = required(key);
  if (!value.is_number_integer() || (!value.is_number_unsigned() && value.get<long long>() < 0))
    fail(key, "a whole number >= 0", value);
  return value.get<std::uint64_t>();
}

std::optional<int> JsonFields::optional_integer(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return integer(key);
}

bool JsonFields::boolean(std::string_view key) const {
  const nlohmann::json& value = required(key);
  if (!value.is_boolean()) fail(key, "true or false", value);
  return value.get<bool>();
}

std::optional<bool> JsonFields::optional_boolean(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return boolean(key);
}

std::string JsonFields::string(std::string_view key) const {
  const nlohmann::json& value = required(key);
  if (!value.is_string()) fail(key, "a string", value);
  return value.get<std::string>();
}

std::optional<std::string> JsonFields::optional_string(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return string(key);
}

std::vector<double> JsonFields::numbers(std::string_view key) const {
  const nlohmann::json& value = required(key);
  if (!value.is_array()) fail(key, "an array of numbers", value);
  std::vector<double> out;
  out.reserve(value.size());
  for (const nlohmann::json& x : value) {
    if (!x.is_number() || !std::isfinite(x.get<double>())) fail(key, "an array of finite numbers", value);
    out.push_back(x.get<double>());
  }
  return out;
}

std::vector<std::string> JsonFields::strings(std::string_view key) const {
  const nlohmann::json& value = required(key);
  if (!value.is_array()) fail(key, "an array of strings", value);
  std::vector<std::string> out;
  for (const nlohmann::json& x : value) {
    if (!x.is_string()) fail(key, "an array of strings", value);
    out.push_back(x.get<std::string>());
  }
  return out;
}

std::vector<std::vector<double>> JsonFields::matrix(std::string_view key) const {
  const nlohmann::json& value = required(key);
  if (!value.is_array() || value.empty()) fail(key, "a non-empty array of arrays of numbers", value);
  std::vector<std::vector<double>> rows;
  for (const nlohmann::json& row : value) {
    if (!row.is_array()) fail(key, "an array of arrays of numbers", value);
    std::vector<double> numbers;
    for (const nlohmann::json& x : row) {
      if (!x.is_number() || !std::isfinite(x.get<double>())) fail(key, "an array of arrays of finite numbers", row);
      numbers.push_back(x.get<double>());
    }
    if (!rows.empty() && numbers.size() != rows.front().size())
      throw Error(where_ + ": field '" + field_name(key) + "' has rows of different lengths (" +
                  std::to_string(rows.front().size()) + " and " + std::to_string(numbers.size()) + ")");
    rows.push_back(std::move(numbers));
  }
  return rows;
}

JsonFields JsonFields::object(std::string_view key) const {
  return JsonFields(required(key), where_, field_name(key));
}

std::optional<JsonFields> JsonFields::optional_object(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return object(key);
}

}  // namespace wbtune::record
