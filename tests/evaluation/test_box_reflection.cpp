// Box reflections and repeat seeds of the sample-efficiency benchmark (--reflect, --repeats):
// a reflection maps the box onto itself and undoes itself; each axis is flipped with
// probability 1/2 from the run seed; a reflected run shows the optimiser the mirrored box while
// the trials keep the omega that ran; a reflection that flips nothing is the unreflected run;
// the seeds of repeats are distinct across instances, repeats and ranges; and a tiny sweep with
// --repeats 2 --reflect gives every optimiser on one (instance, repeat) the same reflection.
#include "../common/json_lines.hpp"
#include "../common/expect_error.hpp"
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/evaluation/box_reflection.hpp"
#include "wbtune/evaluation/sample_efficiency.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace wbtune::evaluation {
namespace {

namespace fs = std::filesystem;

ProblemInstance obstacle_instance() {
  const scenario::Scenario base = scenario::load_scenario(default_family_scenario(Family::obstacle));
  return generate_instances(Family::obstacle, base, 1, 1).front();
}

// The first seed from `from` whose drawn reflection of `variables` axes is (or is not) empty.
std::uint64_t seed_drawing(bool nothing, int variables, std::uint64_t from = 1) {
  for (std::uint64_t s = from;; ++s)
    if (draw_reflected_axes(s, variables).empty() == nothing) return s;
}

std::vector<double> as_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

TEST(BoxReflection, MapsTheBoxOntoItselfAndUndoesItself) {
  const Eigen::Vector3d lower(-1.0, 0.1, 2.0), upper(3.0, 0.7, 1e6);
  const std::vector<int> all{0, 1, 2};
  // By hand: -1 + 3 - 0 = 2; 0.1 + 0.7 - 0.3 = 0.5; the bounds swap exactly.
  const Eigen::VectorXd y = reflect(Eigen::Vector3d(0.0, 0.3, 2.0), all, lower, upper);
  EXPECT_EQ(y(0), 2.0);
  EXPECT_NEAR(y(1), 0.5, 1e-15);
  EXPECT_EQ(y(2), 1e6);
  EXPECT_EQ(reflect(upper, all, lower, upper), Eigen::VectorXd(lower));
  EXPECT_EQ(reflect(lower, all, lower, upper), Eigen::VectorXd(upper));
  for (int k = 0; k <= 1000; ++k) {
    const double t = k / 1000.0;
    const Eigen::VectorXd x = lower + t * (upper - lower);
    const Eigen::VectorXd r = reflect(x, all, lower, upper);
    const Eigen::VectorXd back = reflect(r, all, lower, upper);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(r(i), lower(i));
      EXPECT_LE(r(i), upper(i));
      EXPECT_NEAR(r(i), lower(i) + upper(i) - x(i), 1e-12 * (upper(i) - lower(i)));
      EXPECT_NEAR(back(i), x(i), 1e-12 * (upper(i) - lower(i))) << "axis " << i << " at t " << t;
    }
  }
  // Axes not flipped keep their value bit for bit.
  const Eigen::Vector3d x(0.123456789, 0.3, 5.5);
  const Eigen::VectorXd only_middle = reflect(x, {1}, lower, upper);
  EXPECT_EQ(only_middle(0), x(0));
  EXPECT_EQ(only_middle(2), x(2));
  EXPECT_EQ(reflect(x, {}, lower, upper), Eigen::VectorXd(x));
  expect_error_mentioning([&] { reflect(x, {3}, lower, upper); }, {"axis 3", "3 variables"});
}

TEST(BoxReflection, FlipsEachAxisWithProbabilityOneHalfFromTheRunSeed) {
  constexpr int kVariables = 6, kSeeds = 4000;
  std::vector<int> flips(kVariables, 0);
  std::set<std::vector<int>> patterns;
  for (std::uint64_t s = 0; s < kSeeds; ++s) {
    const std::vector<int> axes = draw_reflected_axes(s, kVariables);
    EXPECT_EQ(axes, draw_reflected_axes(s, kVariables));
    for (std::size_t k = 0; k < axes.size(); ++k) {
      ASSERT_TRUE(axes[k] >= 0 && axes[k] < kVariables);
      if (k) {
        ASSERT_LT(axes[k - 1], axes[k]);
      }
      ++flips[static_cast<std::size_t>(axes[k])];
    }
    patterns.insert(axes);
  }
  for (int i = 0; i < kVariables; ++i) EXPECT_NEAR(flips[static_cast<std::size_t>(i)] / double(kSeeds), 0.5, 0.04) << "axis " << i;
  EXPECT_EQ(patterns.size(), 64u);  // every one of the 2^6 reflections is drawn
}

TEST(RepeatSeeds, AreDistinctAcrossInstancesRepeatsAndRanges) {
  std::set<std::uint64_t> seen;
  int count = 0;
  for (std::uint64_t seed : {1u, 2u, 1000u})
    for (bool held_out : {false, true})
      for (int instance = 0; instance < 12; ++instance)
        for (int repeat = 0; repeat < 8; ++repeat) {
          const std::uint64_t s = run_seed(seed, held_out, instance, repeat);
          ++count;
          // Repeat 0 is the seed the benchmark always gave; the range is in the top bit.
          if (repeat == 0) {
            EXPECT_EQ(s, instance_stream_seed(seed, held_out) + static_cast<std::uint64_t>(instance));
          }
          EXPECT_EQ(s >> 63, held_out ? 1u : 0u) << seed << " " << instance << " " << repeat;
          EXPECT_EQ(s, run_seed(seed, held_out, instance, repeat));
          seen.insert(s);
        }
  // Only repeat 0's seed 1 + instance k + 1 and seed 2 + instance k coincide, in each range
  // (the seeds as they always were); no other two of the 576 runs share a seed.
  EXPECT_EQ(count, 576);
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(count - 2 * 11)) << "repeat seeds collide";
}

