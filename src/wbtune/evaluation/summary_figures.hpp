#pragma once
// The sample-efficiency figures beyond success_rate.png (summary_files.hpp), drawn by gnuplot
// from the optimisers' statistics (run_statistics.hpp); each leaves its data (.dat) and script
// (.gp) next to the PNG so it can be edited and re-run:
//   - runtime_ecdf.png: per optimiser, the fraction of runs that succeeded within k
//     optimisation trials (k = 0..budget) as a step line over its 95 % bootstrap band
//     (success_rate_after_low/high), a translucent band in the line's colour;
//   - failed_trials.png: per optimiser, the mean failed trials per run by kind (falls, QP
//     failures, other failures), stacked, before the first success and over the whole run.
// An optimiser without runs has no line, band or bars (its name still appears). Throws
// wbtune::Error for no optimiser, a write failure (naming the file), or gnuplot missing or failing.
#include "wbtune/evaluation/run_statistics.hpp"
#include "wbtune/evaluation/summary_files.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wbtune::evaluation {

// Writes runtime_ecdf.dat, runtime_ecdf.gp and runtime_ecdf.png into dir. runtime_ecdf.dat: a
// staircase, rows "x k" then "rate low high" per optimiser (the values after k trials), each k
// at x = k and again at x = k + 1 (the budget's at k + 0.5, so that its step shows), so that
// lines and bands step alike.
void write_runtime_ecdf_figure(const std::filesystem::path& dir, const SummaryTitle& title,
                               const std::vector<OptimizerStatistics>& stats, const std::string& gnuplot);

// Writes failed_trials.dat, failed_trials.gp and failed_trials.png into dir. failed_trials.dat:
// two rows per optimiser, "x optimiser phase falls qp_failures other_failures" with phase
// "before_first_success" or "over_run" and the means per run (0 without runs).
void write_failed_trials_figure(const std::filesystem::path& dir, const SummaryTitle& title,
                                const std::vector<OptimizerStatistics>& stats, const std::string& gnuplot);

}  // namespace wbtune::evaluation
