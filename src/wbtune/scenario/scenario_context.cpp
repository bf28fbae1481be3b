#include "wbtune/scenario/scenario_context.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/io/file_hash.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace wbtune::scenario {

namespace {

// One step of a field path: a mapping key, or a list entry by index or by name.
struct PathStep {
  std::string key;       // set for a mapping key
  std::string selector;  // set for [..]
};

std::vector<PathStep> parse_path(const std::string& path, const std::string& where) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  const auto fail = [&](const std::string& why) { throw Error(where + ": field '" + path + "': " + why); };
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) fail("a '[' without a selector and ']'");
      steps.push_back({{}, path.substr(i + 1, close - i - 1)});
      i = close + 1;
      if (i < path.size() && path[i] == '.') ++i;
      continue;
    }
    const std::size_t end = path.find_first_of(".[", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (key.empty()) fail("an empty key");
    steps.push_back({key, {}});
    i = end == std::string::npos ? path.size() : end;
    if (i < path.size() && path[i] == '.') ++i;
  }
  if (steps.empty()) fail("an empty path");
  return steps;
}

bool parse_index(const std::string& text, long& index) {
  char* end = nullptr;
  index = std::strtol(text.c_str(), &end, 10);
  return end != text.c_str() && *end == '\0';
}

// The list entry `selector` names: by index, by `name`, or by the one entry of that `type`.
YAML::Node select_entry(const YAML::Node& list, const std::string& selector, const std::string& fail_prefix) {
  long index = 0;
  const long size = static_cast<long>(list.size());
  if (parse_index(selector, index)) {
    if (index < 0) index += size;
    if (index < 0 || index >= size)
      throw Error(fail_prefix + "[" + selector + "] is beyond the list's " + std::to_string(size) + " entries");
    return list[static_cast<std::size_t>(index)];
  }
  for (const YAML::Node& entry : list)
    if (entry.IsMap() && entry["name"] && entry["name"].IsScalar() && entry["name"].Scalar() == selector) return entry;
  YAML::Node found;
  int typed = 0;
  for (const YAML::Node& entry : list)
    if (entry.IsMap() && entry["type"] && entry["type"].IsScalar() && entry["type"].Scalar() == selector) {
      found.reset(entry);
      ++typed;
    }
  if (typed == 1) return found;
  throw Error(fail_prefix + "[" + selector + "]: " +
              (typed > 1 ? std::to_string(typed) + " entries have type '" + selector + "'; pick one by index"
                         : "no entry has name or type '" + selector + "'"));
}

// The node `path` leads to in `root` (a node of that tree, so writing it edits the tree).
YAML::Node follow(const YAML::Node& root, const std::string& path, const std::string& where) {
  YAML::Node node;
  node.reset(root);
  std::string walked;
  for (const PathStep& step : parse_path(path, where)) {
    const std::string prefix = where + ": field '" + path + "': " + (walked.empty() ? "the file" : walked);
    if (!step.key.empty()) {
      if (!node.IsMap() || !node[step.key]) throw Error(prefix + " has no key '" + step.key + "'");
      YAML::Node next = node[step.key];
      node.reset(next);
      walked += (walked.empty() ? "" : ".") + step.key;
    } else {
      if (!node.IsSequence()) throw Error(prefix + " is not a list, so [" + step.selector + "] picks nothing");
      YAML::Node next = select_entry(node, step.selector, prefix);
      node.reset(next);
      walked += "[" + step.selector + "]";
    }
  }
  return node;
}

bool scalar_number(const YAML::Node& node, double& value) {
  if (!node.IsScalar()) return false;
  std::istringstream in(node.Scalar());
  in >> value;
  return !in.fail() && in.eof() && std::isfinite(value);
}

// A number's value, or a list of numbers' length; throws when the field holds neither.
double field_value(const YAML::Node& node, const std::string& path, const std::string& where) {
  double value = 0.0;
  if (scalar_number(node, value)) return value;
  const auto holds_numbers = [](const YAML::Node& list) {
    double item_value = 0.0;
    for (const YAML::Node& item : list)
      if (!scalar_number(item, item_value)) return false;
    return list.size() > 0;
  };
  if (node.IsSequence() && holds_numbers(node)) {
    double squares = 0.0;
    for (const YAML::Node& item : node) squares += item.as<double>() * item.as<double>();
    return std::sqrt(squares);
  }
  throw Error(where + ": field '" + path + "' holds neither a number nor a list of numbers");
}

void set_field(YAML::Node node, double value, const std::string& path, const std::string& where) {
  if (node.IsScalar()) {
    node = value;
    return;
  }
  const double length = field_value(node, path, where);
  if (!(length > 0.0)) throw Error(where + ": field '" + path + "' is a list of length 0, which has no direction to scale");
  for (std::size_t i = 0; i < node.size(); ++i) node[i] = node[i].as<double>() * (value / length);
}

ContextEntry read_entry(const io::YamlMap& map) {
  ContextEntry entry;
  entry.where = map.where();
  if (!entry.where.empty() && entry.where.back() == ' ') entry.where.pop_back();
  if (!entry.where.empty() && entry.where.back() == ':') entry.where.pop_back();
  entry.name = map.text("name");
  if (map.has("field") == map.has("fields")) map.fail("field", "give either field (one path) or fields (a list of paths)");
  entry.fields = map.has("field") ? std::vector<std::string>{map.text("field")} : map.texts("fields");
  if (entry.fields.empty()) map.fail("fields", "names no field");
  const Eigen::VectorXd range = map.vector("range", 2);
  entry.low = range(0);
  entry.high = range(1);
  if (!(entry.low < entry.high)) map.fail("range", "must be [low, high] with low < high, got [" + number_text(entry.low) + ", " + number_text(entry.high) + "]");
  map.reject_unknown_keys();
  return entry;
}

