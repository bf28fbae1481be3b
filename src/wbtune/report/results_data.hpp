#pragma once
// In-memory form of an optimisation results directory (summary.json, trials.jsonl,
// surrogate.json). Field meanings follow the results-directory contract written by the
// optimisation command; a trials.jsonl line is record::TrialRecord.
#include "wbtune/record/trial_record.hpp"

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::report {

struct TrialOutcome {
  int trial = 0;
  bool success = false;
  double goal_error_m = 0.0;
  std::vector<double> omega;
};

struct CameraView {
  std::array<double, 3> lookat{0.0, 0.0, 0.8};
  double distance = 2.0;
  double azimuth = 150.0;   // degrees
  double elevation = -15.0; // degrees
};

// The camera keys a scenario gave (report.camera); the others come from the view that frames
// the robot (camera_view.hpp), so a scenario may give none, some or all of them.
struct CameraSettings {
  std::optional<std::array<double, 3>> lookat;
  std::optional<double> distance;
  std::optional<double> azimuth;
  std::optional<double> elevation;
  bool complete() const { return lookat && distance && azimuth && elevation; }
};

// How a run with --parallel N > 1 ran its trials (summary.json's "parallel").
struct ParallelRun {
  int width = 1;          // trials at a time
  std::string workers;    // "processes" or "mpi_ranks"
  int batches = 0;        // after the nominal trial's
  double overhead_fraction = 0.0;  // the workers' time beyond the rollouts, per rollout second
};

struct Summary {
  std::string scenario;
  std::string scenario_file;
  std::string scene_model;  // absolute, or relative to the results directory
  std::string robot_model, robot_description;  // what the controller knew (empty in older summaries)
  std::string preset;
  std::string optimizer;
  std::optional<int> seed;
  std::vector<std::string> omega_names;
  std::vector<std::string> omega_units;  // same length as omega_names ("" when absent)
  std::vector<double> lower, upper;      // empty when absent
  TrialOutcome nominal;
  TrialOutcome optimized;  // the best trial observed (a success first, then the lowest cost)
  // The optimiser's own recommendation (the paper's result, Algorithm 1 line 13), which may be
  // another trial than the best observed; none when the run was interrupted or the nominal
  // trial succeeded, and in summaries written before it was recorded (they are still read).
  std::optional<TrialOutcome> recommended;
  std::optional<int> trials;
  std::optional<int> trials_to_success;
  std::optional<bool> converged;
  std::optional<double> confidence;
  std::optional<ParallelRun> parallel;  // none for a run of one trial at a time
  std::optional<double> wall_s;
  std::optional<double> rollout_realtime_factor;
  std::vector<double> snapshot_times;
  CameraSettings camera;
  std::optional<std::array<double, 3>> goal;  // optional: the task's goal point in world coordinates
};

// One trials.jsonl line: the one record type of the writer and every reader (record/).
using record::TrialCost;
using record::TrialRecord;

struct TrialLog {
  std::vector<TrialRecord> trials;
  std::vector<std::string> warnings;  // e.g. a half-written last line that was skipped
};

struct SurrogateGrid {
  std::array<int, 2> dims{0, 1};
  std::array<std::string, 2> names;
  std::vector<double> x, y;
  std::vector<std::vector<double>> mean;  // mean[j][i] at (x[i], y[j])
  std::vector<std::vector<double>> std;   // empty when absent
  std::vector<std::vector<double>> samples;
  std::vector<double> costs;
  std::vector<double> optimum;
  std::map<int, double> slice_fixed;  // omega index -> value, for > 2-D omegas
};

}  // namespace wbtune::report
