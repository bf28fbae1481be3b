// Experience from the command line (docs/experience.md): a second optimize run from the store
// of a first succeeds at its first trial on another instance given by --context, recommend
// prints an omega that succeeds when rolled out there, and bench experience prints its figures
// as one JSON object on its last line.
#include "wbtune_process.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace wbtune::cli::testing {
namespace {

const std::string kObstacle = std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml";

std::vector<nlohmann::json> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

TEST(ExperienceCli, OptimizeRecommendAndRolloutThroughOneStore) {
  const auto dir = fresh_dir("experience_cli");
  const std::string store = (dir / "obstacle.sqlite").string();
  const Finished first = run_wbtune({"optimize", kObstacle, "--out", (dir / "first").string(), "--experience", store, "--no-report", "--no-movie"}, dir);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("nothing to learn from yet: cold start"), std::string::npos) << first.out;

  const std::vector<std::string> context{"--context", "plate_height_m=0.13", "--context", "plate_time_s=0.95"};
  std::vector<std::string> recommend{"recommend", kObstacle, "--experience", store, "--json"};
  recommend.insert(recommend.end(), context.begin(), context.end());
  const Finished advice = run_wbtune(recommend, dir);
  ASSERT_EQ(advice.exit_code, 0) << advice.err;
  const nlohmann::json answer = nlohmann::json::parse(advice.out);
  EXPECT_EQ(answer["context"]["plate_height_m"], 0.13);
  ASSERT_EQ(answer["omega"].size(), 2u);
  std::ostringstream omega;
  omega.precision(17);
  omega << answer["omega"][0].get<double>() << "," << answer["omega"][1].get<double>();

  std::vector<std::string> rollout{"rollout", kObstacle, "--omega", omega.str(), "--out", (dir / "tried").string()};
  rollout.insert(rollout.end(), context.begin(), context.end());
  const Finished tried = run_wbtune(rollout, dir);
  ASSERT_EQ(tried.exit_code, 0) << tried.err;
  EXPECT_TRUE(lines_of(dir / "tried" / "trials.jsonl").at(0)["success"].get<bool>()) << "the recommendation, rolled out in its context";

  std::vector<std::string> warm{"optimize", kObstacle, "--out", (dir / "warm").string(), "--experience", store, "--no-report", "--no-movie"};
  warm.insert(warm.end(), context.begin(), context.end());
  const Finished second = run_wbtune(warm, dir);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const std::vector<nlohmann::json> trials = lines_of(dir / "warm" / "trials.jsonl");
  ASSERT_GE(trials.size(), 2u);
  EXPECT_FALSE(trials[0]["success"].get<bool>());
  EXPECT_TRUE(trials[1]["success"].get<bool>());
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir / "warm" / "summary.json"));
  EXPECT_EQ(summary["experience"]["trials_learned_from"].get<int>(), static_cast<int>(lines_of(dir / "first" / "trials.jsonl").size()));
  EXPECT_EQ(summary["context"]["plate_time_s"], 0.95);
}

TEST(ExperienceCli, BenchExperiencePrintsItsFiguresAsJson) {
  const auto dir = fresh_dir("bench_experience");
  const Finished bench = run_wbtune({"bench", "experience", "--family", "obstacle", "--instances", "2", "--held-out", "2", "--budget", "6",
                                     "--out", (dir / "out").string(), "--json"},
                                    dir);
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  const std::string last = bench.out.substr(bench.out.rfind('{'));
  const nlohmann::json figures = nlohmann::json::parse(last);
  for (const char* key : {"cold_median_trials", "warm_median_trials", "recommended_success_rate", "one_end_warm_median_trials",
                          "iteration_ms_300_trials", "experience_trials"})
    EXPECT_TRUE(figures.contains(key)) << key;
  EXPECT_GT(figures["experience_trials"].get<int>(), 2) << "both tuning runs' trials, nominal ones included";
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "experience.sqlite"));
}

}  // namespace
}  // namespace wbtune::cli::testing
