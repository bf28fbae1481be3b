#pragma once
// The end of a sample-efficiency sweep: the statistics of every optimiser over its runs
// (run_statistics.hpp), written as summary.csv, summary.md and the success-rate figure
// (summary_files.hpp), the runtime-ECDF and failed-trials figures (summary_figures.hpp), and
// the summary.json record (record/benchmark_summary.hpp) built with what was run and the rules
// of the benchmark in words. A figure that cannot be drawn (no gnuplot) is not fatal: the
// summary says why instead. Other write failures throw wbtune::Error naming the file.
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/evaluation/sweep_setup.hpp"
#include "wbtune/record/benchmark_summary.hpp"

#include <map>
#include <string>
#include <vector>

namespace wbtune::evaluation {

// The rules summary.json states, by name: trials, median, stop, batch, check, seeds,
// instance_range, best_cost, average_running_time, intervals, failed_trials, runtime_ecdf.
// levels: the grid levels of the checks (0: witnesses).
std::map<std::string, std::string> summary_rules(const SampleEfficiencyOptions& options, int levels);

// Writes summary.csv, summary.md and the figures into options.out_dir and returns the summary
// (wall_s 0: the caller sets it and writes summary.json). runs: by optimiser; valid: the
// instances the optimisers ran on.
record::BenchmarkSummary write_summaries(const Sweep& sweep, const SampleEfficiencyOptions& options, int valid,
                                         const std::vector<record::DroppedInstance>& dropped,
                                         const std::map<std::string, std::vector<BenchmarkRun>>& runs);

}  // namespace wbtune::evaluation
