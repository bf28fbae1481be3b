// The records of the sample-efficiency benchmark (record/instance_parameters.hpp,
// instance_check_record.hpp, benchmark_run_record.hpp, sweep_item.hpp, benchmark_summary.hpp):
// each writes the format the benchmark has always written, byte for byte; reads back what it
// wrote, field for field; and refuses a missing or mistyped field with an Error that names the
// source and the field.
#include "../common/expect_error.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/record/benchmark_run_record.hpp"
#include "wbtune/record/benchmark_summary.hpp"
#include "wbtune/record/instance_check_record.hpp"
#include "wbtune/record/instance_parameters.hpp"
#include "wbtune/record/sweep_item.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace wbtune::record {
namespace {
namespace fs = std::filesystem;

InstanceParameters weight_parameters() {
  InstanceParameters p;
  p.values = {{"payload_mass_kg", 1.3950204507961095},
              {"target_m", std::vector<double>{0.13903339373190945, 0.25824815003428603, -0.00549708169723713}},
              {"target_offset_m", std::vector<double>{-0.010966606268090547, 0.008248150034286, -0.00549708169723713}}};
  return p;
}

// An instances.jsonl line as `wbtune bench sample-efficiency --family weight` writes it.
const std::string kInstanceLine =
    R"({"check_key":"{\"fnv1a\":\"741d62778cefb4a2\",\"levels\":2,\"parameters\":{\"payload_mass_kg\":1.3950204507961095,)"
    R"(\"target_m\":[0.13903339373190945,0.25824815003428603,-0.00549708169723713],\"target_offset_m\":)"
    R"([-0.010966606268090547,0.008248150034286,-0.00549708169723713]},\"scenario_file\":\"/s/heavy_weight.yaml\"}",)"
    R"("grid_points":16,"instance":1,"nominal_failure":"fallen: root tilted 0.500256034321 rad past 0.5",)"
    R"("nominal_goal_error_m":0.29798519093485376,"nominal_success":false,"parameters":{"payload_mass_kg":1.3950204507961095,)"
    R"("target_m":[0.13903339373190945,0.25824815003428603,-0.00549708169723713],"target_offset_m":)"
    R"([-0.010966606268090547,0.008248150034286,-0.00549708169723713]},"reason":"dropped: no point of the 2^4 grid over )"
    R"(the bounds succeeds","success_omega":null,"trials":17,"valid":false,"wall_s":5.050805154})";

// `text` with the first occurrence of `from` replaced by `to` (a field broken on purpose).
std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(InstanceParameters, NumbersAndListsByNameInTheOrderOfTheirJson) {
  const InstanceParameters p = weight_parameters();
  EXPECT_DOUBLE_EQ(p.number("payload_mass_kg"), 1.3950204507961095);
  EXPECT_EQ(p.numbers("target_m").size(), 3u);
  EXPECT_EQ(parameters_text(p).rfind(R"({"payload_mass_kg":1.3950204507961095,"target_m":[0.139)", 0), 0u) << parameters_text(p);
  expect_error_mentioning([&] { p.number("target_m"); }, {"'target_m'", "list"});
  expect_error_mentioning([&] { p.numbers("payload_mass_kg"); }, {"'payload_mass_kg'", "a number"});
  expect_error_mentioning([&] { p.number("plate_time_s"); }, {"'plate_time_s'"});
  InstanceParameters other = p;
  EXPECT_EQ(other, p);
  other.values["payload_mass_kg"] = 1.4;
  EXPECT_NE(other, p);
}

TEST(InstanceLine, ReadsAndWritesTheLinesOfInstancesJsonlByteForByte) {
  const InstanceLine line = instance_line_from_text(kInstanceLine, "/o/instances.jsonl line 2");
  EXPECT_EQ(to_text(line), kInstanceLine);
  EXPECT_EQ(line.check.instance, 1);
  EXPECT_FALSE(line.check.valid);
  EXPECT_EQ(line.check.trials, 17);
  EXPECT_EQ(line.check.grid_points, 16);
  EXPECT_FALSE(line.check.success_omega.has_value());
  EXPECT_EQ(line.check.nominal_failure, "fallen: root tilted 0.500256034321 rad past 0.5");
  EXPECT_EQ(line.parameters, weight_parameters());
  ASSERT_TRUE(line.check_key.has_value());
  EXPECT_EQ(line.check_key->fnv1a, "741d62778cefb4a2");
  EXPECT_EQ(line.check_key->levels, 2);
  EXPECT_EQ(line.check_key->scenario_file, "/s/heavy_weight.yaml");
  EXPECT_EQ(line.check_key->parameters, weight_parameters());
  const CheckKey key{"/s/heavy_weight.yaml", "741d62778cefb4a2", weight_parameters(), 2};
  EXPECT_EQ(*line.check_key, key);
  EXPECT_EQ(check_key_from_text(to_text(key), "key"), key);
}

