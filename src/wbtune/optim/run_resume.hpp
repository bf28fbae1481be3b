#pragma once
// Reading back a results folder for `optimize --resume`, and refusing what cannot be resumed:
// run.json must name the same scenario, optimiser, preset, seed, omega and --parallel width
// as the command, and the same bytes of every input file (hashed with FNV-1a); every logged
// record must be one this program could have written; a logged trial whose CSV logs are missing
// or cut short is run again by the caller (logs_complete). Every refusal is an Error naming the
// file, the field and both values.
#include "wbtune/record/run_info.hpp"
#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/scenario/scenario.hpp"

#include <iosfwd>
#include <map>
#include <optional>
#include <string>

namespace wbtune::optim {

// The files a run reads, by role, with their hashes (run.json's "inputs").
std::map<std::string, record::InputFile> input_hashes(const scenario::Scenario& s);

struct ResumeRequest {
  std::string out_dir;
  std::ostream* progress = nullptr;  // told of a dropped half-written line, of a finished run
};

// The run in out_dir: run.json must match `identity` (what this command would write as
// run.json, inputs included) and every logged record must be consistent with `s`; fills
// `finished` (at most max_trials + 2 records). Returns the summary of a run that had finished
// (nothing to resume; already_finished set), else nullopt.
std::optional<record::RunSummary> read_run_to_resume(const ResumeRequest& request, const scenario::Scenario& s,
                                                     const record::RunInfo& identity, int max_trials,
                                                     record::TrialLogFile& finished);

// A replayed trial's CSV logs (stem.csv, stem_qpos.csv) are whole: both end at the trial's last
// control step.
bool logs_complete(const std::string& stem, const record::TrialRecord& t, double control_period);

}  // namespace wbtune::optim
