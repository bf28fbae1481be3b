#pragma once
// Every optimiser kind, registered once: its name, a one-line description, whether it is an
// alias of another entry, and the factory that builds it. make_optimizer, the command line's
// --optimizer, the benchmark's --optimizers and its default list all read this table, so
// adding an optimiser touches optimizer_registry.cpp (one row) plus its own files and CMake.
//
// The scenario loader (scenario/) and the Python module check a name against
// common/optimizer_kinds.hpp instead: scenario/ lies below optim/ (optim depends on it) and
// cannot see this table. That name list is checked against the table the first time the table
// is used (a mismatch is a programming error: std::logic_error naming the difference), and
// tests/optim asserts that they agree, so the two cannot drift apart.
#include "wbtune/optim/optimizer.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace wbtune::optim {

struct OptimizerKind {
  std::string name;
  std::string description;  // one line, for --help
  // An alias builds what another entry builds under a name kept for compatibility; it is left
  // out of the benchmark (bo-default: the benchmark's "bo" is BO with the default preset).
  bool alias = false;
  std::function<std::unique_ptr<Optimizer>(const OptimizerRequest&)> make;
};

// In the order of common/optimizer_kinds.hpp.
const std::vector<OptimizerKind>& optimizer_registry();
// nullptr for a name that is not registered.
const OptimizerKind* find_optimizer_kind(const std::string& name);
// The registered names, all of them, and those that are not aliases.
std::vector<std::string> optimizer_kind_names();
std::vector<std::string> non_alias_kind_names();
// "name  description" lines, one per kind, for --help.
std::string optimizer_kinds_help();

}  // namespace wbtune::optim