TEST(InstanceCheck, RoundTripsAsTheResultOfACheckItem) {
  InstanceCheck c;
  c.instance = 3;
  c.valid = true;
  c.reason = "valid: the nominal trial fails and a point of the 5^2 grid succeeds (found after 6 grid rollouts)";
  c.nominal_goal_error = 0.125;
  c.grid_points = 25;
  c.trials = 7;
  c.success_omega = Eigen::Vector2d(0.15000000000000002, -0.1);
  c.wall_s = 2.5;
  const std::string text = to_text(c);
  const InstanceCheck back = instance_check_from_text(text, "result");
  EXPECT_EQ(to_text(back), text);
  ASSERT_TRUE(back.success_omega.has_value());
  EXPECT_EQ(*back.success_omega, *c.success_omega);
  EXPECT_EQ(back.nominal_failure, "");  // null: the nominal rollout ended normally
  EXPECT_EQ(back.reason, c.reason);
  // A line of a run made before check keys were recorded reads without one.
  InstanceLine old{c, weight_parameters(), std::nullopt};
  EXPECT_FALSE(instance_line_from_text(to_text(old), "old").check_key.has_value());
}

TEST(InstanceLine, ABadFieldIsAnErrorNamingTheLineAndTheField) {
  const std::string where = "/o/instances.jsonl line 2";
  expect_error_mentioning([&] { instance_line_from_text(with(kInstanceLine, R"("trials":17)", R"("trials":"17")"), where); },
                          {where, "'trials'", "an integer"});
  expect_error_mentioning([&] { instance_line_from_text(with(kInstanceLine, R"("valid":false,)", ""), where); },
                          {where, "missing field 'valid'"});
  expect_error_mentioning([&] { instance_line_from_text(with(kInstanceLine, R"("success_omega":null,)", ""), where); },
                          {where, "missing field 'success_omega'"});
  expect_error_mentioning([&] { instance_line_from_text(with(kInstanceLine, R"("payload_mass_kg":1.3950204507961095,)", R"("payload_mass_kg":"1.3950204507961095",)"), where); },
                          {where, "'parameters.payload_mass_kg'", "a number"});
  expect_error_mentioning([&] { instance_line_from_text(kInstanceLine.substr(0, 40), where); }, {where, "not JSON"});
  expect_error_mentioning([&] { instance_line_from_text(with(kInstanceLine, R"(\"levels\":2,)", ""), where); },
                          {where, "field 'check_key'", "missing field 'levels'"});
}

TrialRecord trial(int index, double objective, bool success) {
  TrialRecord t;
  t.trial = index;
  t.omega = {0.1 * index, 1.5};
  t.omega_names = {"z'", "t'"};
  t.cost.objective = objective;
  t.success = success;
  t.goal_error_m = success ? 0.01 : 0.2;
  return t;
}

BenchmarkRun sample_run() {
  BenchmarkRun r;
  r.instance = 2;
  r.optimizer = "bo";
  r.seed = (std::uint64_t{1} << 63) + 2;  // a held-out seed, beyond what a signed integer holds
  r.budget = 4;
  r.trials = {trial(0, 1.0, false), trial(1, 0.5, false), trial(2, 0.25, true)};
  r.trials_to_success = 2;
  r.end_reason = "first success";
  r.wall_s = 3.5;
  r.rollout_wall_s = 2.25;
  return r;
}

TEST(BenchmarkRun, RoundTripsAsARunsJsonlLine) {
  const std::string text = to_text(sample_run());
  EXPECT_EQ(text.find('\n'), std::string::npos);
  EXPECT_NE(text.find(R"("seed":9223372036854775810,"success":true,"trials":[{)"), std::string::npos) << text;
  const BenchmarkRun back = benchmark_run_from_text(text, "runs.jsonl line 1");
  EXPECT_EQ(to_text(back), text);
  EXPECT_EQ(back.seed, sample_run().seed);
  EXPECT_EQ(back.trials.size(), 3u);
  EXPECT_EQ(back.trials_to_success, std::optional<int>(2));
  EXPECT_DOUBLE_EQ(back.trials[1].cost.objective, 0.5);
  EXPECT_EQ(back.error, "");
  // A run that could not be carried out keeps its error.
  BenchmarkRun failed = sample_run();
  failed.trials.clear();
  failed.trials_to_success.reset();
  failed.end_reason = "error";
  failed.error = "child 4 killed by signal 9";
  const BenchmarkRun failed_back = benchmark_run_from_text(to_text(failed), "result");
  EXPECT_EQ(failed_back.error, failed.error);
  EXPECT_EQ(to_text(failed_back), to_text(failed));
}

