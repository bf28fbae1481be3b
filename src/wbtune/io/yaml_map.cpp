#include "wbtune/io/yaml_map.hpp"

#include "wbtune/common/text.hpp"
#include "wbtune/io/checked_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace wbtune::io {

namespace {

std::string describe(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

std::string not_a_regular_file(const std::string& path) {
  const std::string kind = file_kind(path, LinkPolicy::Follow);
  return kind.empty() ? "" : "is " + kind;
}

void reject_duplicate_keys(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& item : node) {
    if (!item.first.IsScalar()) continue;  // key_text() reports it when it is read
    const std::string key = item.first.Scalar();
    const int line = item.first.Mark().line + 1;
    const auto [at, fresh] = first_line.emplace(key, line);
    if (!fresh) {
      std::ostringstream out;
      out << file << ":" << line << ": " << (path.empty() ? "" : path + ".") << key << ": duplicate key '" << key
          << "' (first given at line " << at->second << "; a key may appear once in a mapping)";
      throw Error(out.str());
    }
  }
}

YamlMap YamlMap::load_file(const std::string& path) {
  // A directory, a device or a named pipe is refused before it is opened (a pipe would block).
  if (const std::string what = not_a_regular_file(path); !what.empty())
    throw Error(path + ": " + what + ", expected a YAML file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file" + (errno ? " (" + std::string(std::strerror(errno)) + ")" : std::string()));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path + ": cannot read the file");
  return parse(text.str(), path);
}

YamlMap YamlMap::parse(const std::string& text, const std::string& display_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const std::string at =
        e.mark.is_null() ? "" : ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    throw Error(display_name + at + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap())
    throw Error(display_name + ": expected a mapping of keys at the top level, got " + describe(root));
  return YamlMap(root, display_name, "");
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), used_(std::make_shared<std::set<std::string>>()) {
  if (!node_.IsMap()) throw Error(where() + "expected a mapping, got " + describe(node_));
  reject_duplicate_keys(node_, file_, path_);
}

std::string YamlMap::where(const std::string& key) const {
  YAML::Mark mark = node_.Mark();
  if (!key.empty() && node_[key]) mark = node_[key].Mark();
  std::ostringstream out;
  out << file_;
  if (mark.line >= 0) out << ":" << mark.line + 1;
  out << ": ";
  std::string name = path_;
  if (!key.empty()) name += (name.empty() ? "" : ".") + key;
  if (!name.empty()) out << name << ": ";
  return out.str();
}

void YamlMap::fail(const std::string& key, const std::string& problem) const { throw Error(where(key) + problem); }

bool YamlMap::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlMap::required(const std::string& key) const {
  used_->insert(key);
  YAML::Node value = node_[key];
  if (!value) fail("", "missing required key '" + key + "'");
  if (value.IsNull()) fail(key, "has no value");
  return value;
}

double YamlMap::to_number(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(key, "expected a number, got " + describe(node));
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got " + describe(node));
  }
  if (!std::isfinite(value)) fail(key, "expected a finite number, got " + describe(node));
  return value;
}

std::string YamlMap::text(const std::string& key) const {
  YAML::Node value = required(key);
  if (!value.IsScalar()) fail(key, "expected a text value, got " + describe(value));
  return value.Scalar();
}

std::string YamlMap::text_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : (used_->insert(key), fallback);
}

double YamlMap::number(const std::string& key) const { return to_number(required(key), key); }

double YamlMap::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : (used_->insert(key), fallback);
}

double YamlMap::positive(const std::string& key) const {
  const double value = number(key);
  if (!(value > 0.0)) fail(key, "expected a number > 0, got " + number_text(value));
  return value;
}

double YamlMap::positive_or(const std::string& key, double fallback) const {
  return has(key) ? positive(key) : (used_->insert(key), fallback);
}

int YamlMap::integer(const std::string& key) const {
  const double value = number(key);
  if (value != std::floor(value) || std::abs(value) > 1e9)
    fail(key, "expected a whole number, got " + describe(node_[key]));
  return static_cast<int>(value);
}

int YamlMap::integer_or(const std::string& key, int fallback) const {
  return has(key) ? integer(key) : (used_->insert(key), fallback);
}

bool YamlMap::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) {
    used_->insert(key);
    return fallback;
  }
  YAML::Node value = required(key);
  try {
    if (value.IsScalar()) return value.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail(key, "expected true or false, got " + describe(value));
}

Eigen::VectorXd YamlMap::vector(const std::string& key, int size) const {
  YAML::Node value = required(key);
  if (value.IsScalar() && size <= 1) return Eigen::VectorXd::Constant(1, to_number(value, key));
  if (!value.IsSequence()) fail(key, "expected a list of numbers, got " + describe(value));
  if (size >= 0 && static_cast<int>(value.size()) != size)
    fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(value.size()));
  if (value.size() == 0) fail(key, "expected a non-empty list of numbers");
  Eigen::VectorXd out(static_cast<Eigen::Index>(value.size()));
  for (std::size_t i = 0; i < value.size(); ++i)
    out(static_cast<Eigen::Index>(i)) = to_number(value[i], key + "[" + std::to_string(i) + "]");
  return out;
}

