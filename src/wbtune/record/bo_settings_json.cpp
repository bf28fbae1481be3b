// bo::Settings <-> JSON. One field list per struct (visit_*) is walked by both directions: the
// Writer puts each field under its key, the Reader takes it from there if present and refuses
// keys no field names, so the two cannot drift apart. The lists are in the order the reader
// has always read them: with several errors in one object, the first one in this order is
// reported (an unknown key only after every field of its object).
#include "wbtune/record/bo_settings_json.hpp"

#include "wbtune/common/error.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <type_traits>
#include <utility>

namespace wbtune::record {
namespace {

using namespace wbtune::bo;  // the field lists name bo's structs and enum readers throughout

// Reads the keys of one JSON object into fields, rejecting keys no field asked for.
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
  void field(const char* key, T& out) {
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
  // An enum by name: a string, then from_string's refusal of unknown names.
  template <class E, class FromString>
  void enumeration(const char* key, E& out, FromString from_string) {
    known_.insert(key);
    if (!j_.contains(key)) return;
    std::string name;
    field(key, name);
    out = from_string(name);
  }
  // A nested object, read by `fields(Reader&)`; its unknown keys are refused when it ends.
  template <class Fields>
  void section(const char* key, Fields fields) {
    known_.insert(key);
    if (!j_.contains(key)) return;
    Reader nested(j_.at(key), context_ + "." + key);
    fields(nested);
  }
  void ignore(const char* key) { known_.insert(key); }

 private:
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

  const nlohmann::json& j_;
  std::string context_;
  std::set<std::string> known_;
};

// Writes fields into one JSON object: numbers, booleans and lists as they are, enums by name.
class Writer {
 public:
  explicit Writer(nlohmann::json& j) : j_(j) {}
  template <class T>
  void field(const char* key, const T& value) {
    j_[key] = value;
  }
  template <class E, class FromString>
  void enumeration(const char* key, const E& value, FromString /*only the Reader parses*/) {
    j_[key] = bo::to_string(value);
  }
  template <class Fields>
  void section(const char* key, Fields fields) {
    nlohmann::json nested = nlohmann::json::object();
    Writer writer(nested);
    fields(writer);
    j_[key] = std::move(nested);
  }

