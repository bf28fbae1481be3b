#include "wbtune/bo/settings.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <type_traits>
#include <sstream>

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
Settings default_settings() { return Settings{}; }

std::vector<std::string> preset_names() { return {"default", "paper"}; }

Settings preset_settings(const std::string& name) {
  if (name == "paper") return paper_settings();
  if (name == "default") return default_settings();
  throw Error("bo: preset '" + name + "' is unknown; expected paper or default");
}

namespace {

void fail(const std::string& field, const std::string& expected, double value) {
  std::ostringstream msg;
  msg << "bo settings: " << field << " is " << value << "; expected " << expected;
  throw Error(msg.str());
}

// A per-dimension list: empty, or one entry per dimension.
void check_per_dimension(const char* field, std::size_t size, int dimension) {
  if (size == 0 || static_cast<int>(size) == dimension) return;
  std::ostringstream msg;
  msg << "bo settings: " << field << " has " << size << " entries; expected " << dimension << " (one per dimension) or none";
  throw Error(msg.str());
}

}  // namespace

void check_settings(const Settings& s, int dimension) {
  if (!std::isfinite(s.mean_value)) fail("mean_value", "a finite value", s.mean_value);
  if (!std::isfinite(s.length_scale) || !(s.length_scale > 0.0)) fail("length_scale", "a finite value > 0", s.length_scale);
  if (!std::isfinite(s.signal_variance) || !(s.signal_variance > 0.0))
    fail("signal_variance", "a finite value > 0", s.signal_variance);
  if (!std::isfinite(s.noise_variance) || s.noise_variance < 0.0)
    fail("noise_variance", "a finite value >= 0", s.noise_variance);
  if (!std::isfinite(s.jitter) || s.jitter < 0.0 || s.jitter > 1e-2) fail("jitter", "a value in [0, 1e-2]", s.jitter);
  if (s.output_warping != OutputWarping::none) {
    const std::string warping = "bo settings: output_warping " + to_string(s.output_warping);
    if (!s.standardize_outputs) throw Error(warping + " needs standardize_outputs = true");
    if (s.mean != MeanType::data_mean && s.mean != MeanType::learned)
      throw Error(warping + " needs mean data_mean or learned, not " + to_string(s.mean));
  }
  if (!std::isfinite(s.min_suggestion_distance) || s.min_suggestion_distance < 0.0)
    fail("min_suggestion_distance", "a finite value >= 0 (0 = off)", s.min_suggestion_distance);
  if (!std::isfinite(s.repeat_noise_variance) || s.repeat_noise_variance < 0.0)
    fail("repeat_noise_variance", "a finite value >= 0", s.repeat_noise_variance);
  if (!std::isfinite(s.repeat_resolution) || s.repeat_resolution < 0.0)
    fail("repeat_resolution", "a finite value >= 0 (0 = off)", s.repeat_resolution);
  check_per_dimension("resolution", s.resolution.size(), dimension);
  for (double r : s.resolution)
    if (!std::isfinite(r) || !(r > 0.0)) fail("resolution entry", "a finite value > 0 (unit cube)", r);
  check_settings(s.data_driven);
  check_settings(s.likelihood);
  check_settings(s.acquisition);
  check_settings(s.continuous);
  check_settings(s.trust_region);
  if (s.trust_region.enabled && s.search != AcquisitionSearch::continuous)
    throw Error("bo settings: trust_region.enabled needs search = continuous (a grid is searched whole)");
  check_settings(s.stopping);
  if (s.search == AcquisitionSearch::grid) {
    check_per_dimension("grid_steps", s.grid_steps.size(), dimension);
    for (int steps : s.grid_steps)
      if (steps < 2) fail("grid_steps entry", "an integer >= 2 (steps include both bounds)", steps);
    if (s.grid_steps.empty() && s.grid_steps_per_dimension < 2)
      fail("grid_steps_per_dimension", "an integer >= 2 (steps include both bounds)", s.grid_steps_per_dimension);
  }
  if (s.initial_points < 0) fail("initial_points", "an integer >= 0", s.initial_points);
  if (s.initial_design == InitialDesignType::sobol && s.initial_points > 0 && dimension > 21)
    fail("initial_design sobol dimension", "at most 21 (use latin_hypercube)", dimension);
}

