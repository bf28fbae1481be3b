#pragma once
// The report of one results directory: figures (PNG) and report.html, written into it.
// Used by `wbtune report DIR` and at the end of an optimisation run.
#include "wbtune/report/report_options.hpp"

#include <filesystem>

namespace wbtune::report {

// Reads DIR/summary.json (required), trials.jsonl, trial_NNNN.csv, trial_NNNN_qpos.csv and
// surrogate.json (optional; a missing one becomes a warning and its figure is left out) and
// writes DIR/report.html, DIR/*.png and DIR/report_files/ (gnuplot scripts and data).
// Throws wbtune::Error on a missing or unwritable DIR, malformed files or a failing tool.
ReportResult write_report(const std::filesystem::path& dir, const ReportOptions& options = {});

}  // namespace wbtune::report
