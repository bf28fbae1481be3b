#pragma once
// What a run writes besides the trials' CSV logs, shared by optimize_task and rollout_task:
// trials.jsonl (one record per finished trial, appended and flushed), the console line of a
// trial, the scenario's part of summary.json, and the surrogate of surrogate.json
// (record/run_summary.hpp, record/surrogate_record.hpp); also which trial is the best observed
// and which files a run reads (a results folder must not be placed where they live).
#include "wbtune/io/line_log.hpp"
#include "wbtune/optimizers/optimizer.hpp"
#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/surrogate_record.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <Eigen/Core>

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::optim {

// Appends one line per trial and flushes it, so a killed run loses at most the trial under way.
// Opened for a resumed run, it first rewrites the lines that were read back intact.
class TrialRecordLog {
 public:
  // Opens DIR/trials.jsonl anew, first writing `kept_lines` (a resumed run's intact lines).
  explicit TrialRecordLog(const std::string& dir, const std::vector<std::string>& kept_lines = {});
  // Throws Error naming the file and the system's reason when the line cannot be written.
  void append(const record::TrialRecord& trial);
  void close() { out_.close(); }

 private:
  io::LineLog out_;
};

// The console line of a finished trial (nothing when `out` is null).
void print_progress(std::ostream* out, const record::TrialRecord& t, const std::vector<std::string>& names);

// The optimiser's surrogate on a 61 x 61 grid over two omega components through `optimum`
// (surrogate.json); nullopt for a one-component omega or an optimiser without a surrogate.
std::optional<record::SurrogateRecord> surrogate_record(const optimizers::Optimizer& optimizer, const scenario::TrialRunner& runner,
                                                        const std::vector<record::TrialRecord>& trials, const Eigen::VectorXd& optimum);

// What every summary records of the scenario.
record::RunSummary base_summary(const scenario::TrialRunner& runner);

// The files a run reads.
std::vector<std::string> input_files(const scenario::Scenario& s);

// The best trial observed: a success before a failure, then the lower objective, then the earlier.
const record::TrialRecord& best_observed(const std::vector<record::TrialRecord>& trials);

}  // namespace wbtune::optim
