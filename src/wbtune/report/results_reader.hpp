#pragma once
// Reads the files of a results directory into results_data.hpp structures, each through its
// record's reader (record/: the same reader --resume uses). A file that exists but is
// malformed throws wbtune::Error naming file, line and field.
#include "wbtune/report/results_data.hpp"

#include <filesystem>
#include <optional>

namespace wbtune::report {

// DIR/summary.json (required; record::read_run_summary).
Summary read_summary(const std::filesystem::path& dir);

// DIR/trials.jsonl, read by record::read_trial_log (the reader --resume uses too); empty log
// with a warning when the file is absent. A last line that does not parse (a run killed while
// writing) is skipped with a warning; any other bad line throws, naming file, line and field.
TrialHistory read_trials(const std::filesystem::path& dir);

// DIR/surrogate.json (record::read_surrogate_record), or nullopt when absent.
std::optional<SurrogateGrid> read_surrogate(const std::filesystem::path& dir);

// Path of DIR/trial_NNNN.csv and DIR/trial_NNNN_qpos.csv.
std::filesystem::path trial_csv_path(const std::filesystem::path& dir, int trial);
std::filesystem::path trial_qpos_csv_path(const std::filesystem::path& dir, int trial);

}  // namespace wbtune::report
