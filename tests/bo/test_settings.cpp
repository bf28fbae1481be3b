// Settings <-> JSON (record/bo_settings_json.hpp) and the enums' names: every preset survives
// the round trip, every enum value's name reads back as that value, and refusals keep their wording.
#include "wbtune/bo/settings.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/record/bo_settings_json.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace wbtune::bo;
using wbtune::record::bo_settings_from_json;
using wbtune::record::to_json;

namespace {

// `all` lists every enumerator in declaration order (0, 1, ...).
template <class E>
void expect_names_round_trip(std::initializer_list<E> all, E (*from_string)(const std::string&)) {
  std::set<std::string> names;
  for (E value : all) {
    const std::string name = to_string(value);
    EXPECT_EQ(name.find("unknown"), std::string::npos) << name;
    EXPECT_EQ(from_string(name), value) << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), all.size()) << "two enumerators share a name";
  // One past the last enumerator has no name: the list above is the whole table.
  EXPECT_EQ(to_string(static_cast<E>(all.size())), "unknown (" + std::to_string(all.size()) + ")");
  EXPECT_THROW(from_string("no such name"), wbtune::Error);
}

std::string refusal(const nlohmann::json& j) {
  try {
    bo_settings_from_json(j);
  } catch (const wbtune::Error& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(Settings, EveryPresetRoundTripsThroughJson) {
  for (const std::string& name : preset_names()) {
    const nlohmann::json j = to_json(preset_settings(name));
    EXPECT_EQ(j.at("preset"), name);
    EXPECT_EQ(to_json(bo_settings_from_json(j)), j) << name;
    EXPECT_EQ(to_json(bo_settings_from_json(nlohmann::json::parse(j.dump()))).dump(), j.dump()) << name;
    // Read over the other preset, too: every field is written, so the base does not show.
    for (const std::string& base : preset_names())
      EXPECT_EQ(to_json(bo_settings_from_json(j, preset_settings(base))), j) << name << " over " << base;
  }
}

TEST(Settings, JsonTypesAreKept) {
  const nlohmann::json j = to_json(default_settings());
  EXPECT_TRUE(j.at("seed").is_number_unsigned());
  EXPECT_TRUE(j.at("initial_points").is_number_integer());
  EXPECT_TRUE(j.at("jitter").is_number_float());
  EXPECT_TRUE(j.at("ard").is_boolean());
  EXPECT_TRUE(j.at("grid_steps").is_array());
  EXPECT_TRUE(j.at("likelihood").at("starts").is_number_integer());
  EXPECT_TRUE(j.at("trust_region").is_object());
  EXPECT_EQ(j.at("trust_region"), to_json(default_settings().trust_region));
}

TEST(Settings, EnumNamesRoundTrip) {
  expect_names_round_trip({MeanType::zero, MeanType::constant, MeanType::data_mean, MeanType::learned},
                          mean_type_from_string);
  expect_names_round_trip({AcquisitionSearch::grid, AcquisitionSearch::continuous}, acquisition_search_from_string);
  expect_names_round_trip({RecommendationType::best_observed, RecommendationType::posterior_mean_at_samples,
                           RecommendationType::acquisition_argmin},
                          recommendation_type_from_string);
  expect_names_round_trip({BatchLie::kriging_believer, BatchLie::constant_liar_min, BatchLie::constant_liar_max},
                          batch_lie_from_string);
  expect_names_round_trip({KernelType::squared_exponential, KernelType::matern52}, kernel_type_from_string);
  expect_names_round_trip({OutputWarping::none, OutputWarping::yeo_johnson}, output_warping_from_string);
  expect_names_round_trip({FailureImputation::none, FailureImputation::worst_success}, failure_imputation_from_string);
  expect_names_round_trip({HyperparameterPolicy::fixed, HyperparameterPolicy::data_driven_length_scales,
                           HyperparameterPolicy::maximum_likelihood},
                          hyperparameter_policy_from_string);
  expect_names_round_trip({InitialDesignType::none, InitialDesignType::sobol, InitialDesignType::latin_hypercube,
                           InitialDesignType::uniform_random},
                          initial_design_type_from_string);
  expect_names_round_trip({AcquisitionType::lcb_variance, AcquisitionType::lcb_std, AcquisitionType::expected_improvement,
                           AcquisitionType::probability_of_improvement},
                          acquisition_type_from_string);
  expect_names_round_trip({KappaSchedule::paper_text, KappaSchedule::authors_code, KappaSchedule::srinivas,
                           KappaSchedule::constant},
                          kappa_schedule_from_string);
  expect_names_round_trip({ContinuousMethod::lbfgs, ContinuousMethod::direct_l}, continuous_method_from_string);
}

TEST(Settings, EveryEnumFieldReadsEveryName) {
  // Each enum field of the JSON, set to each name its to_string gives, reads back unchanged.
  const nlohmann::json base = to_json(default_settings());
  const auto check = [&](const nlohmann::json::json_pointer& at, const std::vector<std::string>& names) {
    for (const std::string& name : names) {
      nlohmann::json j = base;
      j[at] = name;
      EXPECT_EQ(to_json(bo_settings_from_json(j)), j) << at.to_string() << " = " << name;
    }
  };
  check(nlohmann::json::json_pointer("/mean"), {"zero", "constant", "data_mean", "learned"});
  check(nlohmann::json::json_pointer("/search"), {"grid", "continuous"});
  check(nlohmann::json::json_pointer("/recommendation"), {"best_observed", "posterior_mean_at_samples", "acquisition_argmin"});
  check(nlohmann::json::json_pointer("/batch_lie"), {"kriging_believer", "constant_liar_min", "constant_liar_max"});
  check(nlohmann::json::json_pointer("/kernel"), {"squared_exponential", "matern52"});
  check(nlohmann::json::json_pointer("/output_warping"), {"none", "yeo_johnson"});
  check(nlohmann::json::json_pointer("/failures"), {"none", "worst_success"});
  check(nlohmann::json::json_pointer("/hyperparameters"), {"fixed", "data_driven_length_scales", "maximum_likelihood"});
  check(nlohmann::json::json_pointer("/initial_design"), {"none", "sobol", "latin_hypercube", "uniform_random"});
  check(nlohmann::json::json_pointer("/acquisition/type"),
        {"lcb_variance", "lcb_std", "expected_improvement", "probability_of_improvement"});
  check(nlohmann::json::json_pointer("/acquisition/kappa_schedule"), {"paper_text", "authors_code", "srinivas", "constant"});
  check(nlohmann::json::json_pointer("/continuous/method"), {"lbfgs", "direct_l"});
}

TEST(Settings, RefusalsKeepTheirWording) {
  EXPECT_EQ(refusal(nlohmann::json::array()), "bo settings: expected a JSON object");
  EXPECT_EQ(refusal({{"preset", 1}}), "bo settings: preset must be a string");
  EXPECT_EQ(refusal({{"preset", "fast"}}), "bo: preset 'fast' is unknown; expected paper or default");
  EXPECT_EQ(refusal({{"grid_step", 20}}), "bo settings: unknown key 'grid_step' in settings");
  EXPECT_EQ(refusal({{"trust_region", {{"lenght", 0.5}}}}), "bo settings: unknown key 'lenght' in settings.trust_region");
  EXPECT_EQ(refusal({{"likelihood", 3}}), "bo settings: settings.likelihood must be a JSON object");
  EXPECT_EQ(refusal({{"mean", "median"}}), "bo settings: mean 'median' is unknown; expected zero, constant, data_mean or learned");
  EXPECT_EQ(refusal({{"search", "random"}}), "bo settings: search 'random' is unknown; expected grid or continuous");
  EXPECT_EQ(refusal({{"batch_lie", "x"}}),
            "bo settings: batch_lie 'x' is unknown; expected kriging_believer, constant_liar_min or constant_liar_max");
  EXPECT_EQ(refusal({{"recommendation", "x"}}),
            "bo settings: recommendation 'x' is unknown; expected best_observed, posterior_mean_at_samples or "
            "acquisition_argmin");
  EXPECT_EQ(refusal({{"initial_points", 4.5}}),
            "bo settings: settings.initial_points must be a whole number from -2147483648 to 2147483647, got 4.5");
  EXPECT_EQ(refusal({{"seed", -1}}),
            "bo settings: settings.seed must be a whole number from 0 to 18446744073709551615, got -1");
  EXPECT_EQ(refusal({{"stopping", {{"max_iterations", 1e300}}}}),
            "bo settings: settings.stopping.max_iterations must be a whole number from -2147483648 to 2147483647, got 1e+300");
  EXPECT_EQ(refusal({{"grid_steps", {3, 2.5}}}),
            "bo settings: settings.grid_steps must be a whole number from -2147483648 to 2147483647, got 2.5");
  EXPECT_EQ(refusal({{"ard", "yes"}}).rfind("bo settings: settings.ard has the wrong type (", 0), 0u);
  // The first fault in reading order wins; unknown keys come after the fields of their object.
  EXPECT_EQ(refusal({{"zz", 1}, {"seed", "x"}}).rfind("bo settings: settings.seed has the wrong type", 0), 0u);
  EXPECT_EQ(refusal({{"likelihood", {{"zz", 1}}}, {"seed", "x"}}), "bo settings: unknown key 'zz' in settings.likelihood");
  EXPECT_EQ(refusal({{"kernel", "cubic"}, {"ard", "x"}}),
            "bo: kernel 'cubic' is unknown; expected squared_exponential or matern52");
  // A whole number written as a float is fine.
  EXPECT_EQ(bo_settings_from_json({{"initial_points", 7.0}}).initial_points, 7);
}