// The value the file gives an entry: every field's, which must agree.
double entry_value(const YAML::Node& root, const ContextEntry& entry) {
  const double value = field_value(follow(root, entry.fields.front(), entry.where), entry.fields.front(), entry.where);
  for (std::size_t i = 1; i < entry.fields.size(); ++i) {
    const double other = field_value(follow(root, entry.fields[i], entry.where), entry.fields[i], entry.where);
    if (std::abs(other - value) > 1e-12 * std::max(1.0, std::abs(value)))
      throw Error(entry.where + ": " + entry.name + ": field '" + entry.fields[i] + "' holds " + number_text(other) + " but '" +
                  entry.fields.front() + "' holds " + number_text(value) + "; one context value must be the same in all its fields");
  }
  // A file may hold a value outside the range (an edit that switches the disturbance off, a
  // plate that never comes): the range bounds what with_context sets and what the experience
  // model is scaled to, which refuses points far outside it.
  return value;
}

std::string hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

// The scenario as a problem: what describes the robot, the tasks, the variables and the
// disturbances, without the context values and the words and settings that change nothing of it.
std::string identity_of(const YAML::Node& root, const std::vector<ContextEntry>& entries, const std::vector<std::string>& files) {
  YAML::Node problem = YAML::Clone(root);
  for (const char* key : {"name", "description", "report", "context"}) problem.remove(key);
  if (problem["optimisation"] && problem["optimisation"].IsMap()) {
    YAML::Node kept;
    for (const char* key : {"task", "insert_waypoints", "variables", "bounds"})
      if (problem["optimisation"][key]) kept[key] = problem["optimisation"][key];
    problem["optimisation"] = kept;
  }
  if (problem["robot"] && problem["robot"].IsMap())
    for (const char* key : {"description", "model", "scene"}) problem["robot"].remove(key);
  for (const ContextEntry& entry : entries) {
    problem["context_names"].push_back(entry.name);
    for (const std::string& field : entry.fields) follow(problem, field, entry.where) = "context";
  }
  std::string bytes = YAML::Dump(problem);
  for (const std::string& file : files) {
    const std::optional<std::uint64_t> digest = io::fnv1a_of_file(file);
    bytes.push_back('\n');
    bytes.append(digest ? hex(*digest) : std::string("unreadable"));
  }
  return hex(io::fnv1a(bytes));
}

}  // namespace

std::vector<std::string> ScenarioContext::names() const {
  std::vector<std::string> out;
  for (const ContextEntry& entry : entries) out.push_back(entry.name);
  return out;
}

std::map<std::string, double> ScenarioContext::by_name() const {
  std::map<std::string, double> out;
  for (std::size_t i = 0; i < entries.size(); ++i) out.emplace(entries[i].name, values(static_cast<Eigen::Index>(i)));
  return out;
}

int ScenarioContext::index(const std::string& name) const {
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (entries[i].name == name) return static_cast<int>(i);
  throw Error("context '" + name + "' is not declared" +
              (entries.empty() ? std::string(": the scenario declares no context") : "; declared: " + joined(names())));
}

ScenarioContext read_context(const io::YamlMap& root, const std::string& source_text, const std::string& base_dir,
                             const std::vector<std::string>& files_for_identity) {
  ScenarioContext context;
  context.source_text = source_text;
  context.base_dir = base_dir;
  if (root.has("context")) {
    root.limit_entries("context", 64, "each is a dimension of the experience model");
    std::set<std::string> seen;
    for (const io::YamlMap& map : root.maps("context")) {
      ContextEntry entry = read_entry(map);
      if (!seen.insert(entry.name).second) map.fail("name", "'" + entry.name + "' is declared twice");
      context.entries.push_back(std::move(entry));
    }
  }
  context.values.resize(static_cast<Eigen::Index>(context.entries.size()));
  for (std::size_t i = 0; i < context.entries.size(); ++i)
    context.values(static_cast<Eigen::Index>(i)) = entry_value(root.node(), context.entries[i]);
  context.identity = identity_of(root.node(), context.entries, files_for_identity);
  return context;
}

std::string text_with_context(const ScenarioContext& context, const Eigen::VectorXd& values, const std::string& file) {
  if (values.size() != static_cast<Eigen::Index>(context.entries.size()))
    throw Error(file + ": " + std::to_string(values.size()) + " context values given, the scenario declares " +
                std::to_string(context.entries.size()) + (context.entries.empty() ? "" : " (" + joined(context.names()) + ")"));
  YAML::Node root = YAML::Load(context.source_text);
  for (std::size_t i = 0; i < context.entries.size(); ++i) {
    const ContextEntry& entry = context.entries[i];
    const double value = values(static_cast<Eigen::Index>(i));
    if (!std::isfinite(value) || value < entry.low || value > entry.high)
      throw Error(entry.where + ": " + entry.name + " = " + number_text(value) + " is outside its range [" + number_text(entry.low) +
                  ", " + number_text(entry.high) + "]");
    for (const std::string& field : entry.fields) set_field(follow(root, field, entry.where), value, field, entry.where);
  }
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return out.c_str();
}

std::string context_text(const ScenarioContext& context, const Eigen::VectorXd& values) {
  std::string text;
  for (std::size_t i = 0; i < context.entries.size() && static_cast<Eigen::Index>(i) < values.size(); ++i)
    text += (i ? ", " : "") + context.entries[i].name + "=" + number_text(values(static_cast<Eigen::Index>(i)));
  return text;
}

}  // namespace wbtune::scenario
