// The pairwise comparison of two optimisers (evaluation/optimizer_comparison.hpp) against
// hand-computed values: the aRT ratio of paired runs, the exact sign test, a reproducible paired
// bootstrap that is exact on a degenerate set, the kinds of ratio without successes, the pairing
// of runs by instance, and summary.json's round trip of the comparisons.
#include "../common/expect_error.hpp"
#include "wbtune/evaluation/optimizer_comparison.hpp"
#include "wbtune/record/benchmark_summary.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace wbtune::evaluation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(OptimizerComparison, SignTestIsTheExactBinomialTail) {
  EXPECT_DOUBLE_EQ(sign_test_p(0, 0), 1.0);
  EXPECT_NEAR(sign_test_p(5, 0), 2.0 / 32.0, 1e-12);             // 2 * (1/2)^5
  EXPECT_NEAR(sign_test_p(1, 6), 2.0 * (1 + 7) / 128.0, 1e-12);  // 2 * P(X <= 1 | n = 7)
  EXPECT_NEAR(sign_test_p(3, 1), 2.0 * (1 + 4) / 16.0, 1e-12);
  EXPECT_DOUBLE_EQ(sign_test_p(3, 3), 1.0);                      // capped at 1
  EXPECT_NEAR(sign_test_p(0, 200), 2.0 * std::pow(0.5, 200), 1e-70);
}

TEST(OptimizerComparison, RatioOfAverageRunningTimesAndPairCounts) {
  // Budget 10. aRT(a) = (2 + 3 + 10 + 4) / 3, aRT(b) = (5 + 5 + 10 + 10) / 3 = 10.
  const PairedRuns runs{{2, 3, kInf, 4}, {5, 5, 10, kInf}};
  const record::OptimizerComparison c = compare_optimizers("a", "b", runs, 10, 2000, 7);
  ASSERT_EQ(c.art_ratio_kind, "finite");
  EXPECT_NEAR(*c.art_ratio, 19.0 / 30.0, 1e-15);
  EXPECT_EQ(c.pairs, 4);
  EXPECT_EQ(c.a_fewer, 3);
  EXPECT_EQ(c.b_fewer, 1);
  EXPECT_EQ(c.ties, 0);
  EXPECT_NEAR(c.sign_test_p, 0.625, 1e-12);
  ASSERT_TRUE(c.art_ratio_interval.low);
  EXPECT_LE(*c.art_ratio_interval.low, *c.art_ratio);
  EXPECT_TRUE(!c.art_ratio_interval.high || *c.art_ratio_interval.high >= *c.art_ratio);
  // The same seed, the same interval; another seed, another one.
  const record::OptimizerComparison again = compare_optimizers("a", "b", runs, 10, 2000, 7);
  EXPECT_EQ(again.art_ratio_interval.low, c.art_ratio_interval.low);
  EXPECT_EQ(again.art_ratio_interval.high, c.art_ratio_interval.high);
  EXPECT_EQ(again.undefined_resamples, c.undefined_resamples);
  EXPECT_NE(comparison_sentence(c).find("a needs 0.633× the trials of b ["), std::string::npos) << comparison_sentence(c);
}

TEST(OptimizerComparison, DegenerateRunsGiveTheExactRatio) {
  const record::OptimizerComparison c = compare_optimizers("a", "b", {{2, 2, 2}, {4, 4, 4}}, 5, 500, 3);
  EXPECT_DOUBLE_EQ(*c.art_ratio, 0.5);
  EXPECT_DOUBLE_EQ(*c.art_ratio_interval.low, 0.5);
  EXPECT_DOUBLE_EQ(*c.art_ratio_interval.high, 0.5);
  EXPECT_EQ(c.undefined_resamples, 0);
  EXPECT_EQ(c.a_fewer, 3);
}

TEST(OptimizerComparison, KindsWithoutSuccesses) {
  const record::OptimizerComparison only_b = compare_optimizers("a", "b", {{kInf, kInf}, {3, kInf}}, 5, 200, 1);
  EXPECT_EQ(only_b.art_ratio_kind, "infinite");
  EXPECT_FALSE(only_b.art_ratio);
  EXPECT_NE(comparison_sentence(only_b).find("b succeeded where a never did"), std::string::npos);
  const record::OptimizerComparison only_a = compare_optimizers("a", "b", {{3, kInf}, {kInf, kInf}}, 5, 200, 1);
  EXPECT_EQ(only_a.art_ratio_kind, "finite");
  EXPECT_DOUBLE_EQ(*only_a.art_ratio, 0.0);
  const record::OptimizerComparison neither = compare_optimizers("a", "b", {{kInf}, {kInf}}, 5, 200, 1);
  EXPECT_EQ(neither.art_ratio_kind, "undefined");
  EXPECT_EQ(neither.undefined_resamples, 200);
  EXPECT_EQ(neither.ties, 1);
  EXPECT_DOUBLE_EQ(neither.sign_test_p, 1.0);
  expect_error_mentioning([] { compare_optimizers("a", "b", {{1}, {1, 2}}, 5, 10, 1); }, {"1 runs of a", "2 of b"});
  expect_error_mentioning([] { compare_optimizers("a", "b", {}, 5, 10, 1); }, {"no paired runs"});
  expect_error_mentioning([] { compare_optimizers("a", "b", {{9}, {1}}, 5, 10, 1); }, {"outside 1..5"});
}

BenchmarkRun run_on(int instance, std::optional<int> trials, std::string error = "") {
  BenchmarkRun run;
  run.instance = instance;
  run.trials_to_success = trials;
  run.error = std::move(error);
  return run;
}

TEST(OptimizerComparison, PairsRunsByInstanceLeavingOutErrorsAndUnmatched) {
  const std::vector<BenchmarkRun> a{run_on(2, 4), run_on(0, 1), run_on(1, std::nullopt), run_on(3, 2, "crashed")};
  const std::vector<BenchmarkRun> b{run_on(0, 3), run_on(1, 5), run_on(3, 1), run_on(4, 1)};
  const PairedRuns pairs = paired_runs(a, b);
  EXPECT_EQ(pairs.a, (std::vector<double>{1, kInf}));
  EXPECT_EQ(pairs.b, (std::vector<double>{3, 5}));
}

TEST(OptimizerComparison, SummaryJsonReadsBackTheComparisons) {
  record::BenchmarkSummary s;
  s.family = "obstacle";
  s.comparisons.push_back(compare_optimizers("bo-paper", "random", {{2, 3, kInf, 4}, {5, 5, 10, kInf}}, 10, 300, 11));
  s.comparisons.push_back(compare_optimizers("bo-paper", "cmaes", {{kInf}, {2}}, 10, 300, 12));
  const record::BenchmarkSummary back = record::benchmark_summary_from_json(record::to_json(s), "summary.json");
  ASSERT_EQ(back.comparisons.size(), 2u);
  EXPECT_EQ(record::to_json(back).dump(), record::to_json(s).dump());
  EXPECT_EQ(back.comparisons[1].art_ratio_kind, "infinite");
  nlohmann::json bad = record::to_json(s);
  bad["comparisons"][0]["art_ratio_kind"] = "huge";
  expect_error_mentioning([&] { record::benchmark_summary_from_json(bad, "summary.json"); },
                          {"summary.json", "comparisons[0].art_ratio_kind", "huge"});
  bad.erase("comparisons");
  expect_error_mentioning([&] { record::benchmark_summary_from_json(bad, "summary.json"); }, {"comparisons"});
}

}  // namespace
}  // namespace wbtune::evaluation
