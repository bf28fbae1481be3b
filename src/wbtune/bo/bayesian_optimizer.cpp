#include "wbtune/bo/bayesian_optimizer.hpp"

#include "wbtune/bo/acquisition.hpp"
#include "wbtune/bo/hyperparameter_policy.hpp"
#include "wbtune/bo/initial_design.hpp"
#include "wbtune/common/error.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <sstream>

namespace wbtune::bo {
namespace {

Kernel initial_kernel(const Settings& s, int dimension) {
  const Eigen::Index count = s.ard ? dimension : 1;
  return Kernel(s.kernel, Eigen::VectorXd::Constant(count, s.length_scale), s.signal_variance);
}

std::vector<int> grid_steps(const Settings& s, int dimension) {
  if (!s.grid_steps.empty()) return s.grid_steps;
  return std::vector<int>(static_cast<std::size_t>(dimension), s.grid_steps_per_dimension);
}

// from_state's check of a saved vector's size, naming the field.
void check_size(const Eigen::VectorXd& v, Eigen::Index size, const std::string& field) {
  if (v.size() == size) return;
  std::ostringstream msg;
  msg << "bo state: " << field << " has " << v.size() << " entries; expected " << size;
  throw Error(msg.str());
}

// GP-LCB with a huge constant kappa: its minimum is the posterior variance's maximum.
Acquisition variance_acquisition(int dimension) {
  AcquisitionSettings explore;
  explore.type = AcquisitionType::lcb_std;
  explore.kappa_schedule = KappaSchedule::constant;
  explore.kappa = 1e8;
  return Acquisition(explore, 1, dimension, 0.0);
}

Settings checked(Settings settings, int dimension) {
  check_settings(settings, dimension);
  return settings;
}

}  // namespace

BayesianOptimizer::BayesianOptimizer(SearchSpace space, Settings settings, std::optional<Eigen::VectorXd> default_point)
    : space_(std::move(space)),
      settings_(checked(std::move(settings), space_.dimension())),
      default_point_(std::move(default_point)),
      gp_(space_.dimension(), initial_kernel(settings_, space_.dimension()),
          settings_.noise_variance, 0.0, settings_.jitter),
      random_(settings_.seed) {
  const int d = space_.dimension();
  if (settings_.hyperparameters == HyperparameterPolicy::data_driven_length_scales && !settings_.ard)
    throw Error("bo settings: hyperparameters data_driven_length_scales gives one length scale per dimension; set ard = true");
  if (default_point_) space_.check_point(*default_point_, "default point");
  const Eigen::MatrixXd extra = make_initial_design(settings_.initial_design, settings_.initial_points, d, random_);
  const Eigen::Index first = default_point_ ? 1 : 0;
  design_.resize(first + extra.rows(), d);
  if (default_point_) design_.row(0) = space_.to_unit(*default_point_).transpose();
  design_.bottomRows(extra.rows()) = extra;
  if (settings_.search == AcquisitionSearch::grid) grid_.emplace(grid_steps(settings_, d));
}

int BayesianOptimizer::initial_count() const {
  // The first sample is always "initial": a model needs one before BO can start.
  return std::max<int>(1, static_cast<int>(design_.rows()));
}

int BayesianOptimizer::iteration_count() const {
  return std::max(0, static_cast<int>(ys_.size()) - initial_count());
}

std::vector<double> BayesianOptimizer::modelled_costs() const { return imputed_costs(ys_, failed_, settings_.failures); }

Eigen::VectorXd BayesianOptimizer::gp_targets() const {
  const std::vector<double> costs = modelled_costs();
  Eigen::VectorXd t(static_cast<Eigen::Index>(costs.size()));
  for (std::size_t i = 0; i < costs.size(); ++i) t[static_cast<Eigen::Index>(i)] = output_.to_gp(costs[i]);
  return t;
}

void BayesianOptimizer::update_output_transform() {
  const std::vector<double> costs = modelled_costs();
  double offset = 0.0;
  if (settings_.mean == MeanType::constant) offset = settings_.mean_value;
  // A learned mean is fitted on top of the centred outputs.
  if ((settings_.mean == MeanType::data_mean || settings_.mean == MeanType::learned) && !costs.empty()) {
    double sum = 0.0;
    for (double y : costs) sum += y;
    offset = sum / static_cast<double>(costs.size());
  }
  const OutputTransform transform =
      OutputTransform::fit(costs, offset, settings_.standardize_outputs, settings_.output_warping);
  // Imputed costs of earlier failures move with each new success, even under the same transform.
  const bool imputing = settings_.failures != FailureImputation::none &&
                        std::find(failed_.begin(), failed_.end(), true) != failed_.end();
  if (!(transform == output_) || imputing) {
    output_ = transform;
    gp_.set_targets(gp_targets(), 0.0);
  }
}

void BayesianOptimizer::update_learned_mean() {
  if (settings_.mean != MeanType::learned) return;
  gp_.set_targets(gp_.targets(), gp_.generalized_least_squares_mean());
}

void BayesianOptimizer::observe_believed(const Eigen::VectorXd& x, double y) {
  add_sample(x, y, false);
  ++believed_;
}

void BayesianOptimizer::observe(const Eigen::VectorXd& x, double y, bool failed) {
  if (believed_ > 0) throw Error("bo: a trial observed after a batch's lie; lies come last, in a copy (observe_believed)");
  add_sample(x, y, failed);
}

void BayesianOptimizer::add_sample(const Eigen::VectorXd& x, double y, bool failed) {
  space_.check_point(x, "observed x");
  if (!std::isfinite(y)) {
    std::ostringstream msg;
    msg << "bo: observed y is " << y << "; expected a finite cost";
    throw Error(msg.str());
  }
  observations_.push_back({x, y, failed});
  ys_.push_back(y);
  failed_.push_back(failed);
  gp_.add_sample(space_.to_unit(x), output_.to_gp(modelled_costs().back()));
  update_output_transform();
  update_learned_mean();
  pending_.reset();
  pending_repeats_ = -1;
}

void BayesianOptimizer::update_hyperparameters() {
  const Eigen::Index n = gp_.sample_count();
  switch (settings_.hyperparameters) {
    case HyperparameterPolicy::fixed: return;
    case HyperparameterPolicy::data_driven_length_scales:
      gp_.set_hyperparameters(
          Kernel(settings_.kernel, data_driven_length_scales(gp_.inputs(), settings_.data_driven), settings_.signal_variance),
          settings_.noise_variance);
      return;
    case HyperparameterPolicy::maximum_likelihood: {
      if (n < 2) return;
      if (samples_at_last_fit_ >= 0 && n - samples_at_last_fit_ < settings_.likelihood.refit_every) return;
      const double noise = settings_.likelihood.learn_noise ? gp_.noise_variance() : settings_.noise_variance;
      const FittedHyperparameters fit =
          fit_maximum_likelihood(gp_.kernel(), noise, gp_.inputs(), gp_.targets(), settings_.jitter,
                                 settings_.likelihood, random_, settings_.mean == MeanType::learned);
      gp_.set_hyperparameters(fit.kernel, settings_.likelihood.learn_noise ? fit.noise_variance : settings_.noise_variance);
      samples_at_last_fit_ = static_cast<long>(n);
      return;
    }
  }
}

double BayesianOptimizer::incumbent() const {
  if (gp_.sample_count() == 0) return 0.0;
  Eigen::VectorXd mean(gp_.sample_count()), variance(gp_.sample_count());
  gp_.predict(gp_.inputs(), mean, variance);
  return mean.minCoeff();
}

Eigen::VectorXd BayesianOptimizer::suggest() {
  if (pending_) return *pending_;
  const auto n = static_cast<Eigen::Index>(ys_.size());
  last_safety_.reset();
  if (n < design_.rows()) {
    if (safety_applies(settings_.safety) && real_sample_count() > 0) keep_design_point_safe(n);
    pending_ = (n == 0 && default_point_) ? *default_point_ : space_.from_unit(design_.row(n).transpose());
    return *pending_;
  }
  update_hyperparameters();
  update_learned_mean();  // the kernel may have changed
  const int iteration = std::max(1, static_cast<int>(n) - initial_count() + 1);
  const bool needs_incumbent = settings_.acquisition.type == AcquisitionType::expected_improvement ||
                               settings_.acquisition.type == AcquisitionType::probability_of_improvement;
  const Acquisition acquisition(settings_.acquisition, iteration, dimension(), needs_incumbent ? incumbent() : 0.0);
  const std::optional<UnitBox> region = trust_region();
  const UnitBox* in = region ? &*region : nullptr;
  AcquisitionMinimum minimum = grid_ ? minimize_on_grid(gp_, acquisition, *grid_)
                                     : minimize_continuous(gp_, acquisition, settings_.continuous, random_, in);
  pending_repeats_ = repeated_sample(minimum.unit_point);
  const Acquisition variance_search = variance_acquisition(dimension());  // for a repeat
  if (pending_repeats_ >= 0) {
    // The model puts its best guess on a point it has already seen and says noise is not the
    // reason: it learns nothing there. Go where it knows least instead (GP-LCB with a huge
    // kappa is the maximum of the posterior variance).
    minimum = grid_ ? minimize_on_grid(gp_, variance_search, *grid_)
                    : minimize_continuous(gp_, variance_search, settings_.continuous, random_, in);
    // With long length scales the variance peaks at the box's corners, sampled or not: then the
    // most uncertain of random points that repeat nothing.
    if (!grid_ && repeats_a_sample(minimum.unit_point)) minimum = least_known_new_point(variance_search, in);
  }
  if (safety_applies(settings_.safety) && real_sample_count() > 0)
    minimum = kept_safe(minimum, pending_repeats_ >= 0 ? variance_search : acquisition, in);
  // Rounding in from_unit may step a hair outside the box; the point is ours, so pin it.
  Eigen::VectorXd x = space_.from_unit(minimum.unit_point).cwiseMax(space_.lower()).cwiseMin(space_.upper());
  BoSuggestion s;
  s.x = x;
  s.confidence = (1.0 - minimum.variance / gp_.prior_variance()) * 100.0;
  const double slope = output_.from_gp_derivative(minimum.mean);
  s.mean = output_.from_gp(minimum.mean);
  s.variance = slope * slope * minimum.variance;
  s.acquisition = minimum.value;
  s.kappa = acquisition.kappa();
  s.iteration = iteration;
  last_bo_ = s;
  pending_ = x;
  return x;
}

AcquisitionMinimum BayesianOptimizer::least_known_new_point(const Acquisition& variance_search, const UnitBox* region) {
  const int d = dimension();
  const Eigen::Index count = settings_.continuous.candidates;
  Eigen::MatrixXd candidates(count, d);
  for (Eigen::Index i = 0; i < count; ++i)
    for (int k = 0; k < d; ++k)
      candidates(i, k) = region ? random_.uniform(region->lower[k], region->upper[k]) : random_.uniform();
  Eigen::VectorXd mean(count), variance(count);
  gp_.predict(candidates, mean, variance);
  AcquisitionMinimum best;
  best.value = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < count; ++i) {
    const double value = variance_search.value(mean[i], variance[i]);
    if (value >= best.value || repeats_a_sample(candidates.row(i).transpose())) continue;
    best.value = value;
    best.mean = mean[i];
    best.variance = variance[i];
    best.unit_point = candidates.row(i).transpose();
  }
  if (!std::isfinite(best.value)) {  // every candidate repeats a sample: the first one, then
    best.unit_point = candidates.row(0).transpose();
    best.mean = mean[0];
    best.variance = variance[0];
    best.value = variance_search.value(mean[0], variance[0]);
  }
  return best;
}

