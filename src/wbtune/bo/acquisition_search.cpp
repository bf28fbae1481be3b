#include "wbtune/bo/acquisition_search.hpp"

#include "wbtune/bo/grid_posterior.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace wbtune::bo {

namespace {
const EnumNames<ContinuousMethod>& continuous_method_names() {
  static const EnumNames<ContinuousMethod> names{{ContinuousMethod::lbfgs, "lbfgs"},
                                                 {ContinuousMethod::direct_l, "direct_l"}};
  return names;
}
}  // namespace

std::string to_string(ContinuousMethod value) { return continuous_method_names().name(value); }

ContinuousMethod continuous_method_from_string(const std::string& name) {
  return continuous_method_names().parse(name, "bo: continuous acquisition search");
}

void check_settings(const ContinuousSearchSettings& settings) {
  if (settings.candidates < 1) throw Error("bo: continuous search needs at least 1 candidate");
  if (settings.local_candidates < 0) throw Error("bo: continuous search local_candidates must be >= 0");
  if (settings.local_starts < 1) throw Error("bo: continuous search needs at least 1 local start");
  if (settings.max_evaluations < 1) throw Error("bo: continuous search needs max_evaluations >= 1");
}

AcquisitionMinimum minimize_on_grid(const GaussianProcess& gp, const Acquisition& acquisition, const Grid& grid) {
  const GridPosterior posterior(gp, grid);  // throws for a dimension mismatch
  const Eigen::Index chunk = GridPosterior::block_points;
  Eigen::VectorXd mean(chunk), variance(chunk);
  AcquisitionMinimum best;
  best.value = std::numeric_limits<double>::infinity();
  for (std::int64_t first = 0; first < grid.size(); first += chunk) {
    if (stop_requested()) throw Interrupted("interrupted during the optimiser's grid search (continue with --resume)");
    const auto rows = static_cast<Eigen::Index>(std::min<std::int64_t>(chunk, grid.size() - first));
    posterior.predict(first, rows, mean.head(rows), variance.head(rows));
    for (Eigen::Index r = 0; r < rows; ++r) {
      const double value = acquisition.value(mean[r], variance[r]);
      if (value < best.value) {  // strict: ties keep the lowest grid index
        best.value = value;
        best.mean = mean[r];
        best.variance = variance[r];
        best.grid_index = first + r;
      }
    }
  }
  if (best.grid_index < 0) throw Error("bo: acquisition is not finite anywhere on the grid");
  best.unit_point = grid.unit_point(best.grid_index);
  return best;
}

namespace {

struct LocalProblem {
  const GaussianProcess* gp;
  const Acquisition* acquisition;
};

double acquisition_objective(unsigned count, const double* x, double* grad, void* data) {
  const auto& problem = *static_cast<LocalProblem*>(data);
  const Eigen::Map<const Eigen::VectorXd> point(x, count);
  double mean, variance;
  Eigen::VectorXd mean_gradient, variance_gradient;
  problem.gp->predict_with_gradient(point, mean, variance, mean_gradient, variance_gradient);
  double d_mean, d_variance;
  const double value = problem.acquisition->value(mean, variance, d_mean, d_variance);
  if (grad) {
    Eigen::Map<Eigen::VectorXd> g(grad, count);
    g = d_mean * mean_gradient + d_variance * variance_gradient;
  }
  return value;
}

// Runs one NLopt search from x (in place); failures of the line search keep the last point.
void run_search(nlopt::algorithm algorithm, std::vector<double>& x, int max_evaluations, LocalProblem& problem,
                const UnitBox& region) {
  const auto n = static_cast<unsigned>(x.size());
  nlopt::opt optimizer(algorithm, n);
  optimizer.set_lower_bounds(std::vector<double>(region.lower.data(), region.lower.data() + n));
  optimizer.set_upper_bounds(std::vector<double>(region.upper.data(), region.upper.data() + n));
  optimizer.set_min_objective(acquisition_objective, &problem);
  optimizer.set_maxeval(max_evaluations);
  if (algorithm == nlopt::LD_LBFGS) {
    optimizer.set_ftol_rel(1e-12);
    optimizer.set_xtol_rel(1e-9);
  }
  const std::vector<double> start = x;
  double value = 0.0;
  try {
    optimizer.optimize(x, value);
  } catch (const std::exception&) {
    for (double v : x)
      if (!std::isfinite(v)) {
        x = start;
        break;
      }
  }
}

// Perturbation scales around the best samples (unit cube), drawn log-uniformly: the EI peak
// beside the incumbent narrows as the posterior sharpens near a minimum, and fixed scales
// (formerly 0.02 and 0.1) almost never land in it late in a run, so L-BFGS started from a flat
// EI region and the search missed the peak (Branin, `bench bo` seed 109: in 9 of the last 20
// steps a dense search found 1.4-10x more EI than the polished point had). 1e-4 is about the
// unit-cube distance that a 1e-7 regret corresponds to on Branin-like curvatures.
constexpr double kMinPerturbation = 1e-4;
constexpr double kMaxPerturbation = 0.1;

// Uniform random candidates in the region, then Gaussian perturbations of the (up to) five
// best samples, kept in the region: the acquisition minimum is often just beside them.
Eigen::MatrixXd candidate_points(const GaussianProcess& gp, const ContinuousSearchSettings& settings, Random& random,
                                 const UnitBox& region) {
  const int dim = gp.dimension();
  const Eigen::Index n = gp.sample_count();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index a, Eigen::Index b) { return gp.targets()[a] < gp.targets()[b]; });
  const Eigen::Index anchors = std::min<Eigen::Index>(n, 5);
  Eigen::MatrixXd candidates(settings.candidates + anchors * settings.local_candidates, dim);
  for (Eigen::Index i = 0; i < settings.candidates; ++i)
    for (int d = 0; d < dim; ++d) candidates(i, d) = random.uniform(region.lower[d], region.upper[d]);
  const double log_min = std::log(kMinPerturbation), log_max = std::log(kMaxPerturbation);
  Eigen::Index row = settings.candidates;
  for (Eigen::Index a = 0; a < anchors; ++a) {
    const auto anchor = gp.inputs().row(order[static_cast<std::size_t>(a)]);
    for (int c = 0; c < settings.local_candidates; ++c, ++row) {
      const double scale = std::exp(random.uniform(log_min, log_max));
      for (int d = 0; d < dim; ++d)
        candidates(row, d) = std::clamp(anchor[d] + scale * random.normal(), region.lower[d], region.upper[d]);
    }
  }
  return candidates;
}

}  // namespace

