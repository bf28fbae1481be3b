#include "wbtune/bo/safe_search.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace wbtune::bo {
namespace {

const EnumNames<SafetyMode>& safety_mode_names() {
  static const EnumNames<SafetyMode> names{
      {SafetyMode::off, "off"}, {SafetyMode::bound, "bound"}, {SafetyMode::expand, "expand"}};
  return names;
}

void refuse(const std::string& field, double value, const std::string& expected) {
  std::ostringstream msg;
  msg << "bo settings: safety." << field << " is " << value << "; expected " << expected;
  throw Error(msg.str());
}

// Perturbations of up to 20 safe trials (the newest), at log-uniform scales from 1e-3
// (refining beside a safe optimum) to 0.3 of the unit cube (widening; expand: its radius):
// 50 around each beside the uniform candidates, or in expand mode the candidates shared
// among them (at least 50 each).
constexpr int kAnchors = 20;
constexpr int kPerAnchor = 50;
constexpr double kMinScale = 1e-3, kMaxScale = 0.3;

}  // namespace

std::string to_string(SafetyMode mode) { return safety_mode_names().name(mode); }
SafetyMode safety_mode_from_string(const std::string& name) { return safety_mode_names().parse(name, "bo settings: safety.mode"); }

void check_settings(const SafetySettings& s) {
  if (!(s.max_failure_probability > 0.0 && s.max_failure_probability < 1.0))
    refuse("max_failure_probability", s.max_failure_probability, "a probability strictly between 0 and 1");
  if (!(s.expansion_radius > 0.0 && s.expansion_radius <= 1.0))
    refuse("expansion_radius", s.expansion_radius, "a unit-cube distance in (0, 1]");
  if (!(s.risk_tolerance >= 0.0 && s.risk_tolerance < 1.0)) refuse("risk_tolerance", s.risk_tolerance, "a value in [0, 1)");
  if (!(s.latent_variance > 0.0 && std::isfinite(s.latent_variance)))
    refuse("latent_variance", s.latent_variance, "a finite value > 0");
  if (s.candidates < 1) refuse("candidates", s.candidates, "at least 1");
}

Eigen::MatrixXd safe_candidates(const SafetySettings& settings, const Eigen::MatrixXd& inputs,
                                const std::vector<bool>& failed, Random& random, const UnitBox* region) {
  const auto dim = inputs.cols();
  const Eigen::VectorXd lower = region ? region->lower : Eigen::VectorXd::Zero(dim);
  const Eigen::VectorXd upper = region ? region->upper : Eigen::VectorXd::Ones(dim);
  std::vector<Eigen::Index> safe;
  for (Eigen::Index i = inputs.rows() - 1; i >= 0 && static_cast<int>(safe.size()) < kAnchors; --i)  // the newest first
    if (!failed[static_cast<std::size_t>(i)]) safe.push_back(i);
  const bool expanding = settings.mode == SafetyMode::expand && !safe.empty();
  const Eigen::Index uniform = expanding ? 0 : settings.candidates;
  const Eigen::Index per_anchor = expanding ? std::max<Eigen::Index>(kPerAnchor, settings.candidates / static_cast<Eigen::Index>(safe.size())) : kPerAnchor;
  Eigen::MatrixXd out(uniform + per_anchor * static_cast<Eigen::Index>(safe.size()), dim);
  for (Eigen::Index i = 0; i < uniform; ++i)
    for (Eigen::Index d = 0; d < dim; ++d) out(i, d) = random.uniform(lower[d], upper[d]);
  Eigen::Index row = uniform;
  const double log_min = std::log(kMinScale), log_max = std::log(expanding ? settings.expansion_radius : kMaxScale);
  for (Eigen::Index anchor : safe) {
    for (Eigen::Index c = 0; c < per_anchor; ++c, ++row) {
      const double scale = std::exp(random.uniform(std::min(log_min, log_max), log_max));
      for (Eigen::Index d = 0; d < dim; ++d) {
        double step = scale * random.normal();
        if (expanding) step = std::clamp(step, -settings.expansion_radius, settings.expansion_radius);
        out(row, d) = std::clamp(inputs(anchor, d) + step, lower[d], upper[d]);
      }
    }
  }
  return out;
}

SafeChoice choose_safe_point(const GaussianProcess& gp, const Acquisition& acquisition, const FailureClassifier& classifier,
                             const Eigen::MatrixXd& candidates, const SafetySettings& settings,
                             const std::function<bool(const Eigen::VectorXd&)>& excluded) {
  const Eigen::Index n = candidates.rows();
  Eigen::VectorXd mean(n), variance(n);
  gp.predict(candidates, mean, variance);
  const Eigen::VectorXd risk = classifier.failure_probability(candidates);
  std::vector<bool> allowed(static_cast<std::size_t>(n));
  double least_risk = std::numeric_limits<double>::infinity();
  SafeChoice choice;
  for (Eigen::Index i = 0; i < n; ++i) {
    allowed[static_cast<std::size_t>(i)] = !excluded(candidates.row(i).transpose());
    if (!allowed[static_cast<std::size_t>(i)]) continue;
    least_risk = std::min(least_risk, risk[i]);
    if (risk[i] <= settings.max_failure_probability) ++choice.safe_candidates;
  }
  choice.meets_bound = choice.safe_candidates > 0;
  // Every candidate repeats a trial (a tiny region): the candidates are all there is.
  if (!std::isfinite(least_risk)) {
    std::fill(allowed.begin(), allowed.end(), true);
    least_risk = risk.minCoeff();
  }
  const double limit = choice.meets_bound ? settings.max_failure_probability : least_risk + settings.risk_tolerance;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Index chosen = -1;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!allowed[static_cast<std::size_t>(i)] || risk[i] > limit) continue;
    const double value = acquisition.value(mean[i], variance[i]);
    if (chosen < 0 || value < best) {
      best = value;
      chosen = i;
    }
  }
  if (chosen < 0) chosen = 0;  // not reached: the least risky candidate is within its own limit
  choice.minimum.unit_point = candidates.row(chosen).transpose();
  choice.minimum.value = best;
  choice.minimum.mean = mean[chosen];
  choice.minimum.variance = variance[chosen];
  choice.failure_probability = risk[chosen];
  return choice;
}

}  // namespace wbtune::bo