std::optional<FailureClassifier> BayesianOptimizer::failure_model() const {
  const auto n = static_cast<Eigen::Index>(real_sample_count());
  if (!safety_applies(settings_.safety) || n == 0) return std::nullopt;
  const std::vector<bool> failed = real_failures();
  // Length scales: the cost model's, shorter and longer (failures often follow the cost's
  // structure), and shared ones from local to global; the Laplace evidence picks one.
  std::vector<Eigen::VectorXd> scales;
  for (double factor : {0.5, 1.0, 2.0}) scales.push_back(gp_.kernel().length_scales() * factor);
  for (double shared : {0.1, 0.2, 0.4, 0.8}) scales.push_back(Eigen::VectorXd::Constant(1, shared));
  return fit_failure_classifier(gp_.inputs().topRows(n), failed, settings_.kernel, scales, settings_.safety.latent_variance);
}

AcquisitionMinimum BayesianOptimizer::kept_safe(const AcquisitionMinimum& minimum, const Acquisition& acquisition,
                                                const UnitBox* region) {
  const FailureClassifier model = *failure_model();
  const double risk = model.failure_probability(minimum.unit_point.transpose())[0];
  if (risk <= settings_.safety.max_failure_probability) {
    last_safety_ = SafetyVerdict{risk, true, false};
    return minimum;
  }
  const auto n = static_cast<Eigen::Index>(real_sample_count());
  const Eigen::MatrixXd random_points = safe_candidates(settings_.safety, gp_.inputs().topRows(n), real_failures(), random_, region);
  // The acquisition's own optimum stays a candidate: when nothing meets the bound it may be
  // among the least risky points.
  Eigen::MatrixXd candidates(random_points.rows() + 1, random_points.cols());
  candidates << minimum.unit_point.transpose(), random_points;
  const SafeChoice choice = choose_safe_point(gp_, acquisition, model, candidates, settings_.safety,
                                              [&](const Eigen::VectorXd& p) { return repeats_a_sample(p); });
  last_safety_ = SafetyVerdict{choice.failure_probability, choice.meets_bound, true};
  return choice.minimum;
}

