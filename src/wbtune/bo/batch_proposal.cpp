#include "wbtune/bo/batch_proposal.hpp"

#include "wbtune/common/error.hpp"

#include <algorithm>
#include <string>

namespace wbtune::bo {

namespace {

// The confidence of the suggestion bo just made, none when it was a design point.
std::optional<double> suggestion_confidence(const BayesianOptimizer& bo, const Eigen::VectorXd& x) {
  const std::optional<BoSuggestion>& last = bo.last_bo_suggestion();
  if (!last || (last->x - x).cwiseAbs().maxCoeff() > 0.0) return std::nullopt;
  return last->confidence;
}

}  // namespace

double batch_lie(const BayesianOptimizer& bo, const Eigen::VectorXd& x) {
  const std::vector<Observation>& seen = bo.observations();
  if (seen.empty()) return 0.0;
  // Failed trials' penalties are no cost the batch should believe in: the lies are taken from
  // the trials that ended normally when there are any.
  double lowest = seen.front().y, highest = seen.front().y;
  bool any_success = false;
  for (const Observation& o : seen) {
    if (o.failed) continue;
    lowest = any_success ? std::min(lowest, o.y) : o.y;
    highest = any_success ? std::max(highest, o.y) : o.y;
    any_success = true;
  }
  switch (bo.settings().batch_lie) {
    case BatchLie::constant_liar_min: return lowest;
    case BatchLie::constant_liar_max: return highest;
    case BatchLie::kriging_believer: {
      Eigen::VectorXd mean, variance;
      bo.predict(x.transpose(), mean, variance);
      // The posterior mean can reach past what was observed (an extrapolating learned mean);
      // the lie stays within the observed range.
      return std::clamp(mean(0), lowest, highest);
    }
  }
  return lowest;
}

namespace {

bool in_batch(const std::vector<BatchPoint>& batch, const Eigen::VectorXd& x) {
  return std::any_of(batch.begin(), batch.end(), [&](const BatchPoint& p) { return (p.x - x).cwiseAbs().maxCoeff() == 0.0; });
}

// Appends to `batch` until it has `size` points: believer observes the last one at its lie and
// proposes the next.
void extend_batch(BayesianOptimizer& believer, std::vector<BatchPoint>& batch, std::size_t size) {
  while (batch.size() < size) {
    const Eigen::VectorXd& previous = batch.back().x;
    believer.observe_believed(previous, batch_lie(believer, previous));
    const Eigen::VectorXd next = believer.suggest();
    if (in_batch(batch, next)) return;
    batch.push_back({next, suggestion_confidence(believer, next)});
  }
}

}  // namespace

std::vector<BatchPoint> propose_batch(BayesianOptimizer& bo, int size) {
  if (size < 1) throw Error("bo: a batch needs at least 1 point, got " + std::to_string(size));
  std::vector<BatchPoint> batch;
  const Eigen::VectorXd first = bo.suggest();
  batch.push_back({first, suggestion_confidence(bo, first)});
  if (size == 1) return batch;
  BayesianOptimizer believer = bo;
  extend_batch(believer, batch, static_cast<std::size_t>(size));
  return batch;
}

std::vector<BatchPoint> propose_alongside(const BayesianOptimizer& bo, const Eigen::VectorXd& running, int size) {
  if (size < 1) return {};
  BayesianOptimizer believer = bo;
  std::vector<BatchPoint> batch{{running, std::nullopt}};
  extend_batch(believer, batch, static_cast<std::size_t>(size) + 1);
  batch.erase(batch.begin());
  return batch;
}

}  // namespace wbtune::bo
