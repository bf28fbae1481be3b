// The records of summary.json, surrogate.json and run.json (record/): each reads back what it
// wrote, field for field and byte for byte; a rollout's summary has no optimisation block; a
// missing or mistyped field is an error naming the file and the field; the fallbacks of older
// files.
#include "wbtune/common/error.hpp"
#include "../common/expect_error.hpp"
#include "wbtune/record/json_fields.hpp"
#include "wbtune/record/run_info.hpp"
#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/surrogate_record.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace wbtune::record {
namespace {
namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;


std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wbtune_run_records_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

RunSummary rollout_summary() {
  RunSummary s;
  s.scenario = "reach";
  s.scenario_file = "/s/reach.yaml";
  s.scene_model = "/m/scene.xml";
  s.robot_model = "/m/robot.xml";
  s.omega_names = {"z'", "t'"};
  s.omega_units = {"m", "s"};
  s.lower = {-0.1, 0.25};
  s.upper = {0.35, 2.5};
  s.camera.azimuth = 90.0;
  s.optimizer = "rollout";
  s.goal = std::array<double, 3>{0.3, -0.1, 0.9};
  s.nominal = {0, false, std::nullopt, {0.1, 1.5}, 1.25, true};
  s.optimized = s.nominal;
  s.trials = 1;
  s.sim_s = 1.5;
  s.rollout_wall_s = 0.5;
  s.rollout_realtime_factor = 3.0;
  s.wall_s = 0.75;
  return s;
}

RunSummary optimisation_summary() {
  RunSummary s = rollout_summary();
  s.robot_description = "/m/robot.robot.yaml";
  s.snapshot_times = {0.5, 1.0};
  s.camera = {std::array<double, 3>{0.0, -0.1, 0.75}, 1.7, 150.0, -15.0};
  s.preset = "default";
  s.optimizer = "bo-default";
  s.optimized = {4, true, 0.01, {0.2, 1.0}, 0.5, false};
  s.trials = 5;
  s.trials_to_success = 4;
  s.failed_trials = RunFailedTrials{{2, 1, 0}, {3, 1, 1}};
  s.confidence = 99.5;
  s.converged = true;
  OptimizationEnd& end = s.optimisation.emplace();
  end.seed = 18446744073709551615ull;  // any 64-bit seed
  end.recommended = s.optimized;
  end.stop_reason = "confidence reached";
  end.resumed_trials = 2;
  end.cost_scalings.first_trial_total = 12.0;
  end.parallel = ParallelRun{2, "processes", 3, 4, 0.25, 0.125};
  return s;
}

TEST(RunSummaryRecord, ReadsBackWhatItWroteByteForByte) {
  for (const RunSummary& written : {rollout_summary(), optimisation_summary()}) {
    const fs::path dir = scratch(written.optimizer);
    write_run_summary(dir / "summary.json", written);
    const RunSummary read = read_run_summary(dir / "summary.json");
    EXPECT_EQ(to_json(read), to_json(written));
    write_run_summary(dir / "again.json", read);
    EXPECT_EQ(text_of(dir / "again.json"), text_of(dir / "summary.json"));
    EXPECT_FALSE(fs::exists(dir / "summary.json.tmp"));
  }
}

TEST(RunSummaryRecord, ARolloutHasNoOptimisationFieldsAndOptionalKeysAreLeftOut) {
  const nlohmann::json rollout = to_json(rollout_summary());
  for (const char* key : {"seed", "recommended", "stop_reason", "interrupted", "resumed_trials", "cost_scalings", "parallel",
                          "robot_description", "already_finished"})
    EXPECT_FALSE(rollout.contains(key)) << key;
  EXPECT_TRUE(rollout.at("trials_to_success").is_null());
  EXPECT_TRUE(rollout.at("confidence").is_null());
  EXPECT_TRUE(rollout.at("nominal").at("goal_error_m").is_null());
  EXPECT_EQ(rollout.at("camera"), (nlohmann::json{{"azimuth", 90.0}}));
  EXPECT_FALSE(run_summary_from_json(rollout, "x").optimisation.has_value());
  const nlohmann::json optimisation = to_json(optimisation_summary());
  EXPECT_EQ(optimisation.at("seed").get<std::uint64_t>(), 18446744073709551615ull);
  EXPECT_TRUE(optimisation.at("cost_scalings").at("first_trial_max_energy").is_null());
  EXPECT_EQ(optimisation.at("parallel").at("workers"), "processes");
  EXPECT_EQ(optimisation.at("failed_trials").at("before_first_success"),
            (nlohmann::json{{"falls", 2}, {"qp_failures", 1}, {"other_failures", 0}}));
  EXPECT_FALSE(rollout.contains("failed_trials"));
}

TEST(RunSummaryRecord, OnlyARunWithAPresetAndAFailedNominalTrialExpectsASurrogate) {
  RunSummary s = optimisation_summary();
  EXPECT_TRUE(s.surrogate_expected());
  s.nominal.success = true;
  EXPECT_FALSE(s.surrogate_expected());
  s = optimisation_summary();
  s.preset = "";
  s.optimizer = "cmaes";
  EXPECT_FALSE(s.surrogate_expected());
  EXPECT_FALSE(rollout_summary().surrogate_expected());
}

TEST(RunSummaryRecord, ErrorsNameTheFileAndTheField) {
  const nlohmann::json good = to_json(optimisation_summary());
  const auto error_with = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json bad = good;
    edit(bad);
    return error_of([&] { run_summary_from_json(bad, "/r/summary.json"); });
  };
  EXPECT_THAT(error_with([](nlohmann::json& j) { j.erase("trials"); }), AllOf(HasSubstr("/r/summary.json"), HasSubstr("'trials'")));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j["seed"] = -1; }), AllOf(HasSubstr("'seed'"), HasSubstr("whole number >= 0")));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j.erase("stop_reason"); }), HasSubstr("'stop_reason'"));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j["parallel"].erase("batches"); }), HasSubstr("'parallel.batches'"));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j["failed_trials"]["over_run"].erase("falls"); }),
              AllOf(HasSubstr("/r/summary.json"), HasSubstr("'failed_trials.over_run.falls'")));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j["camera"]["lookat"] = {1.0}; }),
              AllOf(HasSubstr("'camera.lookat'"), HasSubstr("1 entries, expected 3")));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j["camera"]["distance"] = 0.0; }), HasSubstr("must be positive"));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j["optimized"]["omega"] = {1.0}; }),
              AllOf(HasSubstr("'optimized.omega'"), HasSubstr("expected 2")));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j["snapshot_times"] = std::vector<double>(51, 0.5); }),
              AllOf(HasSubstr("'snapshot_times'"), HasSubstr("at most 50")));
}

