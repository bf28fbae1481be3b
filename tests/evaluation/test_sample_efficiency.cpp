// The benchmark on real simulations, kept small: an instance check that drops what it must and
// keeps what it must, a run counted like `wbtune optimize` and reproducible for a seed, and a
// tiny benchmark (2 obstacle instances, budget 4, 2 optimisers, 2 workers) that writes every
// file with the keys the issue names, consistent with each other.
#include "../common/json_lines.hpp"
#include "../common/expect_error.hpp"
#include "../report/png_check.hpp"
#include "wbtune/scenario/disturbances/obstacle.hpp"
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/evaluation/instance_check.hpp"
#include "wbtune/evaluation/sample_efficiency.hpp"
#include "wbtune/experience/experience_store.hpp"
#include "wbtune/optim/experience_link.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace wbtune::evaluation {
namespace {

namespace fs = std::filesystem;

// Per process, so test runs of several checkouts at once do not share folders.
fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wbtune-evaluation-tests-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  return dir;
}

ProblemInstance obstacle_instance(int index = 0) {
  const scenario::Scenario base = scenario::load_scenario(default_family_scenario(Family::obstacle));
  return generate_instances(Family::obstacle, base, 1, index + 1).back();
}

TEST(InstanceCheck, DropsAnInstanceWhoseNominalTrialSucceeds) {
  ProblemInstance instance = obstacle_instance();
  instance.scenario.disturbances.of_type<scenario::ObstacleSpec>()[0]->time = 100.0;  // the plate never appears in time
  const InstanceCheck check = check_instance(instance, 2);
  EXPECT_FALSE(check.valid);
  EXPECT_TRUE(check.nominal_success);
  EXPECT_EQ(check.trials, 1);
  EXPECT_NE(check.reason.find("nominal trial succeeds"), std::string::npos) << check.reason;
}

TEST(InstanceCheck, KeepsAnInstanceWhenAGridPointSucceedsAndThatPointReallySucceeds) {
  const ProblemInstance instance = obstacle_instance();
  const InstanceCheck check = check_instance(instance, 2);
  EXPECT_FALSE(check.nominal_success);
  ASSERT_TRUE(check.valid) << check.reason;
  ASSERT_TRUE(check.success_omega.has_value());
  const scenario::TrialRunner runner(instance.scenario);
  EXPECT_TRUE(runner.run(*check.success_omega).success);
  // A corner of the box: every coordinate on a bound.
  for (Eigen::Index i = 0; i < check.success_omega->size(); ++i)
    EXPECT_TRUE((*check.success_omega)(i) == runner.bounds().lower(i) || (*check.success_omega)(i) == runner.bounds().upper(i));
  EXPECT_EQ(to_json(record::instance_check_from_json(to_json(check), "check")), to_json(check));
}

TEST(BenchmarkRun, CountsTrialsLikeOptimizeAndIsReproducible) {
  const ProblemInstance instance = obstacle_instance();
  const BenchmarkRun a = run_benchmark(instance, "random", 3, 5, /*full_budget=*/true);
  const BenchmarkRun b = run_benchmark(instance, "random", 3, 5, true);
  ASSERT_EQ(a.trials.size(), 4u);  // the nominal trial 0, then trials 1..3
  const scenario::TrialRunner runner(instance.scenario);
  const Eigen::VectorXd nominal = runner.default_omega();
  EXPECT_EQ(a.trials[0].omega, std::vector<double>(nominal.data(), nominal.data() + nominal.size()));
  EXPECT_FALSE(a.trials[0].success);
  EXPECT_DOUBLE_EQ(a.trials[0].cost.objective, 1.0);  // the cost is normalised by the nominal trial
  for (std::size_t k = 0; k < a.trials.size(); ++k) {
    EXPECT_EQ(a.trials[k].trial, static_cast<int>(k));
    EXPECT_EQ(a.trials[k].omega, b.trials[k].omega);
    EXPECT_EQ(a.trials[k].cost.objective, b.trials[k].cost.objective);
  }
  EXPECT_EQ(a.trials_to_success, b.trials_to_success);
  if (a.trials_to_success) {
    EXPECT_TRUE(a.trials[static_cast<std::size_t>(*a.trials_to_success)].success);
  }
  expect_error_mentioning([&] { run_benchmark(instance, "simplex", 3, 1); }, {"'simplex'", "cmaes"});
  expect_error_mentioning([&] { run_benchmark(instance, "random", 0, 1); }, {"--budget", "0"});
}