namespace {
const EnumNames<MeanType>& mean_type_names() {
  static const EnumNames<MeanType> names{{MeanType::zero, "zero"},
                                         {MeanType::constant, "constant"},
                                         {MeanType::data_mean, "data_mean"},
                                         {MeanType::learned, "learned"}};
  return names;
}
}  // namespace

std::string to_string(MeanType value) { return mean_type_names().name(value); }

namespace {
const EnumNames<AcquisitionSearch>& acquisition_search_names() {
  static const EnumNames<AcquisitionSearch> names{{AcquisitionSearch::grid, "grid"},
                                                  {AcquisitionSearch::continuous, "continuous"}};
  return names;
}
}  // namespace

std::string to_string(AcquisitionSearch value) { return acquisition_search_names().name(value); }

namespace {
const EnumNames<RecommendationType>& recommendation_type_names() {
  static const EnumNames<RecommendationType> names{{RecommendationType::best_observed, "best_observed"},
                                                   {RecommendationType::posterior_mean_at_samples, "posterior_mean_at_samples"},
                                                   {RecommendationType::acquisition_argmin, "acquisition_argmin"}};
  return names;
}
}  // namespace

std::string to_string(RecommendationType value) { return recommendation_type_names().name(value); }

namespace {
const EnumNames<BatchLie>& batch_lie_names() {
  static const EnumNames<BatchLie> names{{BatchLie::kriging_believer, "kriging_believer"},
                                         {BatchLie::constant_liar_min, "constant_liar_min"},
                                         {BatchLie::constant_liar_max, "constant_liar_max"}};
  return names;
}
}  // namespace

std::string to_string(BatchLie value) { return batch_lie_names().name(value); }