void BayesianOptimizer::keep_design_point_safe(Eigen::Index row) {
  AcquisitionMinimum planned;
  planned.unit_point = design_.row(row).transpose();
  // Widening: the most uncertain of the safe points.
  design_.row(row) = kept_safe(planned, variance_acquisition(dimension()), nullptr).unit_point.transpose();
}

std::optional<UnitBox> BayesianOptimizer::trust_region() const {
  if (!settings_.trust_region.enabled || grid_ || ys_.size() == believed_) return std::nullopt;
  const auto real = static_cast<std::ptrdiff_t>(ys_.size() - believed_);
  const std::vector<double> costs(ys_.begin(), ys_.begin() + real);
  const std::vector<bool> failed(failed_.begin(), failed_.begin() + real);
  const TrustRegionState state = replay_trust_region(settings_.trust_region, costs, failed, initial_count(), dimension());
  Eigen::Index best = 0;
  gp_.targets().head(real).minCoeff(&best);  // the modelled costs: a failed trial is never better than a success
  return trust_region_box(gp_.inputs().row(best).transpose(), gp_.kernel().length_scales(), state.length);
}

Eigen::Index BayesianOptimizer::repeated_sample(const Eigen::VectorXd& unit_point) const {
  if (gp_.sample_count() == 0 || gp_.noise_variance() >= settings_.repeat_noise_variance) return -1;
  const Eigen::MatrixXd offsets = gp_.inputs().rowwise() - unit_point.transpose();
  Eigen::Index nearest = 0;
  if (settings_.min_suggestion_distance > 0.0 && offsets.rowwise().norm().minCoeff(&nearest) < settings_.min_suggestion_distance)
    return nearest;
  if (!(settings_.repeat_resolution > 0.0) || settings_.resolution.empty()) return -1;
  const auto dims = static_cast<Eigen::Index>(settings_.resolution.size());
  const Eigen::RowVectorXd half_widths =
      settings_.repeat_resolution * Eigen::Map<const Eigen::RowVectorXd>(settings_.resolution.data(), dims);
  for (Eigen::Index i = 0; i < offsets.rows(); ++i)
    if ((offsets.row(i).cwiseAbs().array() < half_widths.array()).all()) return i;
  return -1;
}

