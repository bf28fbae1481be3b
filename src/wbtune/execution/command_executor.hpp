#pragma once
// Trials run by a program outside wbtune (`optimize --trial-command`): for each trial, wbtune
// writes its reference (reference_files.hpp: STEM_reference.json and STEM_reference.csv), runs
// the command through /bin/sh with these placeholders replaced by shell-quoted values (and the
// same values in the environment as WBTUNE_REFERENCE, WBTUNE_REFERENCE_CSV, WBTUNE_LOG,
// WBTUNE_QPOS, WBTUNE_TRIAL, WBTUNE_TRIAL_ID, WBTUNE_SCENARIO):
//   {reference} {reference_csv}  the two reference files
//   {log}                        where the program writes the executed log (STEM_executed.csv;
//                                its form: scenario/executed_trial.hpp)
//   {qpos}                       where it may write the scene's qpos per control step
//                                (STEM_executed_qpos.csv, wbtune's qpos log form), for frames
//   {trial} {trial_id} {scenario}
// and reads the log back as every route does (external_executor.hpp): checked, scored exactly as
// wbtune's own rollout, kept. The program's stdout and stderr go to STEM_program.txt.
// A program that overruns the timeout is killed with what it started (program_run.hpp) and the
// trial fails ("timeout"); one that exits with a non-zero status or a signal, or writes no log,
// is a refused attempt, run again up to `attempts` times in all.
#include "wbtune/execution/external_executor.hpp"

#include <map>
#include <string>

namespace wbtune::execution {

struct CommandSettings {
  std::string command;
  double timeout_s = 600.0;  // per attempt
  int attempts = 3;          // runs of a trial whose log is refused, in all
};

class CommandExecutor : public ExternalExecutor {
 public:
  // Throws Error for an empty command, an unknown placeholder, a timeout <= 0 or attempts < 1.
  explicit CommandExecutor(CommandSettings settings);
  std::string route() const override { return "command"; }

 protected:
  TrialAnswer attempt(const TrialRequest& request, int attempt) const override;
  std::string log_name(const TrialRequest& request) const override { return request.files.log; }

 private:
  CommandSettings settings_;
};

// The command with its placeholders replaced (each value single-quoted for the shell).
std::string expand_command(const std::string& command, const std::map<std::string, std::string>& values);

}  // namespace wbtune::execution