TEST(BenchmarkRun, ABadFieldIsAnErrorNamingTheRunAndTheField) {
  const std::string text = to_text(sample_run());
  expect_error_mentioning([&] { benchmark_run_from_text(with(text, R"("budget":4,)", ""), "runs.jsonl line 3"); },
                          {"runs.jsonl line 3", "missing field 'budget'"});
  expect_error_mentioning([&] { benchmark_run_from_text(with(text, R"("success":true)", R"("success":false)"), "runs.jsonl line 3"); },
                          {"runs.jsonl line 3", "run of bo on instance 2", "'success'", "'trials_to_success'"});
  expect_error_mentioning([&] { benchmark_run_from_text(with(text, R"("trial":1})", R"("trial":"one"})"), "runs.jsonl line 3"); },
                          {"runs.jsonl line 3", "run of bo on instance 2", "trials[1]", "'trial'"});
  expect_error_mentioning([&] { benchmark_run_from_text(with(text, R"("seed":9223372036854775810)", R"("seed":-1)"), "r"); },
                          {"'seed'", "a whole number >= 0"});
}

TEST(SweepItem, CheckAndRunItemsRoundTripAsText) {
  SweepItem check;
  check.kind = SweepItem::Kind::check;
  check.instance = 1;
  check.parameters = weight_parameters();
  const std::string check_text = to_text(check);
  EXPECT_EQ(check_text.rfind(R"({"instance":1,"kind":"check","parameters":{"payload_mass_kg":)", 0), 0u) << check_text;
  EXPECT_EQ(check_text.find("optimizer"), std::string::npos);
  EXPECT_EQ(sweep_item_from_text(check_text, "item"), check);

  SweepItem run = check;
  run.kind = SweepItem::Kind::run;
  run.optimizer = "cmaes";
  run.seed = 7;
  const std::string run_text = to_text(run);
  EXPECT_EQ(sweep_item_from_text(run_text, "item"), run);
  EXPECT_NE(sweep_item_from_text(run_text, "item"), check);

  expect_error_mentioning([&] { sweep_item_from_text(with(run_text, R"("kind":"run")", R"("kind":"walk")"), "item"); },
                          {"item", "'kind'", "walk"});
  expect_error_mentioning([&] { sweep_item_from_text(with(run_text, R"("seed":7)", R"("seed":7.5)"), "item"); },
                          {"item", "'seed'"});
  expect_error_mentioning([&] { sweep_item_from_text(with(run_text, R"("optimizer":"cmaes",)", ""), "item"); },
                          {"item", "missing field 'optimizer'"});
}

OptimizerStatistics statistics(const std::string& name, int runs) {
  OptimizerStatistics s;
  s.optimizer = name;
  s.runs = runs;
  s.errors = 1;
  s.successes = runs ? 1 : 0;
  s.success_rate = runs ? 0.5 : 0.0;
  s.median_trials_to_success = runs ? std::optional<double>(2.5) : std::nullopt;
  s.q25_trials_to_success = runs ? std::optional<double>(1.0) : std::nullopt;
  s.median_trials_among_successes = runs ? std::optional<double>(2.0) : std::nullopt;
  s.success_rate_after = {0.0, 0.25, 0.5};
  if (runs) s.median_best_cost_after = {1.0, 0.75, 0.5};
  s.wall_s_total = 4.5;
  s.wall_s_median = 2.25;
  s.trials_total = 5.0;
  if (runs) {
    s.success_rate_interval = {0.1, 0.9};
    s.average_running_time = 6.0;
    s.average_running_time_interval = {2.0, std::nullopt};  // an infinite upper bound
    s.median_trials_to_success_interval = {1.5, std::nullopt};
    s.failed_before_first_success = {2, 1, 0};
    s.failed_over_run = {3, 1, 1};
  }
  s.bootstrap_resamples = 2000;
  s.bootstrap_seed = 18446744073709551557ull;  // beyond 2^63
  return s;
}

