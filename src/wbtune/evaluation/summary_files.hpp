#pragma once
// The sample-efficiency summary as a table (CSV and Markdown) and as a figure (success rate
// vs trials per optimiser, drawn by gnuplot). The tables end with the intervals, aRT and the
// failed trials per run (benchmark_statistics.hpp): CSV columns after the earlier ones (an
// empty field: beyond the budget), Markdown columns of the first table and a second table of
// failed trials. Write failures throw wbtune::Error naming the file.
#include "wbtune/evaluation/run_statistics.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wbtune::evaluation {

struct SummaryTitle {
  std::string family;
  int instances = 0;  // valid ones, that the optimisers ran on
  int dropped = 0;    // generated but dropped by the instance check
  int budget = 0;
};

void write_summary_csv(const std::filesystem::path& file, const std::vector<OptimizerStatistics>& stats);
// comparisons (optimizer_comparison.hpp): one sentence each after the tables.
void write_summary_markdown(const std::filesystem::path& file, const SummaryTitle& title,
                            const std::vector<OptimizerStatistics>& stats,
                            const std::vector<record::OptimizerComparison>& comparisons = {});
// Writes success_rate.dat, success_rate.gp and success_rate.png into dir; throws wbtune::Error
// when gnuplot is missing or fails.
void write_success_rate_figure(const std::filesystem::path& dir, const SummaryTitle& title,
                               const std::vector<OptimizerStatistics>& stats, const std::string& gnuplot);

}  // namespace wbtune::evaluation
