#pragma once
// Reads a scenario YAML file (format: scenarios/README.md). Every problem — malformed YAML,
// unknown or missing keys, wrong types, NaN, a missing model file, inconsistent references
// between sections — throws wbtune::Error naming the file, line, key and value.
#include "wbtune/scenario/scenario.hpp"

#include <string>

namespace wbtune::scenario {

Scenario load_scenario(const std::string& path);
// The same from text in memory (e.g. the fuzzer, tests/fuzz): `display_name` stands for the
// file in messages and in Scenario::file; relative model paths resolve against `base_dir`.
Scenario parse_scenario(const std::string& text, const std::string& display_name, const std::string& base_dir);
// The scenario with its context (scenario_context.hpp) set to `values`, one per declared entry:
// its file's text with those fields edited, read again (so every check of a file applies), with
// the same `file`. Throws Error for a value outside its range or a count that differs.
Scenario with_context(const Scenario& scenario, const Eigen::VectorXd& values);

}  // namespace wbtune::scenario
