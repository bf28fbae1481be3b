#pragma once
// Ask-tell Bayesian optimisation of a user cost over a box (minimisation):
//   BayesianOptimizer bo(space, paper_settings(), default_point);
//   bo.observe(default_point, cost);           // or let suggest() hand out the design points
//   while (!bo.should_stop()) { x = bo.suggest(); bo.observe(x, cost(x)); }
//   result = bo.recommendation();
// suggest() is idempotent until the next observe(). The full state (settings, samples,
// hyperparameters, random-number state, counters; optimizer_state.hpp) is taken by state(),
// and an optimiser restored by from_state() produces exactly the suggestions the original
// would have produced.
#include "wbtune/bo/acquisition_search.hpp"
#include "wbtune/bo/failure_classifier.hpp"
#include "wbtune/bo/gaussian_process.hpp"
#include "wbtune/bo/grid.hpp"
#include "wbtune/bo/optimizer_state.hpp"
#include "wbtune/bo/output_transform.hpp"
#include "wbtune/bo/random.hpp"
#include "wbtune/bo/search_space.hpp"
#include "wbtune/bo/settings.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace wbtune::bo {

// What the safety filter (settings.safety, safe_search.hpp) decided about the last point
// suggest() handed out.
struct SafetyVerdict {
  double failure_probability = 0.0;  // predicted for the point handed out
  bool meets_bound = true;           // false: no candidate met the bound; the least risky one
  bool replaced = false;             // the acquisition's optimum (or the design point) was not safe
};

class BayesianOptimizer {
 public:
  // Throws wbtune::Error for invalid settings or a default point outside the space.
  BayesianOptimizer(SearchSpace space, Settings settings, std::optional<Eigen::VectorXd> default_point = std::nullopt);

  const SearchSpace& space() const { return space_; }
  const Settings& settings() const { return settings_; }
  int dimension() const { return space_.dimension(); }

  // Next point to evaluate (real units): first the initial design (default point, then the
  // quasi-random points) until that many samples exist, then the acquisition minimum.
  Eigen::VectorXd suggest();
  // Adds a sample; `failed` marks a trial that ended abnormally, whose y is a penalty (the GP
  // sees it per settings.failures). Throws for x of the wrong size, outside the box or
  // non-finite, or a non-finite y.
  void observe(const Eigen::VectorXd& x, double y, bool failed = false);
  // A batch's stand-in for a trial still running (batch_proposal.hpp: a lie). It enters the GP
  // like a sample but not the trust region, whose counters and centre stay those of the real
  // samples: a lie is no evidence that the region should shrink. Only after every real sample
  // (observe() afterwards throws); the optimiser holding lies is a throw-away copy.
  void observe_believed(const Eigen::VectorXd& x, double y);

  std::size_t evaluation_count() const { return ys_.size(); }
  int iteration_count() const;  // observations after the initial design
  const std::vector<Observation>& observations() const { return observations_; }
  Observation best() const;                // lowest cost as the GP sees it; throws if nothing was observed
  Eigen::VectorXd recommendation() const;  // per settings.recommendation; throws if nothing was observed
  double confidence() const;               // of the last BO suggestion, percent; 0 before any
  const std::optional<BoSuggestion>& last_bo_suggestion() const { return last_bo_; }
  bool should_stop() const { return !stop_reason().empty(); }
  std::string stop_reason() const;  // empty while running
  // Non-empty when the point suggest() handed out (not observed yet) should not be run:
  // settings.stopping.stop_at_repeat and the acquisition's optimum repeated a trial.
  std::string stop_before_running() const;

  // The failure classifier over the trials observed so far (not a batch's lies); none before
  // the first trial or when settings.safety does not apply (safety_applies).
  std::optional<FailureClassifier> failure_model() const;
  // For the point the last suggest() handed out; none when safety is off or it had no data.
  // Not part of the saved state (informative only).
  const std::optional<SafetyVerdict>& last_safety() const { return last_safety_; }

  // Posterior at points given as rows in real units, in the caller's output units (with
  // output warping: the GP mean mapped back, and the delta-method variance).
  void predict(const Eigen::MatrixXd& points, Eigen::VectorXd& mean, Eigen::VectorXd& variance) const;
  const GaussianProcess& model() const { return gp_; }
  const std::optional<Grid>& grid() const { return grid_; }
  // The box (unit cube) the next acquisition search is kept to (settings.trust_region), from
  // the real samples only; none when the region is off or nothing was observed.
  std::optional<UnitBox> trust_region() const;

  // Everything needed to continue exactly from here (its JSON form: record/bo_state_json.hpp).
  BoState state() const;
  // The optimiser `state` describes. Throws wbtune::Error "bo state: <field> ..." for a vector
  // of the wrong size, a sample outside the box or not finite, more lies than samples, and what
  // the constructor (settings, box, default point), the random-number state or the GP refuse.
  static BayesianOptimizer from_state(const BoState& state);

 private:
  int initial_count() const;
  void add_sample(const Eigen::VectorXd& x, double y, bool failed);  // observe()'s checks and bookkeeping
  void update_output_transform();
  void update_learned_mean();
  void update_hyperparameters();
  double incumbent() const;
  Eigen::VectorXd gp_targets() const;
  std::vector<double> modelled_costs() const;  // ys_ after settings_.failures
  bool repeats_a_sample(const Eigen::VectorXd& unit_point) const { return repeated_sample(unit_point) >= 0; }
  // The first sample that unit_point repeats (see Settings::min_suggestion_distance and
  // repeat_resolution), or -1.
  Eigen::Index repeated_sample(const Eigen::VectorXd& unit_point) const;
  // The most uncertain of settings.continuous.candidates random points (in `region` if given)
  // that repeat no sample.
  AcquisitionMinimum least_known_new_point(const Acquisition& variance_search, const UnitBox* region);
  std::size_t real_sample_count() const { return ys_.size() - believed_; }
  // The failure flags of the real samples (a batch's lies, which come last, left out).
  std::vector<bool> real_failures() const { return {failed_.begin(), failed_.begin() + static_cast<std::ptrdiff_t>(real_sample_count())}; }
  // settings.safety applied to `minimum`, found with `acquisition` in `region`: kept when safe,
  // else the acquisition's best safe candidate (safe_search.hpp). Sets last_safety_.
  AcquisitionMinimum kept_safe(const AcquisitionMinimum& minimum, const Acquisition& acquisition, const UnitBox* region);
  // Design row `row` replaced by the most uncertain safe point when the trials so far predict
  // it to fail.
  void keep_design_point_safe(Eigen::Index row);

  SearchSpace space_;
  Settings settings_;
  std::optional<Eigen::VectorXd> default_point_;
  Eigen::MatrixXd design_;  // unit-cube rows: default point first, then quasi-random points
  std::vector<Observation> observations_;
  std::vector<double> ys_;
  std::vector<bool> failed_;
  std::size_t believed_ = 0;  // the last samples that are lies (observe_believed), not trials
  GaussianProcess gp_;
  Random random_;
  std::optional<Grid> grid_;
  OutputTransform output_;  // GP targets are output_.to_gp(y); prior mean 0 (or learned) in those units
  long samples_at_last_fit_ = -1;
  std::optional<Eigen::VectorXd> pending_;
  Eigen::Index pending_repeats_ = -1;  // the sample pending_'s acquisition optimum repeated, or -1
  std::optional<BoSuggestion> last_bo_;
  std::optional<SafetyVerdict> last_safety_;
};

}  // namespace wbtune::bo