BenchmarkSummary sample_summary() {
  BenchmarkSummary s;
  s.family = "weight";
  s.scenario_file = "/s/heavy_weight.yaml";
  s.seed = 3;
  s.held_out = true;
  s.budget = 2;
  s.full_budget = true;
  s.batch = 2;
  s.jobs = 2;
  s.check_levels = 2;
  s.failure_cost = 10.0;
  s.bo_overrides = R"({"failures":"none"})";
  s.checks_reused_from = "/o/instances.jsonl";
  s.instances_generated = 3;
  s.instances_valid = 2;
  s.instances_dropped = {{1, "dropped: no point of the 2^4 grid over the bounds succeeds", weight_parameters()}};
  s.optimizers = {"random", "bo"};
  s.results = {statistics("random", 2), statistics("bo", 0)};
  s.rules = {{"batch", "one point at a time"}, {"seeds", "every optimiser runs with seed + instance index"}};
  s.wall_s = 15.25;
  return s;
}

fs::path scratch_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wbtune-record-tests-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string text_of(const fs::path& file) {
  std::stringstream s;
  s << std::ifstream(file).rdbuf();
  return s.str();
}

TEST(BenchmarkSummary, RoundTripsThroughSummaryJson) {
  const fs::path file = scratch_file("summary.json");
  write_benchmark_summary(file, sample_summary());
  const std::string written = text_of(file);
  EXPECT_NE(written.find("\n  \"bo_overrides\": {\n    \"failures\": \"none\"\n  },\n"), std::string::npos) << written;
  EXPECT_NE(written.find("\"instance_range\": \"held_out\""), std::string::npos);
  const BenchmarkSummary back = read_benchmark_summary(file);
  EXPECT_EQ(to_json(back), to_json(sample_summary()));
  EXPECT_EQ(back.bo_overrides, sample_summary().bo_overrides);
  ASSERT_EQ(back.results.size(), 2u);
  EXPECT_EQ(back.results[0].optimizer, "random");  // in the order of optimizers, not of the JSON keys
  EXPECT_EQ(back.results[1].runs, 0);
  EXPECT_TRUE(to_json(back).at("results").at("bo").at("success_rate").is_null());  // no runs: no rate
  EXPECT_EQ(back.results[0].failed_over_run, (FailedTrialCounts{3, 1, 1}));
  EXPECT_EQ(back.results[0].bootstrap_seed, 18446744073709551557ull);
  EXPECT_FALSE(back.results[0].average_running_time_interval.high.has_value());
  const nlohmann::json random = to_json(back).at("results").at("random");
  EXPECT_TRUE(random.at("average_running_time_interval_95").at("high").is_null());
  EXPECT_DOUBLE_EQ(random.at("failed_trials").at("over_run").at("falls").at("mean_per_run").get<double>(), 1.5);  // 3 over 2 runs
  EXPECT_TRUE(to_json(back).at("results").at("bo").at("failed_trials").at("over_run").at("falls").at("mean_per_run").is_null());
  EXPECT_EQ(back.instances_dropped.at(0).parameters, weight_parameters());
  EXPECT_EQ(back.figure_error, "");
  // No overrides, no reused checks, and a figure that could not be drawn.
  BenchmarkSummary plain = sample_summary();
  plain.bo_overrides.clear();
  plain.checks_reused_from.clear();
  plain.figure_error = "gnuplot: not found";
  const nlohmann::json j = to_json(plain);
  EXPECT_TRUE(j.at("bo_overrides").is_null());
  EXPECT_TRUE(j.at("files").at("figure").is_null());
  EXPECT_EQ(to_json(benchmark_summary_from_json(j, "summary.json")), j);
  fs::remove_all(file.parent_path());
}

