#include "wbtune/experience/contextual_model.hpp"

#include "wbtune/bo/hyperparameter_policy.hpp"
#include "wbtune/bo/random.hpp"
#include "wbtune/bo/sobol_sequence.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>

namespace wbtune::experience {

namespace {

constexpr double kLatentVariance = 4.0;  // the classifier's prior variance, as BO's safe search
constexpr double kSmallestGoalError = 1e-4;  // m: a goal error is floored here before the log
constexpr int kCandidates = 384;
constexpr int kRefinedStarts = 3;
constexpr int kRefineEvaluations = 60;

double goal_target(double goal_error, double tolerance) { return std::log(std::max(goal_error, kSmallestGoalError) / tolerance); }

void check_box(const Eigen::VectorXd& low, const Eigen::VectorXd& high, const char* what) {
  if (low.size() != high.size() || !low.allFinite() || !high.allFinite() || !(high.array() > low.array()).all())
    throw Error(std::string("experience model: the ") + what + " box must have finite low < high in every dimension");
}

}  // namespace

ContextualModel::ContextualModel(ModelBoxes boxes, const std::vector<ContextualSample>& samples, std::uint64_t seed)
    : boxes_(std::move(boxes)),
      seed_(seed),
      gp_(static_cast<int>(boxes_.omega_low.size() + boxes_.context_low.size()),
          bo::Kernel(bo::KernelType::matern52, Eigen::VectorXd::Constant(1, 0.3), 1.0), 1e-4) {
  check_box(boxes_.omega_low, boxes_.omega_high, "omega");
  check_box(boxes_.context_low, boxes_.context_high, "context");
  if (!(boxes_.goal_tolerance > 0.0)) throw Error("experience model: the goal tolerance must be > 0");
  for (const ContextualSample& s : samples) {
    inputs_.conservativeResize(inputs_.rows() + 1, gp_.dimension());
    inputs_.row(inputs_.rows() - 1) = unit_input(s.omega, s.context, "an experience trial").transpose();
    samples_.push_back(s);
  }
  if (std::none_of(samples_.begin(), samples_.end(), [](const ContextualSample& s) { return s.closest_goal_error_m.has_value(); }))
    throw Error("experience model: no trial with a goal error to learn from (" + std::to_string(samples_.size()) + " trials)");
  fit_hyperparameters();
  refit_posteriors();
}

Eigen::VectorXd ContextualModel::unit_input(const Eigen::VectorXd& omega, const Eigen::VectorXd& context, const char* what) const {
  if (omega.size() != boxes_.omega_low.size() || context.size() != boxes_.context_low.size())
    throw Error(std::string("experience model: ") + what + " has " + std::to_string(omega.size()) + " omega and " +
                std::to_string(context.size()) + " context values, the model " + std::to_string(boxes_.omega_low.size()) +
                " and " + std::to_string(boxes_.context_low.size()));
  Eigen::VectorXd unit(gp_.dimension());
  unit.head(omega.size()) = ((omega - boxes_.omega_low).array() / (boxes_.omega_high - boxes_.omega_low).array()).matrix();
  unit.tail(context.size()) = ((context - boxes_.context_low).array() / (boxes_.context_high - boxes_.context_low).array()).matrix();
  // Slightly outside is kept (a store's context range may be narrower than another run's); far
  // outside or not finite is a mistake.
  if (!unit.allFinite() || (unit.array() < -1.0).any() || (unit.array() > 2.0).any())
    throw Error(std::string("experience model: ") + what + " lies far outside the boxes (unit coordinates " +
                joined(std::vector<double>(unit.data(), unit.data() + unit.size()), [](double v) { return number_text(v); }) + ")");
  return unit;
}

void ContextualModel::goal_samples(Eigen::MatrixXd& x, Eigen::VectorXd& y) const {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < samples_.size(); ++i)
    if (samples_[i].closest_goal_error_m) rows.push_back(i);
  x.resize(static_cast<Eigen::Index>(rows.size()), gp_.dimension());
  y.resize(x.rows());
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    const std::size_t i = rows[static_cast<std::size_t>(r)];
    x.row(r) = inputs_.row(static_cast<Eigen::Index>(i));
    y(r) = goal_target(*samples_[i].closest_goal_error_m, boxes_.goal_tolerance);
  }
}

