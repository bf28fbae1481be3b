#include "wbtune/bo/trust_region.hpp"

#include "wbtune/common/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace wbtune::bo {

namespace {

void fail(const std::string& field, const std::string& expected, double value) {
  std::ostringstream msg;
  msg << "bo settings: trust_region." << field << " must be " << expected << ", got " << value;
  throw Error(msg.str());
}

}  // namespace

void check_settings(const TrustRegionSettings& s) {
  if (!(s.min_length > 0.0) || !std::isfinite(s.min_length)) fail("min_length", "a finite value > 0", s.min_length);
  if (!(s.initial_length >= s.min_length) || !std::isfinite(s.initial_length))
    fail("initial_length", "finite and >= min_length", s.initial_length);
  if (!(s.max_length >= s.initial_length) || !std::isfinite(s.max_length))
    fail("max_length", "finite and >= initial_length", s.max_length);
  if (s.success_tolerance < 1) fail("success_tolerance", ">= 1", s.success_tolerance);
  if (s.failure_tolerance < 0) fail("failure_tolerance", ">= 0 (0: max(4, dimension))", s.failure_tolerance);
  if (!(s.improvement >= 0.0) || !std::isfinite(s.improvement)) fail("improvement", "a finite value >= 0", s.improvement);
}

TrustRegionState replay_trust_region(const TrustRegionSettings& s, const std::vector<double>& costs,
                                     const std::vector<bool>& failed, int design_count, int dimension) {
  if (costs.size() != failed.size()) throw Error("bo: trust region: costs and failure flags differ in length");
  const int failure_tolerance = s.failure_tolerance > 0 ? s.failure_tolerance : std::max(4, dimension);
  TrustRegionState state;
  state.length = s.initial_length;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < costs.size(); ++i) {
    const bool better = !failed[i] && (!std::isfinite(best) || costs[i] < best - s.improvement * std::abs(best));
    if (!failed[i]) best = std::min(best, costs[i]);
    if (static_cast<int>(i) < design_count) continue;
    if (better) {
      ++state.successes;
      state.failures = 0;
    } else {
      ++state.failures;
      state.successes = 0;
    }
    if (state.successes == s.success_tolerance) {
      state.length = std::min(2.0 * state.length, s.max_length);
      state.successes = 0;
    } else if (state.failures == failure_tolerance) {
      state.length /= 2.0;
      state.failures = 0;
      if (state.length < s.min_length) {
        state.length = s.initial_length;
        ++state.restarts;
      }
    }
  }
  return state;
}

UnitBox trust_region_box(const Eigen::VectorXd& centre, const Eigen::VectorXd& length_scales, double length) {
  if (centre.size() == 0 || (length_scales.size() != centre.size() && length_scales.size() != 1))
    throw Error("bo: trust region: the centre and the length scales differ in size");
  // One shared length scale gives equal weights; ARD stretches the box along the long ones.
  const Eigen::VectorXd ls = length_scales.size() == 1 ? Eigen::VectorXd::Constant(centre.size(), length_scales(0))
                                                       : length_scales;
  const Eigen::ArrayXd weights = ls.array() / std::exp(ls.array().log().mean());
  UnitBox box;
  box.lower = (centre.array() - 0.5 * length * weights).cwiseMax(0.0).matrix();
  box.upper = (centre.array() + 0.5 * length * weights).cwiseMin(1.0).matrix();
  return box;
}

}  // namespace wbtune::bo
