// The presets (and the measurements behind the default one) and the names of the settings'
// own enums. Validation: settings_check.cpp; JSON: record/bo_settings_json.cpp.
#include "wbtune/bo/settings.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

namespace wbtune::bo {

Settings paper_settings() {
  Settings s;
  s.preset = "paper";
  s.kernel = KernelType::squared_exponential;
  s.ard = true;  // one data-driven length scale per dimension
  s.mean = MeanType::zero;
  s.standardize_outputs = false;
  s.output_warping = OutputWarping::none;
  s.signal_variance = 1.0;
  s.noise_variance = 0.0;
  s.jitter = 1e-10;  // as before the default preset's floor came down (see default_settings)
  s.failures = FailureImputation::none;  // the scenario's failure_cost enters the GP
  s.safety.mode = SafetyMode::off;       // the authors bounded omega by hand instead
  s.min_suggestion_distance = 0.0;       // a grid point may be proposed again
  s.repeat_resolution = 0.0;
  s.hyperparameters = HyperparameterPolicy::data_driven_length_scales;
  s.acquisition.type = AcquisitionType::lcb_variance;
  s.acquisition.kappa_schedule = KappaSchedule::paper_text;
  s.search = AcquisitionSearch::grid;
  s.grid_steps_per_dimension = 20;
  s.initial_design = InitialDesignType::none;
  s.initial_points = 0;
  s.stopping.confidence_threshold = 99.0;
  s.stopping.max_iterations = 30;
  s.stopping.no_improvement_iterations = 0;
  s.stopping.stop_at_repeat = false;  // the paper stops by its confidence alone
  s.recommendation = RecommendationType::acquisition_argmin;
  return s;
}

// The struct's member defaults are this preset. Measured choices (Hartmann-6: 60 seeds,
// 10 Sobol + 40 BO evaluations; the 2-D/3-D functions: 20 seeds, 30 evaluations; median
// simple regret, "ok" = share of seeds with regret < 0.05):
//  - plain maximum likelihood with 10 samples in 6-D often sends several length scales to
//    the upper bound (20): the GP then ignores those inputs and the search sticks to the
//    box faces (regret >= 0.2, some > 1, in 10 of 60 seeds). A log-normal prior (median 0.5,
//    sigma 1.5 in unit-cube units) stops that without pulling in smooth functions' long
//    scales (Branin's ~2.5): median 0.5 / sigma 1.0 or 0.3 / 1.0 made Branin 4-6x worse.
//  - learned constant mean (maximum likelihood, not the data average): the data average sits
//    inside the basin once samples cluster there; the learned one tracks the plateau, so
//    fewer samples go to the box corners: Hartmann-6 median 9e-3 -> 6e-5.
//  - Yeo-Johnson output warping (lambda fitted to the costs): six-hump camel median
//    2.9e-2 -> 2.7e-3 (all 20 seeds ok), Hartmann-3 7e-6 -> 4e-6, Hartmann-6 3e-5. lambda is
//    limited to [0, 2] so every prediction maps back to a cost; an unbounded lambda was
//    better on camel (1.7e-4) but 2-3x worse on Branin with 10 + 40 evaluations.
//  - learned noise, Matern 5/2, EI: fixed noise, the squared exponential, 8 or 10 fit
//    starts, a 5x larger acquisition search, EI margins xi 0.01-0.1, a signal-variance floor
//    and GP-LCB with kappa 1-16, paper or Srinivas schedules were equal or worse.
//  - diagonal floor (learned noise >= 1e-12, jitter 1e-12 x signal variance; formerly 1e-8
//    and 1e-10): on deterministic costs the fitted noise sits on its floor, and the posterior
//    sd at the samples is then about sqrt(floor) output spreads. With 1e-8 that was 1e-4 GP
//    units, 5e-4 to 9e-4 in Branin's units at the best sample, and the posterior mean near
//    the minimum was off by 1-3e-5: samples 1e-4 apart could not be told apart, and the
//    median regret stalled at 3e-6 (10 seeds, 10 + 40 evaluations). Lowering only one of
//    the two terms, or only the floor without the acquisition search's finer perturbations
//    (acquisition_search.cpp), did not help (2.5e-6 to 7e-6). Both together, `bench bo`:
//    Branin 3.1e-6 -> 2.6e-7, Hartmann-6 6.5e-5 -> 3.3e-6 (30 seeds: 2.8e-6 -> 2.0e-7 and
//    4.2e-5 -> 3.3e-6, the same 11 of 30 Hartmann-6 seeds in the local minimum), CPU time
//    +15 %. Noisy costs are unaffected: their noise is learned above the floor.
// Result: Hartmann-6 median 2.8e-5 (before: 0.12), 37/60 seeds ok (before: 26/60). The rest
// end in the local minimum (regret 0.119); which seeds do is set by the initial design: the
// same seeds end there with every setting above.
// Later, on the shifted and rotated functions of `bench bo-suite` (docs/benchmarks.md):
//  - noise cap (max_noise_variance) 0.1 -> 1 of the standardised spread: with 0.1 a rippled
//    cost (Ackley) is interpolated by length scales at their floor, white noise around the
//    samples, and EI stays in the first basin. Suite score 83.3 -> 85.0, cells whose every run
//    beats random search's median 34 -> 37 of 42; Branin 2.6e-7 -> 3.7e-7, Hartmann-6
//    3.3e-6 -> 3.6e-6; obstacle and weight families unchanged (the same runs, aRT 13.69 ->
//    13.72 on weight).
//  - stopping.stop_at_repeat: the obstacle course (12 variables) spent all 30 trials after
//    its first success at trial 6, its confidence never reaching 99 % with a learned noise;
//    it now stops after trial 12. Asked only after a success (optim/trial_loop.cpp).
// On the floating-base families (`bench sample-efficiency --repeats 5 --reflect`, tuning;
// docs/safe-learning.md):
//  - safety (mode expand, bound 0.2, latent variance 4, 4000 candidates): falls before the
//    first success per run 5.85 -> 2.65 on weight (aRT 13.72 -> 12.56), 0.71 -> 0.58 on
//    actuator, 0.12 -> 0.06 on model_error, none on push (aRT 4.00 -> 4.46). Bound mode 3.08,
//    bound 0.1 2.80 (aRT 14.91), 2000 candidates 4.03 on weight.
Settings default_settings() { return Settings{}; }

std::vector<std::string> preset_names() { return {"default", "paper"}; }

Settings preset_settings(const std::string& name) {
  if (name == "paper") return paper_settings();
  if (name == "default") return default_settings();
  throw Error("bo: preset '" + name + "' is unknown; expected paper or default");
}

namespace {

const EnumNames<MeanType>& mean_type_names() {
  static const EnumNames<MeanType> names{{MeanType::zero, "zero"},
                                         {MeanType::constant, "constant"},
                                         {MeanType::data_mean, "data_mean"},
                                         {MeanType::learned, "learned"}};
  return names;
}

const EnumNames<AcquisitionSearch>& acquisition_search_names() {
  static const EnumNames<AcquisitionSearch> names{{AcquisitionSearch::grid, "grid"},
                                                  {AcquisitionSearch::continuous, "continuous"}};
  return names;
}

const EnumNames<RecommendationType>& recommendation_type_names() {
  static const EnumNames<RecommendationType> names{{RecommendationType::best_observed, "best_observed"},
                                                   {RecommendationType::posterior_mean_at_samples, "posterior_mean_at_samples"},
                                                   {RecommendationType::acquisition_argmin, "acquisition_argmin"}};
  return names;
}

const EnumNames<BatchLie>& batch_lie_names() {
  static const EnumNames<BatchLie> names{{BatchLie::kriging_believer, "kriging_believer"},
                                         {BatchLie::constant_liar_min, "constant_liar_min"},
                                         {BatchLie::constant_liar_max, "constant_liar_max"}};
  return names;
}

}  // namespace

std::string to_string(MeanType value) { return mean_type_names().name(value); }
std::string to_string(AcquisitionSearch value) { return acquisition_search_names().name(value); }
std::string to_string(RecommendationType value) { return recommendation_type_names().name(value); }
std::string to_string(BatchLie value) { return batch_lie_names().name(value); }

MeanType mean_type_from_string(const std::string& name) { return mean_type_names().parse(name, "bo settings: mean"); }

AcquisitionSearch acquisition_search_from_string(const std::string& name) {
  return acquisition_search_names().parse(name, "bo settings: search");
}

RecommendationType recommendation_type_from_string(const std::string& name) {
  return recommendation_type_names().parse(name, "bo settings: recommendation");
}

BatchLie batch_lie_from_string(const std::string& name) { return batch_lie_names().parse(name, "bo settings: batch_lie"); }

}  // namespace wbtune::bo