void ContextualModel::fit_hyperparameters() {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  goal_samples(x, y);
  const double centre = y.mean();
  const double variance = std::max((y.array() - centre).square().mean(), 1e-4);
  bo::LikelihoodFitSettings settings;
  settings.starts = 3;
  settings.max_evaluations = 100;
  settings.min_signal_variance = 1e-3;
  settings.max_signal_variance = 100.0;
  settings.max_noise_variance = variance;
  settings.min_noise_variance = 1e-6;
  settings.max_length_scale = 10.0;
  settings.min_length_scale = 0.02;
  bo::Random random(seed_);
  const bo::Kernel start(bo::KernelType::matern52, Eigen::VectorXd::Constant(gp_.dimension(), 0.3), variance);
  const bo::FittedHyperparameters fit =
      bo::fit_maximum_likelihood(start, 0.05 * variance, x, (y.array() - centre).matrix(), 1e-8, settings, random, true);
  gp_.set_hyperparameters(fit.kernel, fit.noise_variance);
  classifier_scales_.clear();
  for (double factor : {0.5, 1.0, 2.0}) classifier_scales_.push_back(fit.kernel.length_scales() * factor);
  for (double shared : {0.2, 0.4, 0.8}) classifier_scales_.push_back(Eigen::VectorXd::Constant(1, shared));
}

void ContextualModel::refit_posteriors() {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  goal_samples(x, y);
  gp_.set_samples(x, y);
  mean_ = gp_.generalized_least_squares_mean();
  gp_.set_targets(y, mean_);
  refit_classifier();
}

void ContextualModel::refit_classifier() {
  std::vector<bool> failed;
  for (const ContextualSample& s : samples_) failed.push_back(s.failed);
  const auto count = std::count(failed.begin(), failed.end(), true);
  failures_.reset();
  if (count == 0 || count == static_cast<std::ptrdiff_t>(failed.size())) return;
  // The kernel is chosen among the candidates once; later trials keep it (one Laplace fit each).
  if (!classifier_kernel_) {
    failures_ = bo::fit_failure_classifier(inputs_, failed, bo::KernelType::matern52, classifier_scales_, kLatentVariance);
    classifier_kernel_ = failures_->kernel();
    return;
  }
  failures_.emplace(*classifier_kernel_, inputs_, failed, bo::prior_mean_for_rate(bo::failure_rate(failed), kLatentVariance));
}

void ContextualModel::add(const ContextualSample& sample) {
  inputs_.conservativeResize(inputs_.rows() + 1, gp_.dimension());
  inputs_.row(inputs_.rows() - 1) = unit_input(sample.omega, sample.context, "a trial").transpose();
  samples_.push_back(sample);
  if (sample.closest_goal_error_m) {
    // One row more of the factor (O(n^2)), then the mean again for all targets (O(n^2)).
    Eigen::VectorXd targets(gp_.sample_count() + 1);
    targets.head(gp_.sample_count()) = gp_.targets();
    targets(gp_.sample_count()) = goal_target(*sample.closest_goal_error_m, boxes_.goal_tolerance);
    gp_.add_sample(inputs_.row(inputs_.rows() - 1).transpose(), targets(targets.size() - 1));
    mean_ = gp_.generalized_least_squares_mean();
    gp_.set_targets(targets, mean_);
  }
  refit_classifier();
}

Eigen::VectorXd ContextualModel::unit_success(const Eigen::MatrixXd& unit_omegas, const Eigen::VectorXd& unit_context) const {
  Eigen::MatrixXd points(unit_omegas.rows(), gp_.dimension());
  points.leftCols(unit_omegas.cols()) = unit_omegas;
  points.rightCols(unit_context.size()) = unit_context.transpose().replicate(unit_omegas.rows(), 1);
  Eigen::VectorXd mean(points.rows()), variance(points.rows());
  gp_.predict(points, mean, variance);
  Eigen::VectorXd p(points.rows());
  for (Eigen::Index i = 0; i < p.size(); ++i)
    p(i) = bo::normal_cdf(-mean(i) / std::sqrt(std::max(variance(i), 0.0) + gp_.noise_variance()));
  if (failures_) p.array() *= 1.0 - failures_->failure_probability(points).array();
  return p;
}