AcquisitionMinimum minimize_continuous(const GaussianProcess& gp, const Acquisition& acquisition,
                                       const ContinuousSearchSettings& settings, Random& random, const UnitBox* region) {
  check_settings(settings);
  const int dim = gp.dimension();
  const UnitBox box = region ? *region : UnitBox{Eigen::VectorXd::Zero(dim), Eigen::VectorXd::Ones(dim)};
  if (box.lower.size() != dim || box.upper.size() != dim || !(box.lower.array() <= box.upper.array()).all() ||
      (box.lower.array() < 0.0).any() || (box.upper.array() > 1.0).any())
    throw Error("bo: the acquisition search region must be a box within the unit cube of the GP's dimension");
  const Eigen::MatrixXd candidates = candidate_points(gp, settings, random, box);
  const Eigen::Index total = candidates.rows();
  Eigen::VectorXd mean(total), variance(total), score(total);
  gp.predict(candidates, mean, variance);
  for (Eigen::Index i = 0; i < total; ++i) score[i] = acquisition.value(mean[i], variance[i]);
  std::vector<Eigen::Index> ranked(static_cast<std::size_t>(total));
  std::iota(ranked.begin(), ranked.end(), Eigen::Index{0});
  const auto starts = std::min<std::size_t>(static_cast<std::size_t>(settings.local_starts), ranked.size());
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(starts), ranked.end(),
                    [&](Eigen::Index a, Eigen::Index b) { return score[a] < score[b] || (score[a] == score[b] && a < b); });

  LocalProblem problem{&gp, &acquisition};
  AcquisitionMinimum best;
  best.value = std::numeric_limits<double>::infinity();
  auto consider = [&](const std::vector<double>& x) {
    const Eigen::Map<const Eigen::VectorXd> point(x.data(), dim);
    double m, v;
    Eigen::VectorXd gm, gv;
    gp.predict_with_gradient(point, m, v, gm, gv);
    const double value = acquisition.value(m, v);
    if (value < best.value) {
      best.value = value;
      best.mean = m;
      best.variance = v;
      best.unit_point = point;
    }
  };
  if (settings.method == ContinuousMethod::direct_l) {
    const Eigen::VectorXd middle = 0.5 * (box.lower + box.upper);
    std::vector<double> x(middle.data(), middle.data() + dim);
    run_search(nlopt::GN_DIRECT_L, x, settings.max_evaluations, problem, box);
    run_search(nlopt::LD_LBFGS, x, settings.max_evaluations, problem, box);
    consider(x);
  }
  for (std::size_t s = 0; s < starts; ++s) {
    const Eigen::Index i = ranked[s];
    std::vector<double> x(static_cast<std::size_t>(dim));
    for (int d = 0; d < dim; ++d) x[static_cast<std::size_t>(d)] = candidates(i, d);
    consider(x);  // the candidate itself, in case the local search does not improve on it
    run_search(nlopt::LD_LBFGS, x, settings.max_evaluations, problem, box);
    consider(x);
  }
  if (!std::isfinite(best.value)) throw Error("bo: acquisition is not finite at any candidate");
  return best;
}

}  // namespace wbtune::bo
