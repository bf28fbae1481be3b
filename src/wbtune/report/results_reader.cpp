#include "wbtune/report/results_reader.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/surrogate_record.hpp"
#include "wbtune/record/trial_record.hpp"

#include <cstdio>
#include <string>
#include <system_error>

namespace wbtune::report {
namespace fs = std::filesystem;

namespace {

std::string trial_file_stem(int trial) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "trial_%04d", trial);
  return buffer;
}

}  // namespace

fs::path trial_csv_path(const fs::path& dir, int trial) { return dir / (trial_file_stem(trial) + ".csv"); }
fs::path trial_qpos_csv_path(const fs::path& dir, int trial) { return dir / (trial_file_stem(trial) + "_qpos.csv"); }

Summary read_summary(const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) throw Error("no summary.json in results directory " + dir.string());
  return record::read_run_summary(file);
}

TrialHistory read_trials(const fs::path& dir) {
  TrialHistory log;
  const fs::path file = dir / "trials.jsonl";
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    log.warnings.push_back("no trials.jsonl in " + dir.string() + ": trials table and cost figure omitted");
    return log;
  }
  record::TrialLogFile read = record::read_trial_log(file);
  log.trials = std::move(read.records);
  if (read.dropped) log.warnings.push_back(*read.dropped);
  return log;
}

std::optional<SurrogateGrid> read_surrogate(const fs::path& dir) {
  const fs::path file = dir / "surrogate.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  return record::read_surrogate_record(file);
}

}  // namespace wbtune::report