TEST(RunSummaryRecord, OlderSummariesReadWithTheirFallbacks) {
  nlohmann::json older = to_json(optimisation_summary());
  for (const char* key : {"robot_model", "goal", "recommended", "interrupted", "resumed_trials", "camera", "failed_trials"})
    older.erase(key);
  const RunSummary s = run_summary_from_json(older, "x");
  EXPECT_FALSE(s.failed_trials.has_value());
  EXPECT_EQ(s.robot_model, "");
  EXPECT_FALSE(s.goal.has_value());
  ASSERT_TRUE(s.optimisation.has_value());
  EXPECT_FALSE(s.optimisation->recommended.has_value());
  EXPECT_FALSE(s.optimisation->interrupted);
  EXPECT_EQ(s.optimisation->resumed_trials, 0);
  EXPECT_FALSE(s.camera.lookat || s.camera.distance || s.camera.azimuth || s.camera.elevation);
}

SurrogateRecord surrogate(int dims) {
  SurrogateRecord g;
  g.dims = {0, dims - 1};
  g.names = {"a", "b"};
  g.x = {0.0, 0.5, 1.0};
  g.y = {1.0, 2.0};
  g.mean = {{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}};
  g.std = {{0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}};
  for (int k = 0; k < 2; ++k) {
    g.samples.emplace_back(static_cast<std::size_t>(dims), 0.25 * k);
    g.costs.push_back(1.0 + k);
  }
  g.optimum.assign(static_cast<std::size_t>(dims), 0.5);
  for (int k = 1; k < dims - 1; ++k) g.slice_fixed[k] = 0.5;
  return g;
}

