#pragma once
// Every optimiser kind, registered once (optimizer_registry.cpp, one row each): its name, a
// one-line description, its presets, the key of its settings block, the check of that block
// and the factory that builds it. Everything that names an optimiser asks this table: the
// scenario loader (optimisation.optimizer, .preset and the settings blocks), make_optimizer,
// the command line's --optimizer/--preset, the benchmark's --optimizers and its default list,
// and the Python module. Adding an optimiser touches one row here plus its own files.
//
// The module lies below scenario/ (the loader checks a choice when it reads a file) and above
// bo/, whose optimiser it wraps.
#include "wbtune/optimizers/optimizer.hpp"
#include "wbtune/optimizers/optimizer_identity.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace wbtune::optimizers {

struct OptimizerKind {
  std::string name;
  std::string description;           // one line, for --help
  std::vector<std::string> presets;  // the first is the kind's default; empty: the kind has none
  std::string settings_key;          // its block in a scenario's optimisation section; empty: none
  // Throws wbtune::Error naming the setting when `settings` (a JSON object) is not one the kind
  // accepts with `preset`.
  std::function<void(const std::string& settings, const std::string& preset)> check_settings;
  std::function<std::unique_ptr<Optimizer>(const OptimizerRequest&)> make;
  // Throws wbtune::Error when the kind cannot run on the request's problem (BO's paper grid
  // beyond its budget), without building it; empty: it runs on any problem.
  std::function<void(const OptimizerRequest&)> check_problem = {};
};

// In registration order.
const std::vector<OptimizerKind>& optimizer_registry();
// nullptr for a name that is not a registered kind.
const OptimizerKind* find_optimizer_kind(const std::string& kind);

// The identity of a choice: name a kind or kind-preset; the preset (the choice's, which must
// agree with one the name fixes; else the name's; else the kind's default); the kind's own
// settings block, checked. Throws OptimizerChoiceError naming the part and the valid values.
OptimizerIdentity identify_optimizer(const OptimizerChoice& choice);
// The choice with a command line's overrides (each when given), settings blocks kept.
OptimizerChoice with_overrides(OptimizerChoice choice, const std::optional<std::string>& name,
                               const std::optional<std::string>& preset);
// The choice with `patch` (a JSON object) merged (JSON merge patch) into the settings block of
// `kind`, checked with the kind's default preset; for the benchmark's --bo-overrides. Throws
// OptimizerChoiceError for a kind without settings or a setting its entry refuses.
OptimizerChoice with_settings_patch(OptimizerChoice choice, const std::string& kind, const std::string& patch);

// What make_optimizer would refuse about the request's problem, checked without building the
// optimiser (cheap: a scenario is checked when it is loaded). Throws wbtune::Error.
void check_optimizer_fits(const OptimizerRequest& request);

// Every name a choice may give: each kind, then each kind-preset, in registration order.
std::vector<std::string> optimizer_names();
// One name per identity the registry can build, each kind with its default preset under the
// kind's name and its other presets as kind-preset: what the benchmark runs ("bo" is BO with
// the default preset, "bo-paper" the paper's).
std::vector<std::string> distinct_optimizer_names();
// Every preset of every kind, without repeats.
std::vector<std::string> preset_names();
// "name  description" lines, one per name of optimizer_names(), for --help.
std::string optimizer_names_help();

}  // namespace wbtune::optimizers
