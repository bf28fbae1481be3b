#pragma once
// The context of a scenario: the few numbers that tell one disturbance instance from another
// (a payload's mass, a plate's height, a push's force and time), declared in the file so that
// runs on different instances can learn from each other (experience/):
//   context:
//     - name: payload_mass_kg
//       field: disturbances[payload].mass        # or fields: [a, b] for one value in several places
//       range: [0.6, 1.7]
// A field is a path into the scenario file: keys joined by '.', and [k] to pick the k-th entry
// of a list (negative from its end) or, with a name, the entry whose `name` is it (else the one
// entry whose `type` is it). A field holding a number takes the value; a field holding a list
// of numbers (a force) has its length as the value, and setting it scales the list, its
// direction kept. The values of the file itself are the scenario's own instance.
// The identity is what experience stores compare: a hash of the scenario without its context
// values, its name, description, report and optimiser settings, with the robot, model and
// scene files by their contents (not their paths). Reordering keys changes it; comments do not.
// Errors: a field the file lacks, one that holds no number, values of one entry that disagree,
// a range that is not [low < high], a name given twice, and with_context values outside their
// range: wbtune::Error naming the file, the line, the entry and the value. The file's own value
// may lie outside the range (a disturbance switched off by an edit).
#include "wbtune/io/yaml_map.hpp"

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace wbtune::scenario {

struct ContextEntry {
  std::string name;
  std::vector<std::string> fields;  // paths into the file
  double low = 0.0, high = 1.0;     // its range
  std::string where;                // "FILE:LINE: context[i]" for messages
};

struct ScenarioContext {
  std::vector<ContextEntry> entries;  // in file order; empty when the file declares none
  Eigen::VectorXd values;             // one per entry: this scenario's instance
  std::string identity;               // 16 hex digits (see above)
  std::string source_text;            // the file's text, which with_context edits
  std::string base_dir;               // where its relative paths start

  bool declared() const { return !entries.empty(); }
  std::vector<std::string> names() const;
  // The values by name (for records: trials.jsonl, run.json, summary.json).
  std::map<std::string, double> by_name() const;
  // The entry's index by name; throws Error naming the scenario and the declared names.
  int index(const std::string& name) const;
};

// Reads `root`'s context section (if any) and the values its fields hold. `files_for_identity`
// are the robot, model and scene files whose contents enter the identity.
ScenarioContext read_context(const io::YamlMap& root, const std::string& source_text, const std::string& base_dir,
                             const std::vector<std::string>& files_for_identity);

// The scenario text with every entry's fields set to `values` (one per entry, each within its
// range): the text a user would have written for that instance. Throws Error naming the entry,
// the value and its range.
std::string text_with_context(const ScenarioContext& context, const Eigen::VectorXd& values, const std::string& file);

// "payload_mass_kg=1.3, target_x_m=0.15" for messages and labels.
std::string context_text(const ScenarioContext& context, const Eigen::VectorXd& values);

}  // namespace wbtune::scenario