TEST(BenchmarkSummary, ABadFieldIsAnErrorNamingTheFileAndTheField) {
  const nlohmann::json good = to_json(sample_summary());
  auto broken = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return j;
  };
  expect_error_mentioning([&] { benchmark_summary_from_json(broken([](nlohmann::json& j) { j.erase("budget"); }), "/o/summary.json"); },
                          {"/o/summary.json", "missing field 'budget'"});
  expect_error_mentioning(
      [&] { benchmark_summary_from_json(broken([](nlohmann::json& j) { j["results"]["random"]["runs"] = "2"; }), "/o/summary.json"); },
      {"/o/summary.json", "'results.random.runs'", "an integer"});
  expect_error_mentioning(
      [&] {
        benchmark_summary_from_json(
            broken([](nlohmann::json& j) { j["results"]["random"]["failed_trials"]["over_run"].erase("qp_failures"); }),
            "/o/summary.json");
      },
      {"/o/summary.json", "missing field 'results.random.failed_trials.over_run.qp_failures'"});
  expect_error_mentioning(
      [&] {
        benchmark_summary_from_json(
            broken([](nlohmann::json& j) { j["results"]["random"]["average_running_time_interval_95"].erase("low"); }),
            "/o/summary.json");
      },
      {"/o/summary.json", "missing field 'results.random.average_running_time_interval_95.low'"});
  expect_error_mentioning(
      [&] { benchmark_summary_from_json(broken([](nlohmann::json& j) { j["results"].erase("bo"); }), "/o/summary.json"); },
      {"/o/summary.json", "'results'", "1 entries"});
  expect_error_mentioning(
      [&] { benchmark_summary_from_json(broken([](nlohmann::json& j) { j["instance_range"] = "test"; }), "/o/summary.json"); },
      {"'instance_range'", "test"});
  expect_error_mentioning(
      [&] { benchmark_summary_from_json(broken([](nlohmann::json& j) { j["files"]["figure"] = nullptr; }), "/o/summary.json"); },
      {"'files.figure'", "'figure_error'"});
  expect_error_mentioning(
      [&] { benchmark_summary_from_json(broken([](nlohmann::json& j) { j["bo_overrides"] = 5; }), "/o/summary.json"); },
      {"'bo_overrides'", "a JSON object"});
  expect_error_mentioning(
      [&] {
        benchmark_summary_from_json(broken([](nlohmann::json& j) { j["instances_dropped"][0]["reason"] = 1; }), "/o/summary.json");
      },
      {"'instances_dropped[0].reason'", "a string"});
  expect_error_mentioning([&] { read_benchmark_summary(scratch_file("absent.json")); }, {"absent.json"});
}