Eigen::VectorXd ContextualModel::success_probability(const Eigen::MatrixXd& omegas, const Eigen::VectorXd& context) const {
  Eigen::MatrixXd unit(omegas.rows(), omegas.cols());
  Eigen::VectorXd unit_context;
  for (Eigen::Index r = 0; r < omegas.rows(); ++r) {
    const Eigen::VectorXd u = unit_input(omegas.row(r).transpose(), context, "a queried point");
    unit.row(r) = u.head(omegas.cols()).transpose();
    unit_context = u.tail(context.size());
  }
  if (omegas.rows() == 0) return {};
  return unit_success(unit, unit_context);
}

Recommendation ContextualModel::best(const Eigen::VectorXd& context) const {
  const Eigen::Index d = boxes_.omega_low.size();
  const Eigen::VectorXd unit_context = unit_input(boxes_.omega_low, context, "the context asked for").tail(context.size());
  // Candidates: quasi-random points, and the omegas of every success (in whatever context).
  bo::SobolSequence sobol(static_cast<int>(d));
  std::vector<Eigen::VectorXd> candidates;
  for (int i = 0; i < kCandidates; ++i) candidates.push_back(sobol.next());
  for (std::size_t i = 0; i < samples_.size(); ++i)
    if (samples_[i].success) candidates.push_back(inputs_.row(static_cast<Eigen::Index>(i)).head(d).transpose().cwiseMax(0.0).cwiseMin(1.0));
  Eigen::MatrixXd unit(static_cast<Eigen::Index>(candidates.size()), d);
  for (std::size_t i = 0; i < candidates.size(); ++i) unit.row(static_cast<Eigen::Index>(i)) = candidates[i].transpose();
  const Eigen::VectorXd p = unit_success(unit, unit_context);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(p.size()));
  for (Eigen::Index i = 0; i < p.size(); ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return p(a) > p(b); });

  Eigen::VectorXd best_unit = unit.row(order.front()).transpose();
  double best_p = p(order.front());
  struct Objective {
    const ContextualModel* model;
    const Eigen::VectorXd* context;
  } objective{this, &unit_context};
  const auto log_success = [](const std::vector<double>& x, std::vector<double>&, void* data) {
    const auto* o = static_cast<const Objective*>(data);
    const Eigen::Map<const Eigen::RowVectorXd> row(x.data(), static_cast<Eigen::Index>(x.size()));
    return std::log(std::max(o->model->unit_success(row, *o->context)(0), 1e-300));
  };
  for (int start = 0; start < kRefinedStarts && start < static_cast<int>(order.size()); ++start) {
    nlopt::opt local(nlopt::LN_BOBYQA, static_cast<unsigned>(d));
    local.set_lower_bounds(std::vector<double>(static_cast<std::size_t>(d), 0.0));
    local.set_upper_bounds(std::vector<double>(static_cast<std::size_t>(d), 1.0));
    local.set_max_objective(log_success, &objective);
    local.set_maxeval(kRefineEvaluations);
    local.set_initial_step(0.05);
    const Eigen::VectorXd from = unit.row(order[static_cast<std::size_t>(start)]).transpose();
    std::vector<double> x(from.data(), from.data() + d);
    double value = 0.0;
    try {
      local.optimize(x, value);
    } catch (const std::exception&) {
      continue;  // a round-off stop keeps the candidate, which was scored above
    }
    const double refined = std::exp(value);
    if (refined > best_p) {
      best_p = refined;
      best_unit = Eigen::Map<const Eigen::VectorXd>(x.data(), d);
    }
  }
  Recommendation r;
  r.omega = (boxes_.omega_low.array() + best_unit.array() * (boxes_.omega_high - boxes_.omega_low).array()).matrix();
  r.success_probability = best_p;
  Eigen::MatrixXd point(1, gp_.dimension());
  point << best_unit.transpose(), unit_context.transpose();
  Eigen::VectorXd mean(1), variance(1);
  gp_.predict(point, mean, variance);
  r.goal_error_m = boxes_.goal_tolerance * std::exp(mean(0));
  return r;
}

}  // namespace wbtune::experience
