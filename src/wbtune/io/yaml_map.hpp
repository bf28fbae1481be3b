#pragma once
// Strict access to a YAML mapping: every read names the key; anything wrong (missing key,
// wrong type, NaN, a key nobody read) throws wbtune::Error as "FILE:LINE: PATH: problem",
// so a user sees which file, line and field to fix and what was expected. A key given twice in
// one mapping is an error naming both lines (YAML would silently keep the first).
#include "wbtune/common/error.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace wbtune::io {

// Empty for a regular file (or a missing one); else what the path is ("is a directory", "is a
// named pipe (FIFO)", "is a device"), found without opening it.
std::string not_a_regular_file(const std::string& path);
// Throws Error "FILE:LINE: PATH.key: duplicate key 'key' (first given at line N ...)".
void reject_duplicate_keys(const YAML::Node& node, const std::string& file, const std::string& path);

class YamlMap {
 public:
  // Parses a whole file whose top level must be a mapping.
  static YamlMap load_file(const std::string& path);
  // The same from text in memory; `display_name` stands for the file in every message.
  static YamlMap parse(const std::string& text, const std::string& display_name);
  // `node` must be a mapping (checked); `path` is its dotted name for messages, e.g. "tasks[2]".
  YamlMap(YAML::Node node, std::string file, std::string path);

  bool has(const std::string& key) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  double number(const std::string& key) const;
  double number_or(const std::string& key, double fallback) const;
  // A number that must be > 0 (durations, tolerances, gains).
  double positive(const std::string& key) const;
  double positive_or(const std::string& key, double fallback) const;
  int integer(const std::string& key) const;
  int integer_or(const std::string& key, int fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  // A sequence of numbers (a single number counts as one); `size` >= 0 demands exactly that many.
  Eigen::VectorXd vector(const std::string& key, int size = -1) const;
  std::vector<std::string> texts(const std::string& key) const;
  // One of `choices`; the message lists them.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  std::string choice_or(const std::string& key, const std::vector<std::string>& choices,
                        const std::string& fallback) const;
  YamlMap map(const std::string& key) const;
  std::optional<YamlMap> map_if(const std::string& key) const;
  // A sequence of mappings.
  std::vector<YamlMap> maps(const std::string& key) const;
  // A sequence of number sequences (rows), each of `columns` entries when columns >= 0.
  Eigen::MatrixXd matrix(const std::string& key, int columns = -1) const;
  // Mapping of names to numbers, e.g. per-joint weights.
  std::vector<std::pair<std::string, double>> named_numbers(const std::string& key) const;

  // A number in [lowest, highest]; the message gives the range and `why` it is limited.
  double bounded(const std::string& key, double lowest, double highest, const std::string& why) const;
  // Throws when the list (or mapping) at `key` has more than `most` entries, before it is read.
  void limit_entries(const std::string& key, std::size_t most, const std::string& why) const;

  // Throws for every key that was present but never read (typos, unsupported options).
  void reject_unknown_keys() const;
  // A mapping key as text; a key that is a list or a mapping (`[a]: 1`) is an error.
  std::string key_text(const YAML::Node& key) const;

  // "FILE:LINE: PATH.key: " prefix for a message about `key` (or the map itself when empty).
  std::string where(const std::string& key = {}) const;
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }

 private:
  YAML::Node required(const std::string& key) const;
  double to_number(const YAML::Node& node, const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> used_;
};

}  // namespace wbtune::io