// --repeats and --reflect: a run's repeat and reflected axes are written only when set, so a
// sweep with one repeat and no reflection writes its lines as it always did.
TEST(BenchmarkRun, RepeatAndReflectedAxesRoundTripAndAreAbsentWhenUnset) {
  const std::string plain = to_text(sample_run());
  EXPECT_EQ(plain.find("repeat"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("reflected_axes"), std::string::npos) << plain;
  const BenchmarkRun plain_back = benchmark_run_from_text(plain, "runs.jsonl line 1");
  EXPECT_FALSE(plain_back.repeat.has_value());
  EXPECT_FALSE(plain_back.reflected_axes.has_value());

  BenchmarkRun run = sample_run();
  run.repeat = 3;
  run.reflected_axes = std::vector<int>{0, 2};
  const std::string text = to_text(run);
  EXPECT_NE(text.find(R"("reflected_axes":[0,2],"repeat":3,"rollout_wall_s":2.25,)"), std::string::npos) << text;
  const BenchmarkRun back = benchmark_run_from_text(text, "runs.jsonl line 2");
  EXPECT_EQ(back.repeat, std::optional<int>(3));
  EXPECT_EQ(back.reflected_axes, std::optional<std::vector<int>>(std::vector<int>{0, 2}));
  EXPECT_EQ(to_text(back), text);
  // A reflection that flips nothing is an empty list, not an absent one.
  run.reflected_axes = std::vector<int>{};
  EXPECT_EQ(benchmark_run_from_text(to_text(run), "r").reflected_axes, std::optional<std::vector<int>>(std::vector<int>{}));

  run.reflected_axes = std::vector<int>{0, 2};
  const std::string good = to_text(run);
  for (const char* bad : {R"("reflected_axes":[2,0])", R"("reflected_axes":[0.5])", R"("reflected_axes":[-1])"})
    expect_error_mentioning([&] { benchmark_run_from_text(with(good, R"("reflected_axes":[0,2])", bad), "runs.jsonl line 4"); },
                            {"runs.jsonl line 4", "run of bo on instance 2", "'reflected_axes'", "ascending whole numbers"});
  expect_error_mentioning([&] { benchmark_run_from_text(with(good, R"("repeat":3)", R"("repeat":-3)"), "runs.jsonl line 5"); },
                          {"runs.jsonl line 5", "'repeat'", "-3"});
  expect_error_mentioning([&] { benchmark_run_from_text(with(good, R"("repeat":3)", R"("repeat":"3")"), "runs.jsonl line 6"); },
                          {"runs.jsonl line 6", "'repeat'"});
}

TEST(SweepItem, ARunItemCarriesItsRepeatOnlyWhenSet) {
  SweepItem run;
  run.kind = SweepItem::Kind::run;
  run.instance = 0;
  run.parameters = weight_parameters();
  run.optimizer = "random";
  run.seed = 11;
  EXPECT_EQ(to_text(run).find("repeat"), std::string::npos);
  EXPECT_EQ(sweep_item_from_text(to_text(run), "item"), run);
  run.repeat = 4;
  const std::string text = to_text(run);
  EXPECT_NE(text.find(R"("repeat":4,"seed":11)"), std::string::npos) << text;
  EXPECT_EQ(sweep_item_from_text(text, "item"), run);
  expect_error_mentioning([&] { sweep_item_from_text(with(text, R"("repeat":4)", R"("repeat":true)"), "item"); }, {"item", "'repeat'"});
}

TEST(BenchmarkSummary, TheSuccessRateBandAndTheFiguresRoundTrip) {
  BenchmarkSummary s = sample_summary();
  s.results[0].success_rate_after_low = {0.0, 0.0, 0.25};
  s.results[0].success_rate_after_high = {0.0, 0.5, 1.0};
  const nlohmann::json j = to_json(s);
  const nlohmann::json& band = j.at("results").at("random").at("success_rate_after_trials_interval_95");
  EXPECT_EQ(band.at("low"), nlohmann::json({0.0, 0.0, 0.25}));
  EXPECT_EQ(band.at("high"), nlohmann::json({0.0, 0.5, 1.0}));
  EXPECT_TRUE(j.at("results").at("bo").at("success_rate_after_trials_interval_95").at("low").empty());  // no runs
  EXPECT_EQ(j.at("files").at("figure"), "success_rate.png");
  EXPECT_EQ(j.at("files").at("runtime_ecdf_figure"), "runtime_ecdf.png");
  EXPECT_EQ(j.at("files").at("failed_trials_figure"), "failed_trials.png");
  const BenchmarkSummary back = benchmark_summary_from_json(j, "/o/summary.json");
  EXPECT_EQ(back.results[0].success_rate_after_low, s.results[0].success_rate_after_low);
  EXPECT_EQ(back.results[0].success_rate_after_high, s.results[0].success_rate_after_high);
  EXPECT_EQ(to_json(back), j);
  // The figures could not be drawn: all of them null, and the reader holds them to figure_error.
  s.figure_error = "gnuplot: not found";
  const nlohmann::json none = to_json(s);
  for (const char* key : {"figure", "runtime_ecdf_figure", "failed_trials_figure"}) EXPECT_TRUE(none.at("files").at(key).is_null()) << key;
  EXPECT_EQ(to_json(benchmark_summary_from_json(none, "/o/summary.json")), none);
  auto broken = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json b = j;
    edit(b);
    return b;
  };
  expect_error_mentioning(
      [&] { benchmark_summary_from_json(broken([](nlohmann::json& b) { b["files"]["runtime_ecdf_figure"] = nullptr; }), "/o/summary.json"); },
      {"/o/summary.json", "'files.runtime_ecdf_figure'", "'figure_error'"});
  expect_error_mentioning(
      [&] { benchmark_summary_from_json(broken([](nlohmann::json& b) { b["files"].erase("failed_trials_figure"); }), "/o/summary.json"); },
      {"/o/summary.json", "missing field 'files.failed_trials_figure'"});
  expect_error_mentioning(
      [&] {
        benchmark_summary_from_json(
            broken([](nlohmann::json& b) { b["results"]["random"]["success_rate_after_trials_interval_95"]["high"] = {0.0, 1.0}; }),
            "/o/summary.json");
      },
      {"/o/summary.json", "'results.random.success_rate_after_trials_interval_95.high'", "3 and 2 values"});
  expect_error_mentioning(
      [&] {
        benchmark_summary_from_json(broken([](nlohmann::json& b) { b["results"]["random"].erase("success_rate_after_trials_interval_95"); }),
                                    "/o/summary.json");
      },
      {"/o/summary.json", "missing field 'results.random.success_rate_after_trials_interval_95'"});
  expect_error_mentioning(
      [&] {
        benchmark_summary_from_json(
            broken([](nlohmann::json& b) { b["results"]["random"]["success_rate_after_trials_interval_95"]["low"][1] = "x"; }),
            "/o/summary.json");
      },
      {"/o/summary.json", "'results.random.success_rate_after_trials_interval_95.low'"});
}

}  // namespace
}  // namespace wbtune::record
