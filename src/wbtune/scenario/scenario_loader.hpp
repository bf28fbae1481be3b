#pragma once
// Reads a scenario YAML file (format: scenarios/README.md). Every problem — malformed YAML,
// unknown or missing keys, wrong types, NaN, a missing model file, inconsistent references
// between sections — throws wbtune::Error naming the file, line, key and value.
#include "wbtune/scenario/scenario.hpp"

#include <string>

namespace wbtune::scenario {

Scenario load_scenario(const std::string& path);

}  // namespace wbtune::scenario
