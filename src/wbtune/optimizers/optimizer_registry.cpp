#include "wbtune/optimizers/optimizer_registry.hpp"

#include "wbtune/common/text.hpp"
#include "wbtune/optimizers/bo_optimizer.hpp"
#include "wbtune/optimizers/cmaes.hpp"
#include "wbtune/optimizers/nlopt_optimizer.hpp"
#include "wbtune/optimizers/random_search.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace wbtune::optimizers {

namespace {

using Part = OptimizerChoiceError::Part;

// The caller's nominal point, when it gave one.
std::optional<Eigen::VectorXd> optional_point(const Eigen::VectorXd& point) {
  if (point.size() == 0) return std::nullopt;
  return point;
}

OptimizerKind nlopt_kind(NloptAlgorithm algorithm, std::string description) {
  return {nlopt_algorithm_name(algorithm), std::move(description), {}, "", {}, [algorithm](const OptimizerRequest& r) {
            return std::unique_ptr<Optimizer>(std::make_unique<NloptOptimizer>(algorithm, r.lower, r.upper,
                                                                               optional_point(r.default_point), r.seed));
          }};
}

std::vector<OptimizerKind> build_registry() {
  return {{"bo", "Bayesian optimisation (bo/), with a preset: default, or the paper's Algorithm 1 (bo-paper)", bo_presets(), "bo",
           check_bo_settings, make_bo_optimizer, check_bo_problem},
          {"cmaes", "(mu/mu_w, lambda)-CMA-ES, mean started at the nominal omega", {}, "", {},
           [](const OptimizerRequest& r) {
             return std::unique_ptr<Optimizer>(std::make_unique<CmaEs>(r.lower, r.upper, optional_point(r.default_point), r.seed));
           }},
          {"random", "uniform random search within the bounds", {}, "", {}, make_random_search},
          nlopt_kind(NloptAlgorithm::bobyqa, "NLopt BOBYQA (local, quadratic models in a trust region)"),
          nlopt_kind(NloptAlgorithm::sbplx, "NLopt Sbplx (local, Nelder-Mead on subspaces)"),
          nlopt_kind(NloptAlgorithm::nelder_mead, "NLopt Nelder-Mead simplex (local)"),
          nlopt_kind(NloptAlgorithm::crs2, "NLopt CRS2 with local mutation (global, controlled random search)"),
          nlopt_kind(NloptAlgorithm::direct_l, "NLopt DIRECT-L (global, dividing rectangles)")};
}

// A name split into its kind and the preset it fixes ("bo-paper": bo, paper), if it is one.
std::optional<std::pair<const OptimizerKind*, std::string>> parse_name(const std::string& name) {
  if (const OptimizerKind* kind = find_optimizer_kind(name)) return std::make_pair(kind, std::string());
  for (const OptimizerKind& kind : optimizer_registry())
    for (const std::string& preset : kind.presets)
      if (name == kind.name + "-" + preset) return std::make_pair(&kind, preset);
  return std::nullopt;
}

// A preset must be one that some kind has; a kind without presets ignores it (a scenario's
// `preset: paper` does not stop `--optimizer cmaes`).
std::string preset_of(const OptimizerKind& kind, const std::string& fixed, const std::optional<std::string>& asked) {
  const std::vector<std::string> all = preset_names();
  if (asked && std::find(all.begin(), all.end(), *asked) == all.end())
    throw OptimizerChoiceError(Part::preset, "", "preset '" + *asked + "' is unknown (expected one of " + joined(all) + ")");
  if (kind.presets.empty()) return {};
  if (asked && std::find(kind.presets.begin(), kind.presets.end(), *asked) == kind.presets.end())
    throw OptimizerChoiceError(Part::preset, "",
                               "preset '" + *asked + "' is not one of " + kind.name + "'s presets (" + joined(kind.presets) + ")");
  // A name that fixes its preset keeps it: bo-paper stays the paper's whatever a scenario's preset says.
  if (!fixed.empty()) return fixed;
  return asked ? *asked : kind.presets.front();
}

// Settings as JSON text; bytes that are not UTF-8 become replacement characters (never an exception).
std::string json_text(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

// The kind's own block of a choice's settings ("{}" when it has none there).
std::string settings_block(const OptimizerKind& kind, const std::string& settings) {
  const nlohmann::json blocks = nlohmann::json::parse(settings);
  if (kind.settings_key.empty() || !blocks.contains(kind.settings_key)) return "{}";
  return json_text(blocks.at(kind.settings_key));
}

void check_block(const OptimizerKind& kind, const std::string& block, const std::string& preset) {
  if (!kind.check_settings) return;
  try {
    kind.check_settings(block, preset);
  } catch (const Error& e) {
    throw OptimizerChoiceError(Part::settings, kind.settings_key, e.what());
  }
}

// The blocks a choice keeps for the other kinds are checked too (with the choice's preset where
// it is one of theirs), so a bad setting is found when the file is read, not when a command
// line switches to that kind.
void check_other_blocks(const OptimizerKind& chosen, const OptimizerChoice& choice) {
  for (const OptimizerKind& other : optimizer_registry()) {
    if (&other == &chosen || other.settings_key.empty()) continue;
    const bool preset_fits =
        choice.preset && std::find(other.presets.begin(), other.presets.end(), *choice.preset) != other.presets.end();
    const std::string preset = preset_fits ? *choice.preset : other.presets.empty() ? std::string() : other.presets.front();
    check_block(other, settings_block(other, choice.settings), preset);
  }
}

}  // namespace

const std::vector<OptimizerKind>& optimizer_registry() {
  static const std::vector<OptimizerKind> kinds = build_registry();
  return kinds;
}

const OptimizerKind* find_optimizer_kind(const std::string& kind) {
  for (const OptimizerKind& k : optimizer_registry())
    if (k.name == kind) return &k;
  return nullptr;
}

OptimizerIdentity identify_optimizer(const OptimizerChoice& choice) {
  const auto parsed = parse_name(choice.name);
  if (!parsed)
    throw OptimizerChoiceError(Part::name, "", "unknown optimizer '" + choice.name + "' (expected one of " + joined(optimizer_names()) + ")");
  const OptimizerKind& kind = *parsed->first;
  OptimizerIdentity identity{kind.name, preset_of(kind, parsed->second, choice.preset),
                             settings_block(kind, choice.settings)};
  check_block(kind, identity.settings, identity.preset);
  check_other_blocks(kind, choice);
  return identity;
}

OptimizerChoice with_overrides(OptimizerChoice choice, const std::optional<std::string>& name,
                               const std::optional<std::string>& preset) {
  if (name) choice.name = *name;
  if (preset) choice.preset = preset;
  return choice;
}

OptimizerChoice with_settings_patch(OptimizerChoice choice, const std::string& kind, const std::string& patch) {
  const OptimizerKind* entry = find_optimizer_kind(kind);
  if (!entry || entry->settings_key.empty())
    throw OptimizerChoiceError(Part::settings, "", "optimizer '" + kind + "' has no settings to override");
  nlohmann::json blocks = nlohmann::json::parse(choice.settings);
  nlohmann::json& block = blocks[entry->settings_key];
  if (block.is_null()) block = nlohmann::json::object();
  block.merge_patch(nlohmann::json::parse(patch));
  choice.settings = json_text(blocks);
  check_block(*entry, json_text(block), entry->presets.empty() ? std::string() : entry->presets.front());
  return choice;
}

std::unique_ptr<Optimizer> make_optimizer(const OptimizerRequest& r) {
  const OptimizerKind* kind = find_optimizer_kind(r.identity.kind);
  if (!kind) throw Error("unknown optimizer '" + r.identity.kind + "' (expected one of " + joined(optimizer_names()) + ")");
  return kind->make(r);
}

void check_optimizer_fits(const OptimizerRequest& r) {
  const OptimizerKind* kind = find_optimizer_kind(r.identity.kind);
  if (!kind) throw Error("unknown optimizer '" + r.identity.kind + "' (expected one of " + joined(optimizer_names()) + ")");
  if (kind->check_problem) kind->check_problem(r);
}

std::vector<std::string> optimizer_names() {
  std::vector<std::string> names;
  for (const OptimizerKind& k : optimizer_registry()) names.push_back(k.name);
  for (const OptimizerKind& k : optimizer_registry())
    for (const std::string& preset : k.presets) names.push_back(k.name + "-" + preset);
  return names;
}

std::vector<std::string> distinct_optimizer_names() {
  std::vector<std::string> names;
  for (const OptimizerKind& k : optimizer_registry()) {
    names.push_back(k.name);
    for (std::size_t p = 1; p < k.presets.size(); ++p) names.push_back(k.name + "-" + k.presets[p]);
  }
  return names;
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const OptimizerKind& k : optimizer_registry())
    for (const std::string& preset : k.presets)
      if (std::find(names.begin(), names.end(), preset) == names.end()) names.push_back(preset);
  return names;
}

std::string optimizer_names_help() {
  std::string text;
  for (const std::string& name : optimizer_names()) {
    const auto parsed = parse_name(name);
    const std::string description =
        parsed->second.empty() ? parsed->first->description : parsed->first->name + " with its preset '" + parsed->second + "'";
    text += "\n  " + name + std::string(12 - std::min<std::size_t>(name.size(), 11), ' ') + description;
  }
  return text;
}

}  // namespace wbtune::optimizers
