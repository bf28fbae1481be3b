#pragma once
// What goes out to a program that runs a trial outside wbtune: the trial's reference as JSON and
// its sampled references as CSV, and the names of the files around one trial.
//
// STEM_reference.json  {"format": "wbtune-trial-reference", "version": 1, "trial": N, "trial_id": ID,
//                       "scenario": FILE, "omega": {"names", "units", "values"},
//                       "control_period": S, "time_limit": S,
//                       "termination": {"goal_task", "goal_tolerance", "fall_height", "fall_tilt", "floating_base"},
//                       "start": {"scene": MJCF, "qpos_names", "qpos", "mocap_pos": {BODY: [x, y, z]}},
//                       "tasks": [{"name", "frame", "offset", "axes", "origin", "goal", "optimised", "decides_goal",
//                                  "waypoints": {"times": [...], "points": [[x, y, z], ...]}}],
//                       "held_tasks": [{"name", "type"}],
//                       "reference_csv": FILE, "log": {"path", "qpos_path", "required_columns", "optional_columns"}}
//                      Waypoint points are relative to the task's origin (its point at the trial's
//                      initial state); origin, goal and the CSV are world coordinates.
// STEM_reference.csv   t, then for every task NAME_x, NAME_y, NAME_z, NAME_vx, NAME_vy, NAME_vz,
//                      NAME_ax, NAME_ay, NAME_az: the reference wbtune's own controller is given at
//                      each control time 0, T, 2T, ... up to the time limit; then mocap_BODY_x, _y, _z
//                      for every mocap body of the scene, where the disturbances put it then.
// Every number is written so that it reads back to the same double.
// The trial id names the trial and its omega (trial_NNNN-HASH): a log that names another is refused.
#include "wbtune/scenario/trial_reference.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <string>

namespace wbtune::execution {

struct TrialFiles {
  std::string reference_json, reference_csv;
  std::string log;             // where the program writes the executed log
  std::string qpos;            // where it may write the scene's qpos per control step (for the report's frames)
  std::string program_output;  // the program's stdout and stderr
};
TrialFiles trial_files(const std::string& stem);

std::string trial_id(int index, const Eigen::VectorXd& omega);

nlohmann::json reference_json(const scenario::TrialReference& reference, int index, const std::string& id,
                              const std::string& scenario_file, const TrialFiles& files);
std::string reference_csv_text(const scenario::TrialReference& reference);

// What a program needs first of a reference file: which scenario, which omega, which trial, and
// where its log goes. Throws Error naming the file and the field for a file that is not a
// wbtune trial reference (another format or version, a missing or mistyped field).
struct ReferenceHeader {
  int trial = 0;
  std::string trial_id, scenario, log, qpos;
  Eigen::VectorXd omega;
};
ReferenceHeader read_reference_header(const std::string& path);

}  // namespace wbtune::execution