namespace {

MeanType mean_type_from_string(const std::string& name) { return mean_type_names().parse(name, "bo settings: mean"); }

AcquisitionSearch search_from_string(const std::string& name) {
  return acquisition_search_names().parse(name, "bo settings: search");
}

RecommendationType recommendation_from_string(const std::string& name) {
  return recommendation_type_names().parse(name, "bo settings: recommendation");
}

BatchLie batch_lie_from_string(const std::string& name) { return batch_lie_names().parse(name, "bo settings: batch_lie"); }

// Reads the keys of one JSON object, rejecting keys nobody asked for.
class Reader {
 public:
  Reader(const nlohmann::json& j, std::string context) : j_(j), context_(std::move(context)) {
    if (!j_.is_object()) throw Error("bo settings: " + context_ + " must be a JSON object");
  }
  ~Reader() noexcept(false) {
    if (std::uncaught_exceptions() > 0) return;
    for (const auto& [key, value] : j_.items())
      if (!known_.count(key)) throw Error("bo settings: unknown key '" + key + "' in " + context_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  template <class T>
  void read(const char* key, T& out) {
    known_.insert(key);
    if (!j_.contains(key)) return;
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      check_whole<T>(j_.at(key), key);
    } else if constexpr (std::is_same_v<T, std::vector<int>>) {
      if (j_.at(key).is_array())
        for (const nlohmann::json& item : j_.at(key)) check_whole<int>(item, key);
    }
    try {
      out = j_.at(key).get<T>();
    } catch (const nlohmann::json::exception& e) {
      throw Error("bo settings: " + context_ + "." + key + " has the wrong type (" + e.what() + ")");
    }
  }
  template <class E, class FromString>
  void read_enum(const char* key, E& out, FromString from_string) {
    std::string name;
    known_.insert(key);
    if (!j_.contains(key)) return;
    read(key, name);
    out = from_string(name);
  }
  // get<int>() of 1e300 would cast out of range (undefined), of 4.5 truncate: both are errors.
  template <class T>
  void check_whole(const nlohmann::json& v, const char* key) const {
    if (!v.is_number()) return;  // get<T>() reports the wrong type
    const double value = v.get<double>();
    const bool whole = v.is_number_integer() || value == std::floor(value);
    if (!whole || value < static_cast<double>(std::numeric_limits<T>::lowest()) ||
        value >= static_cast<double>(std::numeric_limits<T>::max()) + 1.0)
      throw Error("bo settings: " + context_ + "." + key + " must be a whole number from " +
                  std::to_string(std::numeric_limits<T>::lowest()) + " to " + std::to_string(std::numeric_limits<T>::max()) +
                  ", got " + v.dump());
  }
  const nlohmann::json* section(const char* key) {
    known_.insert(key);
    return j_.contains(key) ? &j_.at(key) : nullptr;
  }
  void ignore(const char* key) { known_.insert(key); }

 private:
  const nlohmann::json& j_;
  std::string context_;
  std::set<std::string> known_;
};

}  // namespace

nlohmann::json settings_to_json(const Settings& s) {
  nlohmann::json j;
  j["preset"] = s.preset;
  j["kernel"] = to_string(s.kernel);
  j["ard"] = s.ard;
  j["mean"] = to_string(s.mean);
  j["mean_value"] = s.mean_value;
  j["standardize_outputs"] = s.standardize_outputs;
  j["output_warping"] = to_string(s.output_warping);
  j["length_scale"] = s.length_scale;
  j["signal_variance"] = s.signal_variance;
  j["noise_variance"] = s.noise_variance;
  j["jitter"] = s.jitter;
  j["failures"] = to_string(s.failures);
  j["hyperparameters"] = to_string(s.hyperparameters);
  j["data_driven"] = {{"factor", s.data_driven.factor},
                      {"degenerate_length_scale", s.data_driven.degenerate_length_scale},
                      {"min_length_scale", s.data_driven.min_length_scale}};
  const auto& l = s.likelihood;
  j["likelihood"] = {{"starts", l.starts},
                     {"max_evaluations", l.max_evaluations},
                     {"min_length_scale", l.min_length_scale},
                     {"max_length_scale", l.max_length_scale},
                     {"min_signal_variance", l.min_signal_variance},
                     {"max_signal_variance", l.max_signal_variance},
                     {"learn_noise", l.learn_noise},
                     {"min_noise_variance", l.min_noise_variance},
                     {"max_noise_variance", l.max_noise_variance},
                     {"refit_every", l.refit_every},
                     {"length_scale_prior_median", l.length_scale_prior_median},
                     {"length_scale_prior_sigma", l.length_scale_prior_sigma},
                     {"max_noise_to_signal", l.max_noise_to_signal}};
  const auto& a = s.acquisition;
  j["acquisition"] = {{"type", to_string(a.type)},
                      {"kappa_schedule", to_string(a.kappa_schedule)},
                      {"kappa", a.kappa},
                      {"delta", a.delta},
                      {"xi", a.xi}};
  j["search"] = to_string(s.search);
  j["grid_steps"] = s.grid_steps;
  j["grid_steps_per_dimension"] = s.grid_steps_per_dimension;
  const auto& c = s.continuous;
  j["continuous"] = {{"method", to_string(c.method)},
                     {"candidates", c.candidates},
                     {"local_candidates", c.local_candidates},
                     {"local_starts", c.local_starts},
                     {"max_evaluations", c.max_evaluations}};
  j["trust_region"] = to_json(s.trust_region);
  j["min_suggestion_distance"] = s.min_suggestion_distance;
  j["repeat_noise_variance"] = s.repeat_noise_variance;
  j["resolution"] = s.resolution;
  j["repeat_resolution"] = s.repeat_resolution;
  j["initial_design"] = to_string(s.initial_design);
  j["initial_points"] = s.initial_points;
  j["stopping"] = {{"confidence_threshold", s.stopping.confidence_threshold},
                   {"max_iterations", s.stopping.max_iterations},
                   {"no_improvement_iterations", s.stopping.no_improvement_iterations}};
  j["recommendation"] = to_string(s.recommendation);
  j["batch_lie"] = to_string(s.batch_lie);
  j["seed"] = s.seed;
  return j;
}

Settings settings_from_json(const nlohmann::json& j, const Settings& base) {
  if (!j.is_object()) throw Error("bo settings: expected a JSON object");
  Settings s = base;
  if (j.contains("preset")) {
    if (!j.at("preset").is_string()) throw Error("bo settings: preset must be a string");
    s = preset_settings(j.at("preset").get<std::string>());
  }
  Reader r(j, "settings");
  r.ignore("preset");
  r.read_enum("kernel", s.kernel, kernel_type_from_string);
  r.read("ard", s.ard);
  r.read_enum("mean", s.mean, mean_type_from_string);
  r.read("mean_value", s.mean_value);
  r.read("standardize_outputs", s.standardize_outputs);
  r.read_enum("output_warping", s.output_warping, output_warping_from_string);
  r.read("length_scale", s.length_scale);
  r.read("signal_variance", s.signal_variance);
  r.read("noise_variance", s.noise_variance);
  r.read("jitter", s.jitter);
  r.read_enum("failures", s.failures, failure_imputation_from_string);
  r.read_enum("hyperparameters", s.hyperparameters, hyperparameter_policy_from_string);
  if (const auto* d = r.section("data_driven")) {
    Reader rd(*d, "settings.data_driven");
    rd.read("factor", s.data_driven.factor);
    rd.read("degenerate_length_scale", s.data_driven.degenerate_length_scale);
    rd.read("min_length_scale", s.data_driven.min_length_scale);
  }
  if (const auto* l = r.section("likelihood")) {
    Reader rl(*l, "settings.likelihood");
    rl.read("starts", s.likelihood.starts);
    rl.read("max_evaluations", s.likelihood.max_evaluations);
    rl.read("min_length_scale", s.likelihood.min_length_scale);
    rl.read("max_length_scale", s.likelihood.max_length_scale);
    rl.read("min_signal_variance", s.likelihood.min_signal_variance);
    rl.read("max_signal_variance", s.likelihood.max_signal_variance);
    rl.read("learn_noise", s.likelihood.learn_noise);
    rl.read("min_noise_variance", s.likelihood.min_noise_variance);
    rl.read("max_noise_variance", s.likelihood.max_noise_variance);
    rl.read("refit_every", s.likelihood.refit_every);
    rl.read("length_scale_prior_median", s.likelihood.length_scale_prior_median);
    rl.read("length_scale_prior_sigma", s.likelihood.length_scale_prior_sigma);
    rl.read("max_noise_to_signal", s.likelihood.max_noise_to_signal);
  }
  if (const auto* a = r.section("acquisition")) {
    Reader ra(*a, "settings.acquisition");
    ra.read_enum("type", s.acquisition.type, acquisition_type_from_string);
    ra.read_enum("kappa_schedule", s.acquisition.kappa_schedule, kappa_schedule_from_string);
    ra.read("kappa", s.acquisition.kappa);
    ra.read("delta", s.acquisition.delta);
    ra.read("xi", s.acquisition.xi);
  }
  r.read_enum("search", s.search, search_from_string);
  r.read("grid_steps", s.grid_steps);
  r.read("grid_steps_per_dimension", s.grid_steps_per_dimension);
  if (const auto* c = r.section("continuous")) {
    Reader rc(*c, "settings.continuous");
    rc.read_enum("method", s.continuous.method, continuous_method_from_string);
    rc.read("candidates", s.continuous.candidates);
    rc.read("local_candidates", s.continuous.local_candidates);
    rc.read("local_starts", s.continuous.local_starts);
    rc.read("max_evaluations", s.continuous.max_evaluations);
  }
  if (const auto* t = r.section("trust_region")) {
    Reader rt(*t, "settings.trust_region");
    rt.read("enabled", s.trust_region.enabled);
    rt.read("initial_length", s.trust_region.initial_length);
    rt.read("min_length", s.trust_region.min_length);
    rt.read("max_length", s.trust_region.max_length);
    rt.read("success_tolerance", s.trust_region.success_tolerance);
    rt.read("failure_tolerance", s.trust_region.failure_tolerance);
    rt.read("improvement", s.trust_region.improvement);
  }
  r.read("min_suggestion_distance", s.min_suggestion_distance);
  r.read("repeat_noise_variance", s.repeat_noise_variance);
  r.read("resolution", s.resolution);
  r.read("repeat_resolution", s.repeat_resolution);
  r.read_enum("initial_design", s.initial_design, initial_design_type_from_string);
  r.read("initial_points", s.initial_points);
  if (const auto* st = r.section("stopping")) {
    Reader rs(*st, "settings.stopping");
    rs.read("confidence_threshold", s.stopping.confidence_threshold);
    rs.read("max_iterations", s.stopping.max_iterations);
    rs.read("no_improvement_iterations", s.stopping.no_improvement_iterations);
  }
  r.read_enum("recommendation", s.recommendation, recommendation_from_string);
  r.read_enum("batch_lie", s.batch_lie, batch_lie_from_string);
  r.read("seed", s.seed);
  return s;
}

}  // namespace wbtune::bo