TEST(SampleEfficiency, TinyBenchmarkWritesEveryFileWithTheRightKeys) {
  const fs::path out = temp_dir("tiny");
  SampleEfficiencyOptions options;
  options.family = Family::obstacle;
  options.instances = 2;
  options.budget = 4;
  options.optimizers = {"bo", "random"};
  options.jobs = 2;
  options.seed = 3;
  options.check_levels = 2;
  options.out_dir = out.string();
  const record::BenchmarkSummary typed = run_sample_efficiency(options);
  const nlohmann::json summary = record::to_json(typed);

  // instances.jsonl: one line per generated instance with its parameters and verdict.
  const std::vector<nlohmann::json> instances = read_json_lines(out / "instances.jsonl");
  ASSERT_EQ(instances.size(), 2u);
  int valid = 0;
  for (const nlohmann::json& i : instances) {
    for (const char* key : {"instance", "valid", "reason", "parameters", "nominal_success", "trials"}) EXPECT_TRUE(i.contains(key)) << key;
    valid += i["valid"].get<bool>();
  }
  EXPECT_EQ(summary["instances_valid"].get<int>(), valid);
  EXPECT_EQ(summary["instances_dropped"].size(), static_cast<std::size_t>(2 - valid));

  // runs.jsonl: every optimiser on every valid instance.
  const std::vector<nlohmann::json> runs = read_json_lines(out / "runs.jsonl");
  ASSERT_EQ(runs.size(), static_cast<std::size_t>(2 * valid));
  std::map<std::string, int> successes;
  for (const nlohmann::json& r : runs) {
    EXPECT_FALSE(r.contains("error")) << r.dump();
    EXPECT_EQ(r.at("seed").get<std::uint64_t>(), run_seed(3, false, r.at("instance").get<int>()));
    const nlohmann::json& trials = r.at("trials");
    ASSERT_GE(trials.size(), 2u);
    EXPECT_LE(trials.size(), 5u);
    EXPECT_FALSE(trials[0]["success"].get<bool>());
    if (!r["trials_to_success"].is_null()) {
      const int first = r["trials_to_success"].get<int>();
      EXPECT_TRUE(trials[static_cast<std::size_t>(first)]["success"].get<bool>());
      EXPECT_EQ(static_cast<int>(trials.size()), first + 1);  // a run ends at its first success
      ++successes[r["optimizer"].get<std::string>()];
    }
  }

  // summary.json: per optimiser success_rate and median_trials_to_success, consistent with the runs.
  for (const std::string name : {"bo", "random"}) {
    const nlohmann::json& s = summary.at("results").at(name);
    for (const char* key : {"success_rate", "median_trials_to_success", "q25_trials_to_success", "q75_trials_to_success",
                            "median_best_cost_after_trials", "success_rate_after_trials", "wall_s_total"})
      EXPECT_TRUE(s.contains(key)) << name << " " << key;
    EXPECT_EQ(s["runs"].get<int>(), valid);
    if (valid) {
      EXPECT_DOUBLE_EQ(s["success_rate"].get<double>(), static_cast<double>(successes[name]) / valid);
    }
    EXPECT_EQ(s["success_rate_after_trials"].size(), 5u);
  }
  std::ifstream written(out / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(written), summary);
  EXPECT_EQ(record::to_json(record::read_benchmark_summary(out / "summary.json")), summary);
  EXPECT_EQ(typed.instances_valid, valid);

  // summary.csv: a header and one row per optimiser; summary.md: a table row per optimiser.
  std::ifstream csv(out / "summary.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("optimizer,runs,errors,successes,success_rate,median_trials_to_success", 0), 0u) << header;
  int rows = 0;
  while (std::getline(csv, row)) rows += !row.empty();
  EXPECT_EQ(rows, 2);
  std::stringstream md;
  md << std::ifstream(out / "summary.md").rdbuf();
  EXPECT_NE(md.str().find("| bo |"), std::string::npos) << md.str();
  EXPECT_NE(md.str().find("| random |"), std::string::npos) << md.str();

  // success_rate.png: a real PNG of the configured size.
  const report::testing::PngHeader png = report::testing::read_png_header(out / "success_rate.png");
  EXPECT_TRUE(png.valid);
  EXPECT_EQ(png.width, 1100u);
  EXPECT_EQ(png.height, 650u);
  for (const char* figure : {"runtime_ecdf", "failed_trials"}) {  // the other figures, listed in summary.json
    EXPECT_TRUE(report::testing::read_png_header(out / (std::string(figure) + ".png")).valid) << figure;
    EXPECT_EQ(summary.at("files").at(std::string(figure) + "_figure"), std::string(figure) + ".png");
  }
  EXPECT_FALSE(fs::exists(out / ".workers"));
}

TEST(SampleEfficiency, HeldOutRunsShareNoOptimiserSeedWithTheTuningRuns) {
  // Otherwise a held-out run would replay the tuning run's design points on a new instance,
  // and the check would test the instances, not the preset's rules.
  std::set<std::uint64_t> tuning;
  for (int i = 0; i < 1000; ++i) tuning.insert(run_seed(1, false, i));
  EXPECT_EQ(tuning.size(), 1000u);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(tuning.count(run_seed(1, true, i)), 0u) << i;
  EXPECT_EQ(run_seed(1, false, 4), 5u);  // the tuning range keeps seed + instance
}

TEST(SampleEfficiency, RejectsBadOptions) {
  SampleEfficiencyOptions options;
  options.out_dir = temp_dir("bad").string();
  options.optimizers = {"bo", "bo"};
  expect_error_mentioning([&] { run_sample_efficiency(options); }, {"--optimizers", "'bo'", "twice"});
  options.optimizers = {"gradient-descent"};
  expect_error_mentioning([&] { run_sample_efficiency(options); }, {"--optimizers", "'gradient-descent'"});
  options.optimizers = {"bo"};
  options.jobs = 0;
  expect_error_mentioning([&] { run_sample_efficiency(options); }, {"--jobs", "0"});
  // The BO overrides are JSON text of one object, refused before anything is written.
  options.jobs = 1;
  options.bo_overrides = "{failures: none}";
  expect_error_mentioning([&] { run_sample_efficiency(options); }, {"--bo-overrides is not JSON", "{failures: none}"});
  options.bo_overrides = "[1, 2]";
  expect_error_mentioning([&] { run_sample_efficiency(options); }, {"--bo-overrides must be a JSON object", "[1,2]"});
  EXPECT_FALSE(fs::exists(options.out_dir));
  options.bo_overrides = R"({"failures": "sometimes"})";
  expect_error_mentioning([&] { run_sample_efficiency(options); }, {"--bo-overrides: ", "failures 'sometimes'"});
  options.bo_overrides.clear();
  // The paper's grid cannot hold 12 variables: refused before any instance is checked.
  options.jobs = 1;
  options.family = Family::course;
  options.optimizers = {"bo", "bo-paper"};
  expect_error_mentioning([&] { run_sample_efficiency(options); },
                          {"--optimizers", "'bo-paper'", "obstacle_course.yaml", "1.6e+10 points", "--preset default"});
  EXPECT_FALSE(fs::exists(fs::path(options.out_dir) / "instances.jsonl"));
  options.optimizers = {"bo"};
  options.check_levels = 3;
  expect_error_mentioning([&] { run_sample_efficiency(options); }, {"--check-levels 3", "course", "witness"});
}

TEST(InstanceCheck, CourseWitnessSucceedsWhereTheNominalTrialIsBlocked) {
  // Physics: the hand moving straight up is stopped under the low plate, and the family's
  // weave (out, up, in, up) reaches the goal past both plates.
  const scenario::Scenario base = scenario::load_scenario(default_family_scenario(Family::course));
  const ProblemInstance instance = generate_instances(Family::course, base, 1, 1).front();
  const InstanceCheck check = check_instance(instance, 0);
  EXPECT_FALSE(check.nominal_success);
  EXPECT_GT(check.nominal_goal_error, 0.15);
  ASSERT_TRUE(check.valid) << check.reason;
  EXPECT_EQ(check.trials, 2);
  EXPECT_EQ(*check.success_omega, instance.witnesses.front());
  // And the success is real: the same omega run again reaches the goal within its tolerance.
  const scenario::TrialRunner runner(instance.scenario);
  const scenario::TrialOutcome outcome = runner.run(instance.witnesses.front());
  EXPECT_TRUE(outcome.success);
  EXPECT_LE(outcome.goal_error, instance.scenario.termination.goal_tolerance);
}

// Experience in the sweep (experience_runs.hpp): the tuning range's runs fill a store from two
// worker processes at once, then every held-out run also runs warm from it as bo+experience, on
// the same seeds, with the same statistics; a store of another scenario is refused first.
TEST(SampleEfficiency, TheTuningRangeFillsAStoreAndTheHeldOutRangeRunsColdAndWarmFromIt) {
  const fs::path out = temp_dir("experience");
  const std::string store = (out / "obstacle.sqlite").string();
  fs::create_directories(out);
  SampleEfficiencyOptions tuning;
  tuning.family = Family::obstacle;
  tuning.instances = 3;
  tuning.budget = 8;
  tuning.optimizers = {"bo"};
  tuning.jobs = 2;
  tuning.check_levels = 2;
  tuning.out_dir = (out / "tuning").string();
  tuning.learn_into = store;
  const record::BenchmarkSummary built = run_sample_efficiency(tuning);
  const std::vector<nlohmann::json> tuning_runs = read_json_lines(out / "tuning" / "runs.jsonl");
  std::size_t trials = 0;
  for (const nlohmann::json& r : tuning_runs) trials += r["trials"].size();
  const scenario::TrialRunner base(scenario::load_scenario(default_family_scenario(Family::obstacle)));
  EXPECT_EQ(experience::ExperienceStore::open(store, optim::store_identity(base), experience::OpenMode::read_only).trial_count(), trials);

  SampleEfficiencyOptions held = tuning;
  held.held_out = true;
  held.learn_into.clear();
  held.warm_from = store;
  held.out_dir = (out / "held").string();
  const record::BenchmarkSummary summary = run_sample_efficiency(held);
  ASSERT_EQ(summary.optimizers, (std::vector<std::string>{"bo", "bo+experience"}));
  const std::vector<nlohmann::json> runs = read_json_lines(out / "held" / "runs.jsonl");
  ASSERT_EQ(runs.size(), static_cast<std::size_t>(2 * summary.instances_valid));
  for (std::size_t k = 0; k + 1 < runs.size(); k += 2) {
    EXPECT_EQ(runs[k]["seed"], runs[k + 1]["seed"]) << "cold and warm on the same run";
    EXPECT_EQ(runs[k + 1]["optimizer"], "bo+experience");
    EXPECT_EQ(runs[k]["trials"][0]["omega"], runs[k + 1]["trials"][0]["omega"]) << "both begin with the nominal trial";
  }
  (void)built;

  SampleEfficiencyOptions foreign = held;
  foreign.family = Family::push;
  foreign.out_dir = (out / "push").string();
  EXPECT_THROW(run_sample_efficiency(foreign), experience::StoreRefused);
}

}  // namespace
}  // namespace wbtune::evaluation
