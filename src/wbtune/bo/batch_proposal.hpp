#pragma once
// A batch of points to evaluate at the same time (`optimize --parallel N`), before any of
// their costs is known: the first is the optimiser's own suggestion; each further one is what
// a copy of the optimiser suggests once the points before it are observed at a made-up cost,
// the "lie" of settings.batch_lie (constant liar, the default, or Kriging believer;
// Ginsbourger, Le Riche & Carraro 2010). The lie is observed on the copy only
// (observe_believed: in the GP, not in the trust region's counters, so every point of a batch
// is searched in the same region): the optimiser itself is left as it was, and its caller
// observes the real costs, in the batch's order, when they come in.
// Deterministic: the same optimiser state gives the same batch. During the initial design the
// points are the design's next ones, whatever the lies.
#include "wbtune/bo/bayesian_optimizer.hpp"

#include <Eigen/Core>

#include <vector>

namespace wbtune::bo {

struct BatchPoint {
  Eigen::VectorXd x;  // real units
  // Of the suggestion that proposed x (percent, see BoSuggestion), none for a design point.
  std::optional<double> confidence;
};

// 1 to `size` points; throws wbtune::Error for size < 1. Calls bo.suggest() (which is
// idempotent until the next observe()). The batch ends early when the next point would repeat
// one of it: a deterministic trial run twice at once teaches nothing.
std::vector<BatchPoint> propose_batch(BayesianOptimizer& bo, int size);

// Up to `size` points to evaluate beside `running`, a point bo has not observed yet (whose
// cost the caller observes first, before these): proposed by a copy of bo that observed
// `running` at its lie. Empty for size < 1. bo itself is not changed.
std::vector<BatchPoint> propose_alongside(const BayesianOptimizer& bo, const Eigen::VectorXd& running, int size);

// The made-up cost of x for settings.batch_lie, in the caller's output units.
double batch_lie(const BayesianOptimizer& bo, const Eigen::VectorXd& x);

}  // namespace wbtune::bo