TEST(ReflectedRun, RandomSearchSeesTheMirroredBoxWhileTheTrialsKeepTheOmegaThatRan) {
  // Random search draws its points whatever it observes, so the reflected run's trial omegas
  // are the unreflected run's points mirrored, and the nominal trial is the nominal omega.
  const ProblemInstance instance = obstacle_instance();
  const scenario::TrialRunner runner(instance.scenario);
  const int n = static_cast<int>(runner.bounds().lower.size());
  const std::uint64_t seed = seed_drawing(false, n);
  const std::vector<int> axes = draw_reflected_axes(seed, n);
  const BenchmarkRun plain = run_benchmark(instance, "random", 2, seed, /*full_budget=*/true);
  const BenchmarkRun mirrored = run_benchmark(instance, "random", 2, seed, true, 1, /*reflect=*/true);
  EXPECT_FALSE(plain.reflected_axes.has_value());
  ASSERT_TRUE(mirrored.reflected_axes.has_value());
  EXPECT_EQ(*mirrored.reflected_axes, axes);
  ASSERT_EQ(mirrored.trials.size(), plain.trials.size());
  EXPECT_EQ(mirrored.trials[0].omega, as_std(runner.default_omega()));
  EXPECT_EQ(mirrored.trials[0].cost.objective, plain.trials[0].cost.objective);
  for (std::size_t k = 1; k < plain.trials.size(); ++k) {
    const Eigen::Map<const Eigen::VectorXd> x(plain.trials[k].omega.data(), n);
    EXPECT_EQ(mirrored.trials[k].omega, as_std(reflect(x, axes, runner.bounds().lower, runner.bounds().upper))) << "trial " << k;
    EXPECT_NE(mirrored.trials[k].omega, plain.trials[k].omega) << "trial " << k;
  }
}

TEST(ReflectedRun, AReflectionThatFlipsNothingIsTheUnreflectedRun) {
  const ProblemInstance instance = obstacle_instance();
  const int n = static_cast<int>(scenario::TrialRunner(instance.scenario).bounds().lower.size());
  const std::uint64_t seed = seed_drawing(true, n);
  for (const std::string optimizer : {"bo", "cmaes"}) {
    BenchmarkRun reflected = run_benchmark(instance, optimizer, 2, seed, true, 1, /*reflect=*/true);
    const BenchmarkRun plain = run_benchmark(instance, optimizer, 2, seed, true);
    ASSERT_TRUE(reflected.reflected_axes.has_value());
    EXPECT_TRUE(reflected.reflected_axes->empty());
    reflected.reflected_axes.reset();
    reflected.wall_s = plain.wall_s;
    reflected.rollout_wall_s = plain.rollout_wall_s;
    nlohmann::json a = record::to_json(reflected), b = record::to_json(plain);
    for (nlohmann::json* j : {&a, &b})
      for (nlohmann::json& t : (*j)["trials"]) t.erase("rollout_wall_s");
    EXPECT_EQ(a, b) << optimizer;
  }
}

TEST(ReflectedSweep, EveryOptimiserOnOneRunGetsTheSameReflectionAndRunsComeInRunOrder) {
  const fs::path out = fs::temp_directory_path() / ("wbtune-reflection-tests-" + std::to_string(getpid())) / "sweep";
  fs::remove_all(out);
  SampleEfficiencyOptions options;
  options.family = Family::obstacle;
  options.instances = 1;
  options.budget = 1;
  options.repeats = 3;
  options.reflect = true;
  options.optimizers = {"random", "cmaes"};
  options.jobs = 2;
  options.seed = 3;
  options.check_levels = 2;
  options.out_dir = out.string();
  const record::BenchmarkSummary summary = run_sample_efficiency(options);
  const std::vector<nlohmann::json> runs = read_json_lines(out / "runs.jsonl");
  ASSERT_GT(summary.instances_valid, 0);
  ASSERT_EQ(runs.size(), static_cast<std::size_t>(summary.instances_valid * 3 * 2));
  const int n = static_cast<int>(scenario::TrialRunner(obstacle_instance().scenario).bounds().lower.size());
  bool flipped_some = false;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const nlohmann::json& r = runs[k];
    // CMA-ES refuses to observe a point other than the one it suggested: the optimiser is told
    // its own (reflected) point, not the omega that ran.
    ASSERT_FALSE(r.contains("error")) << r.dump();
    const int repeat = r.at("repeat").get<int>();
    EXPECT_EQ(repeat, static_cast<int>(k / 2) % 3);  // instance, then repeat, then optimiser
    EXPECT_EQ(r.at("optimizer"), options.optimizers[k % 2]);
    const std::uint64_t seed = run_seed(3, false, r.at("instance").get<int>(), repeat);
    EXPECT_EQ(r.at("seed").get<std::uint64_t>(), seed);
    const std::vector<int> axes = r.at("reflected_axes").get<std::vector<int>>();
    EXPECT_EQ(axes, draw_reflected_axes(seed, n));
    flipped_some = flipped_some || !axes.empty();
    if (k % 2) {
      EXPECT_EQ(r.at("reflected_axes"), runs[k - 1].at("reflected_axes")) << "run " << k;
    }
  }
  EXPECT_TRUE(flipped_some) << "no run of the test flips an axis: choose another seed";
  for (const record::OptimizerStatistics& s : summary.results) EXPECT_EQ(s.runs, summary.instances_valid * 3) << s.optimizer;
  fs::remove_all(out.parent_path());
}

}  // namespace
}  // namespace wbtune::evaluation