Observation BayesianOptimizer::best() const {
  if (ys_.empty()) throw Error("bo: best() needs at least one observation");
  const std::vector<double> costs = modelled_costs();
  const auto it = std::min_element(costs.begin(), costs.end());
  return observations_[static_cast<std::size_t>(it - costs.begin())];
}

Eigen::VectorXd BayesianOptimizer::recommendation() const {
  if (ys_.empty()) throw Error("bo: recommendation() needs at least one observation");
  switch (settings_.recommendation) {
    case RecommendationType::best_observed: return best().x;
    case RecommendationType::acquisition_argmin: return last_bo_ ? last_bo_->x : best().x;
    case RecommendationType::posterior_mean_at_samples: {
      Eigen::VectorXd mean(gp_.sample_count()), variance(gp_.sample_count());
      gp_.predict(gp_.inputs(), mean, variance);
      Eigen::Index index = 0;
      mean.minCoeff(&index);
      return observations_[static_cast<std::size_t>(index)].x;
    }
  }
  return best().x;
}

std::string BayesianOptimizer::stop_before_running() const {
  if (!pending_) return {};
  StoppingState state;
  state.repeated_trial = static_cast<int>(pending_repeats_);
  return bo::stop_before_running(settings_.stopping, state);
}

double BayesianOptimizer::confidence() const { return last_bo_ ? last_bo_->confidence : 0.0; }

std::string BayesianOptimizer::stop_reason() const {
  StoppingState state;
  state.has_suggestion = last_bo_.has_value();
  state.confidence = confidence();
  state.iterations = iteration_count();
  const int n = static_cast<int>(ys_.size());
  if (n > initial_count()) {
    const std::vector<double> costs = modelled_costs();
    const int best_index = static_cast<int>(std::min_element(costs.begin(), costs.end()) - costs.begin());
    state.iterations_since_improvement = n - 1 - std::max(best_index, initial_count() - 1);
  }
  return bo::stop_reason(settings_.stopping, state);
}