TEST(SurrogateRecordFile, ReadsBackWhatItWroteByteForByteWithAndWithoutASlice) {
  for (const int dims : {2, 12}) {
    const fs::path dir = scratch("surrogate_" + std::to_string(dims));
    write_surrogate_record(dir / "surrogate.json", surrogate(dims));
    const SurrogateRecord read = read_surrogate_record(dir / "surrogate.json");
    EXPECT_EQ(to_json(read), to_json(surrogate(dims)));
    EXPECT_EQ(read.slice_fixed.size(), static_cast<std::size_t>(dims - 2));
    EXPECT_EQ(to_json(read).at("slice").is_null(), dims == 2);
    write_surrogate_record(dir / "again.json", read);
    EXPECT_EQ(text_of(dir / "again.json"), text_of(dir / "surrogate.json"));
  }
  nlohmann::json no_samples = to_json(surrogate(2));
  no_samples["samples"] = nlohmann::json::array();
  no_samples["costs"] = nlohmann::json::array();
  EXPECT_TRUE(surrogate_from_json(no_samples, "x").samples.empty());
}

TEST(SurrogateRecordFile, ErrorsNameTheFileAndTheField) {
  const nlohmann::json good = to_json(surrogate(3));
  const auto error_with = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json bad = good;
    edit(bad);
    return error_of([&] { surrogate_from_json(bad, "/r/surrogate.json"); });
  };
  EXPECT_THAT(error_with([](nlohmann::json& j) { j.erase("std"); }), AllOf(HasSubstr("/r/surrogate.json"), HasSubstr("'std'")));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j["mean"].erase(1); }), AllOf(HasSubstr("'mean'"), HasSubstr("1 x 3")));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j["costs"].erase(0); }), HasSubstr("'costs' has 1 entries but 'samples' has 2"));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j["dims"] = {0, 5}; }), HasSubstr("refers to component 5"));
  EXPECT_THAT(error_with([](nlohmann::json& j) { j["slice"]["fixed"]["one"] = 1.0; }), HasSubstr("key 'one'"));
}

RunInfo run_info(int parallel) {
  RunInfo r;
  r.scenario_file = "/s/reach.yaml";
  r.optimizer = "bo";
  r.preset = "paper";
  r.seed = 7;
  r.omega_names = {"z'", "t'"};
  r.parallel = parallel;
  r.inputs = std::map<std::string, InputFile>{{"scenario", {"/s/reach.yaml", "0123456789abcdef"}},
                                              {"robot.model", {"/m/robot.xml", "unreadable"}}};
  return r;
}

TEST(RunInfoFile, ReadsBackWhatItWroteAndLeavesOutAWidthOfOne) {
  for (const int parallel : {1, 3}) {
    const fs::path dir = scratch("run_info_" + std::to_string(parallel));
    write_run_info(dir / "run.json", run_info(parallel));
    const RunInfo read = read_run_info(dir / "run.json");
    EXPECT_EQ(to_json(read), to_json(run_info(parallel)));
    EXPECT_EQ(read.parallel, parallel);
    EXPECT_EQ(to_json(read).contains("parallel"), parallel > 1);
  }
  nlohmann::json older = to_json(run_info(1));
  older.erase("inputs");
  EXPECT_FALSE(run_info_from_json(older, "x").inputs.has_value());
}

TEST(RunInfoFile, ErrorsNameTheFileAndTheField) {
  const fs::path dir = scratch("run_info_errors");
  std::ofstream(dir / "run.json") << "[]\n";
  EXPECT_THAT(error_of([&] { read_run_info(dir / "run.json"); }),
              AllOf(HasSubstr((dir / "run.json").string()), HasSubstr("expected a JSON object")));
  nlohmann::json bad = to_json(run_info(1));
  bad["inputs"]["scenario"].erase("hash");
  EXPECT_THAT(error_of([&] { run_info_from_json(bad, "/r/run.json"); }), HasSubstr("'inputs.scenario.hash'"));
  bad = to_json(run_info(1));
  bad["parallel"] = 1;
  EXPECT_THAT(error_of([&] { run_info_from_json(bad, "/r/run.json"); }), HasSubstr("'parallel'"));
}

}  // namespace
}  // namespace wbtune::record