std::vector<std::string> YamlMap::texts(const std::string& key) const {
  YAML::Node value = required(key);
  if (!value.IsSequence()) fail(key, "expected a list of names, got " + describe(value));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!value[i].IsScalar()) fail(key, "entry " + std::to_string(i) + " is not a name");
    out.push_back(value[i].Scalar());
  }
  return out;
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& choices) const {
  const std::string value = text(key);
  for (const auto& c : choices)
    if (c == value) return value;
  fail(key, "unknown value '" + value + "' (expected one of: " + joined(choices) + ")");
}

std::string YamlMap::choice_or(const std::string& key, const std::vector<std::string>& choices,
                               const std::string& fallback) const {
  return has(key) ? choice(key, choices) : (used_->insert(key), fallback);
}

YamlMap YamlMap::map(const std::string& key) const {
  YAML::Node value = required(key);
  if (!value.IsMap()) fail(key, "expected a mapping, got " + describe(value));
  return YamlMap(value, file_, path_.empty() ? key : path_ + "." + key);
}

std::optional<YamlMap> YamlMap::map_if(const std::string& key) const {
  if (!has(key)) {
    used_->insert(key);
    return std::nullopt;
  }
  return map(key);
}

std::vector<YamlMap> YamlMap::maps(const std::string& key) const {
  YAML::Node value = required(key);
  if (!value.IsSequence()) fail(key, "expected a list, got " + describe(value));
  std::vector<YamlMap> out;
  const std::string base = path_.empty() ? key : path_ + "." + key;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string name = base + "[" + std::to_string(i) + "]";
    if (!value[i].IsMap()) fail(key, "entry " + std::to_string(i) + " must be a mapping, got " + describe(value[i]));
    out.emplace_back(value[i], file_, name);
  }
  return out;
}

Eigen::MatrixXd YamlMap::matrix(const std::string& key, int columns) const {
  YAML::Node value = required(key);
  if (!value.IsSequence() || value.size() == 0) fail(key, "expected a list of rows of numbers, got " + describe(value));
  const int rows = static_cast<int>(value.size());
  int cols = columns;
  Eigen::MatrixXd out;
  for (int r = 0; r < rows; ++r) {
    const YAML::Node row = value[static_cast<std::size_t>(r)];
    const std::string row_name = key + "[" + std::to_string(r) + "]";
    if (!row.IsSequence()) fail(key, "row " + std::to_string(r) + " must be a list of numbers, got " + describe(row));
    if (cols < 0) cols = static_cast<int>(row.size());
    if (static_cast<int>(row.size()) != cols || cols == 0)
      fail(key, "row " + std::to_string(r) + " has " + std::to_string(row.size()) + " numbers, expected " +
                    std::to_string(cols));
    if (out.size() == 0) out.resize(rows, cols);
    for (int c = 0; c < cols; ++c) out(r, c) = to_number(row[static_cast<std::size_t>(c)], row_name);
  }
  return out;
}

std::vector<std::pair<std::string, double>> YamlMap::named_numbers(const std::string& key) const {
  YAML::Node value = required(key);
  if (!value.IsMap()) fail(key, "expected a mapping of names to numbers, got " + describe(value));
  reject_duplicate_keys(value, file_, path_.empty() ? key : path_ + "." + key);
  std::vector<std::pair<std::string, double>> out;
  for (const auto& item : value) {
    const std::string name = key_text(item.first);
    out.emplace_back(name, to_number(item.second, key + "." + name));
  }
  return out;
}

std::string YamlMap::key_text(const YAML::Node& key) const {
  if (!key.IsScalar()) {
    std::ostringstream out;
    out << file_;
    if (key.Mark().line >= 0) out << ":" << key.Mark().line + 1;
    out << ": " << (path_.empty() ? "" : path_ + ": ") << "a key must be a name, got " << describe(key);
    throw Error(out.str());
  }
  return key.Scalar();
}

void YamlMap::limit_entries(const std::string& key, std::size_t most, const std::string& why) const {
  const YAML::Node value = node_[key];
  if (value && (value.IsSequence() || value.IsMap()) && value.size() > most)
    fail(key, "has " + std::to_string(value.size()) + " entries; at most " + std::to_string(most) + " are allowed (" + why + ")");
}

double YamlMap::bounded(const std::string& key, double lowest, double highest, const std::string& why) const {
  const double value = number(key);
  if (!(value >= lowest && value <= highest))
    fail(key, "expected a number in [" + number_text(lowest) + ", " + number_text(highest) + "], got " +
                  describe(node_[key]) + " (" + why + ")");
  return value;
}

void YamlMap::reject_unknown_keys() const {
  std::vector<std::string> known(used_->begin(), used_->end());
  for (const auto& item : node_) {
    const std::string key = key_text(item.first);
    if (!used_->count(key)) fail(key, "unknown key '" + key + "' (expected one of: " + joined(known) + ")");
  }
}

}  // namespace wbtune::io
