#pragma once
// --context NAME=VALUE (repeatable) for `optimize`, `rollout` and `recommend`: a disturbance instance other
// than the file's. It sets the scenario's declared context entries (scenario/scenario_context.hpp),
// the others keep the file's values. A run records its context in run.json (--resume must give
// the same) and every trial in trials.jsonl; its frames and movie replay the logged poses,
// obstacles included, so they show the instance that ran.
#include "wbtune/common/error.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace wbtune::cli {

inline void add_context_option(CLI::App& app, std::vector<std::string>& assignments) {
  app.add_option("--context", assignments,
                 "NAME=VALUE: a context value of the scenario's context: section (repeatable; the others keep the file's values)");
}

// The scenario file with the assignments applied; Error naming the assignment that is not
// NAME=NUMBER, a name the scenario does not declare, or a value outside its range.
inline scenario::Scenario load_in_context(const std::string& file, const std::vector<std::string>& assignments) {
  scenario::Scenario s = scenario::load_scenario(file);
  if (assignments.empty()) return s;
  Eigen::VectorXd values = s.context.values;
  for (const std::string& assignment : assignments) {
    const std::size_t eq = assignment.find('=');
    std::size_t used = 0;
    double value = 0.0;
    try {
      if (eq == std::string::npos) throw std::invalid_argument("no =");
      value = std::stod(assignment.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (eq == std::string::npos || used == 0 || used != assignment.size() - eq - 1)
      throw Error("--context '" + assignment + "': expected NAME=NUMBER, e.g. --context payload_mass_kg=1.3");
    try {
      values(s.context.index(assignment.substr(0, eq))) = value;
    } catch (const Error& e) {
      throw Error("--context '" + assignment + "': " + file + ": " + e.what());
    }
  }
  return scenario::with_context(s, values);
}

}  // namespace wbtune::cli