void BayesianOptimizer::predict(const Eigen::MatrixXd& points, Eigen::VectorXd& mean, Eigen::VectorXd& variance) const {
  if (points.cols() != dimension()) {
    std::ostringstream msg;
    msg << "bo: prediction points have " << points.cols() << " columns; expected " << dimension();
    throw Error(msg.str());
  }
  const Eigen::RowVectorXd lower = space_.lower().transpose();
  const Eigen::RowVectorXd range = (space_.upper() - space_.lower()).transpose();
  const Eigen::MatrixXd unit = ((points.rowwise() - lower).array().rowwise() / range.array()).matrix();
  mean.resize(points.rows());
  variance.resize(points.rows());
  gp_.predict(unit, mean, variance);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const double slope = output_.from_gp_derivative(mean[i]);
    mean[i] = output_.from_gp(mean[i]);
    variance[i] *= slope * slope;
  }
}

BoState BayesianOptimizer::state() const {
  BoState s;
  s.settings = settings_;
  s.lower = space_.lower();
  s.upper = space_.upper();
  s.default_point = default_point_;
  for (Eigen::Index i = 0; i < design_.rows(); ++i) s.design.push_back(design_.row(i).transpose());
  s.samples = observations_;
  s.believed = believed_;
  s.hyperparameters = {gp_.kernel().length_scales(), gp_.kernel().signal_variance(), gp_.noise_variance(), gp_.jitter()};
  s.samples_at_last_fit = samples_at_last_fit_;
  s.random_state = random_.state();
  s.pending = pending_;
  s.pending_repeats = static_cast<long>(pending_repeats_);
  s.last_bo = last_bo_;
  return s;
}

namespace {

// from_state's steps, in the order the checks have always run, so that a state with several
// faults is refused with the same message.

Eigen::MatrixXd design_from_state(const std::vector<Eigen::VectorXd>& design, int d) {
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(design.size()), d);
  for (std::size_t i = 0; i < design.size(); ++i) {
    check_size(design[i], d, "design row");
    rows.row(static_cast<Eigen::Index>(i)) = design[i].transpose();
  }
  return rows;
}

// The samples' x in the unit cube, one row each, after checking every sample.
Eigen::MatrixXd checked_samples(const BoState& state, const SearchSpace& space) {
  if (state.believed > state.samples.size()) throw Error("bo state: samples.believed exceeds the number of samples");
  const int d = space.dimension();
  Eigen::MatrixXd unit(static_cast<Eigen::Index>(state.samples.size()), d);
  for (std::size_t i = 0; i < state.samples.size(); ++i) {
    const Observation& o = state.samples[i];
    check_size(o.x, d, "samples.x row");
    space.check_point(o.x, "saved sample x");
    if (!std::isfinite(o.y)) throw Error("bo state: a saved sample y is not finite");
    unit.row(static_cast<Eigen::Index>(i)) = space.to_unit(o.x).transpose();
  }
  return unit;
}

// The GP with the saved hyperparameters and no samples yet.
GaussianProcess gp_from_state(const BoHyperparameters& h, const Settings& settings, int d) {
  const Kernel kernel(settings.kernel, h.length_scales, h.signal_variance);
  return GaussianProcess(d, kernel, h.noise_variance, 0.0, settings.jitter);
}

}  // namespace

BayesianOptimizer BayesianOptimizer::from_state(const BoState& state) {
  const SearchSpace space(state.lower, state.upper);
  const int d = space.dimension();
  if (state.default_point) check_size(*state.default_point, d, "default_point");
  BayesianOptimizer bo(space, state.settings, state.default_point);

  bo.design_ = design_from_state(state.design, d);
  bo.random_.set_state(state.random_state);
  const Eigen::MatrixXd unit = checked_samples(state, space);
  bo.observations_ = state.samples;
  for (const Observation& o : state.samples) {
    bo.ys_.push_back(o.y);
    bo.failed_.push_back(o.failed);
  }
  bo.believed_ = state.believed;
  bo.gp_ = gp_from_state(state.hyperparameters, bo.settings_, d);
  // Same transform and same row-by-row factorisation as the original's history.
  bo.output_ = OutputTransform();
  bo.gp_.set_samples(unit, bo.gp_targets());
  bo.update_output_transform();
  bo.update_learned_mean();
  bo.samples_at_last_fit_ = state.samples_at_last_fit;
  if (state.pending) check_size(*state.pending, d, "pending");
  bo.pending_ = state.pending;
  if (state.pending_repeats < -1 || state.pending_repeats >= static_cast<long>(state.samples.size()))
    throw Error("bo state: pending_repeats is " + std::to_string(state.pending_repeats) + "; expected -1 or a sample index");
  bo.pending_repeats_ = state.pending ? static_cast<Eigen::Index>(state.pending_repeats) : -1;
  if (state.last_bo) check_size(state.last_bo->x, d, "last_bo.x");
  bo.last_bo_ = state.last_bo;
  return bo;
}

}  // namespace wbtune::bo