 private:
  nlohmann::json& j_;
};

// The field lists. `S` is the struct or the const struct (Writer); V is Reader or Writer.
template <class V, class S>
void visit_data_driven(V& v, S& d) {
  v.field("factor", d.factor);
  v.field("degenerate_length_scale", d.degenerate_length_scale);
  v.field("min_length_scale", d.min_length_scale);
}

template <class V, class S>
void visit_likelihood(V& v, S& l) {
  v.field("starts", l.starts);
  v.field("max_evaluations", l.max_evaluations);
  v.field("min_length_scale", l.min_length_scale);
  v.field("max_length_scale", l.max_length_scale);
  v.field("min_signal_variance", l.min_signal_variance);
  v.field("max_signal_variance", l.max_signal_variance);
  v.field("learn_noise", l.learn_noise);
  v.field("min_noise_variance", l.min_noise_variance);
  v.field("max_noise_variance", l.max_noise_variance);
  v.field("refit_every", l.refit_every);
  v.field("length_scale_prior_median", l.length_scale_prior_median);
  v.field("length_scale_prior_sigma", l.length_scale_prior_sigma);
  v.field("max_noise_to_signal", l.max_noise_to_signal);
}

template <class V, class S>
void visit_acquisition(V& v, S& a) {
  v.enumeration("type", a.type, acquisition_type_from_string);
  v.enumeration("kappa_schedule", a.kappa_schedule, kappa_schedule_from_string);
  v.field("kappa", a.kappa);
  v.field("delta", a.delta);
  v.field("xi", a.xi);
}

template <class V, class S>
void visit_continuous(V& v, S& c) {
  v.enumeration("method", c.method, continuous_method_from_string);
  v.field("candidates", c.candidates);
  v.field("local_candidates", c.local_candidates);
  v.field("local_starts", c.local_starts);
  v.field("max_evaluations", c.max_evaluations);
}

template <class V, class S>
void visit_trust_region(V& v, S& t) {
  v.field("enabled", t.enabled);
  v.field("initial_length", t.initial_length);
  v.field("min_length", t.min_length);
  v.field("max_length", t.max_length);
  v.field("success_tolerance", t.success_tolerance);
  v.field("failure_tolerance", t.failure_tolerance);
  v.field("improvement", t.improvement);
}

template <class V, class S>
void visit_stopping(V& v, S& st) {
  v.field("confidence_threshold", st.confidence_threshold);
  v.field("max_iterations", st.max_iterations);
  v.field("no_improvement_iterations", st.no_improvement_iterations);
  v.field("stop_at_repeat", st.stop_at_repeat);
}

template <class V, class S>
void visit_safety(V& v, S& f) {
  v.enumeration("mode", f.mode, safety_mode_from_string);
  v.field("floating_base_only", f.floating_base_only);
  v.field("max_failure_probability", f.max_failure_probability);
  v.field("expansion_radius", f.expansion_radius);
  v.field("risk_tolerance", f.risk_tolerance);
  v.field("latent_variance", f.latent_variance);
  v.field("candidates", f.candidates);
}

// Every field of Settings but `preset`, which selects the base before the others are read.
template <class V, class S>
void visit_settings(V& v, S& s) {
  v.enumeration("kernel", s.kernel, kernel_type_from_string);
  v.field("ard", s.ard);
  v.enumeration("mean", s.mean, mean_type_from_string);
  v.field("mean_value", s.mean_value);
  v.field("standardize_outputs", s.standardize_outputs);
  v.enumeration("output_warping", s.output_warping, output_warping_from_string);
  v.field("length_scale", s.length_scale);
  v.field("signal_variance", s.signal_variance);
  v.field("noise_variance", s.noise_variance);
  v.field("jitter", s.jitter);
  v.enumeration("failures", s.failures, failure_imputation_from_string);
  v.section("safety", [&](V& f) { visit_safety(f, s.safety); });
  v.enumeration("hyperparameters", s.hyperparameters, hyperparameter_policy_from_string);
  v.section("data_driven", [&](V& d) { visit_data_driven(d, s.data_driven); });
  v.section("likelihood", [&](V& l) { visit_likelihood(l, s.likelihood); });
  v.section("acquisition", [&](V& a) { visit_acquisition(a, s.acquisition); });
  v.enumeration("search", s.search, acquisition_search_from_string);
  v.field("grid_steps", s.grid_steps);
  v.field("grid_steps_per_dimension", s.grid_steps_per_dimension);
  v.section("continuous", [&](V& c) { visit_continuous(c, s.continuous); });
  v.section("trust_region", [&](V& t) { visit_trust_region(t, s.trust_region); });
  v.field("min_suggestion_distance", s.min_suggestion_distance);
  v.field("repeat_noise_variance", s.repeat_noise_variance);
  v.field("resolution", s.resolution);
  v.field("repeat_resolution", s.repeat_resolution);
  v.enumeration("initial_design", s.initial_design, initial_design_type_from_string);
  v.field("initial_points", s.initial_points);
  v.section("stopping", [&](V& st) { visit_stopping(st, s.stopping); });
  v.enumeration("recommendation", s.recommendation, recommendation_type_from_string);
  v.enumeration("batch_lie", s.batch_lie, batch_lie_from_string);
  v.field("seed", s.seed);
}

}  // namespace

nlohmann::json to_json(const bo::Settings& s) {
  nlohmann::json j;
  j["preset"] = s.preset;
  Writer writer(j);
  visit_settings(writer, s);
  return j;
}

bo::Settings bo_settings_from_json(const nlohmann::json& j, const bo::Settings& base) {
  if (!j.is_object()) throw Error("bo settings: expected a JSON object");
  bo::Settings s = base;
  if (j.contains("preset")) {
    if (!j.at("preset").is_string()) throw Error("bo settings: preset must be a string");
    s = bo::preset_settings(j.at("preset").get<std::string>());
  }
  Reader reader(j, "settings");
  reader.ignore("preset");
  visit_settings(reader, s);
  return s;
}

nlohmann::json to_json(const bo::TrustRegionSettings& t) {
  nlohmann::json j = nlohmann::json::object();
  Writer writer(j);
  visit_trust_region(writer, t);
  return j;
}

}  // namespace wbtune::record
