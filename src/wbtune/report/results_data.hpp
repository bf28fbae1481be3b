#pragma once
// In-memory form of an optimisation results directory: summary.json, trials.jsonl and
// surrogate.json are read into their records (record/: one type per file, the one the
// optimisation writes), used here under report/'s names; the camera view is report/'s own.
#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/surrogate_record.hpp"
#include "wbtune/record/trial_record.hpp"

#include <array>
#include <string>
#include <vector>

namespace wbtune::report {

// summary.json (record/run_summary.hpp).
using record::CameraSettings;
using record::ParallelRun;
using record::TrialOutcome;
using Summary = record::RunSummary;

// Where the snapshot camera looks from: the scenario's camera keys over the default view.
struct CameraView {
  std::array<double, 3> lookat{0.0, 0.0, 0.8};
  double distance = 2.0;
  double azimuth = 150.0;   // degrees
  double elevation = -15.0; // degrees
};

// One trials.jsonl line: the one record type of the writer and every reader (record/).
using record::TrialCost;
using record::TrialRecord;

// trials.jsonl read back, every trial of a run (scenario::TrialLog is another thing: the writer
// of one trial's CSV logs).
struct TrialHistory {
  std::vector<TrialRecord> trials;
  std::vector<std::string> warnings;  // e.g. a half-written last line that was skipped
};

// surrogate.json (record/surrogate_record.hpp).
using SurrogateGrid = record::SurrogateRecord;

}  // namespace wbtune::report
