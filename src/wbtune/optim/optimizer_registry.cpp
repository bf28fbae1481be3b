#include "wbtune/optim/optimizer_registry.hpp"

#include "wbtune/common/optimizer_kinds.hpp"
#include "wbtune/optim/builtin_optimizers.hpp"
#include "wbtune/optim/cmaes.hpp"
#include "wbtune/optim/nlopt_optimizer.hpp"

#include <algorithm>
#include <stdexcept>

namespace wbtune::optim {

namespace {

// The caller's nominal point, when it gave one.
std::optional<Eigen::VectorXd> optional_point(const Eigen::VectorXd& point) {
  if (point.size() == 0) return std::nullopt;
  return point;
}

OptimizerKind nlopt_kind(NloptAlgorithm algorithm, std::string description) {
  return {nlopt_algorithm_name(algorithm), std::move(description), false, [algorithm](const OptimizerRequest& r) {
            return std::unique_ptr<Optimizer>(std::make_unique<NloptOptimizer>(algorithm, r.lower, r.upper,
                                                                               optional_point(r.default_point), r.seed));
          }};
}

std::vector<OptimizerKind> build_registry() {
  std::vector<OptimizerKind> kinds{
      {"bo", "Bayesian optimisation (bo/) with the request's preset (--preset paper | default)", false,
       [](const OptimizerRequest& r) { return make_bo_optimizer(r, *bo_preset_of("bo", r.preset)); }},
      {"bo-paper", "Bayesian optimisation with the paper's preset", false,
       [](const OptimizerRequest& r) { return make_bo_optimizer(r, *bo_preset_of("bo-paper", r.preset)); }},
      {"bo-default", "Bayesian optimisation with the default preset (what the benchmark calls bo)", true,
       [](const OptimizerRequest& r) { return make_bo_optimizer(r, *bo_preset_of("bo-default", r.preset)); }},
      {"cmaes", "(mu/mu_w, lambda)-CMA-ES, mean started at the nominal omega", false,
       [](const OptimizerRequest& r) {
         return std::unique_ptr<Optimizer>(std::make_unique<CmaEs>(r.lower, r.upper, optional_point(r.default_point), r.seed));
       }},
      {"random", "uniform random search within the bounds", false, [](const OptimizerRequest& r) { return make_random_search(r); }},
      nlopt_kind(NloptAlgorithm::bobyqa, "NLopt BOBYQA (local, quadratic models in a trust region)"),
      nlopt_kind(NloptAlgorithm::sbplx, "NLopt Sbplx (local, Nelder-Mead on subspaces)"),
      nlopt_kind(NloptAlgorithm::nelder_mead, "NLopt Nelder-Mead simplex (local)"),
      nlopt_kind(NloptAlgorithm::crs2, "NLopt CRS2 with local mutation (global, controlled random search)"),
      nlopt_kind(NloptAlgorithm::direct_l, "NLopt DIRECT-L (global, dividing rectangles)")};
  // The name list below optim/ (common/optimizer_kinds.hpp) must be exactly this table's.
  std::vector<std::string> names;
  for (const OptimizerKind& k : kinds) names.push_back(k.name);
  if (names != wbtune::optimizer_kinds()) {
    std::string registered, listed;
    for (const std::string& n : names) registered += " " + n;
    for (const std::string& n : wbtune::optimizer_kinds()) listed += " " + n;
    throw std::logic_error("optimizer registry (optim/optimizer_registry.cpp):" + registered +
                           "; common/optimizer_kinds.hpp:" + listed + "; they must list the same kinds in the same order");
  }
  return kinds;
}

}  // namespace

const std::vector<OptimizerKind>& optimizer_registry() {
  static const std::vector<OptimizerKind> kinds = build_registry();
  return kinds;
}

// At start-up: a registry that disagrees with common/optimizer_kinds.hpp ends the program with
// build_registry's message before any command runs.
[[maybe_unused]] const bool registry_checked_at_start_up = !optimizer_registry().empty();

const OptimizerKind* find_optimizer_kind(const std::string& name) {
  for (const OptimizerKind& k : optimizer_registry())
    if (k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> optimizer_kind_names() {
  std::vector<std::string> names;
  for (const OptimizerKind& k : optimizer_registry()) names.push_back(k.name);
  return names;
}

std::vector<std::string> non_alias_kind_names() {
  std::vector<std::string> names;
  for (const OptimizerKind& k : optimizer_registry())
    if (!k.alias) names.push_back(k.name);
  return names;
}

std::string optimizer_kinds_help() {
  std::string text;
  for (const OptimizerKind& k : optimizer_registry()) text += "\n  " + k.name + std::string(12 - std::min<std::size_t>(k.name.size(), 11), ' ') + k.description;
  return text;
}

}  // namespace wbtune::optim
