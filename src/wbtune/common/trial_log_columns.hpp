#pragma once
// The column names of a trial's two CSV logs, defined once for the writer (scenario/trial_log)
// and every reader (report/, the Python module). Kept below every module, so that report/ can
// read the logs without depending on scenario/.
//
//   trial_NNN.csv       t, ref_x, ref_y, ref_z, act_x, act_y, act_z, goal_err,
//                       tau_<actuated joint>..., err_<task>...    (one row per control step)
//   trial_NNN_qpos.csv  t, <scene qpos names>..., mocap_<body>_x, mocap_<body>_y, mocap_<body>_z...
//                       (qpos names: qpos_column below)
//
//   executed log        a trial another program ran, as it gives it back (execution/, its checks
//                       scenario/executed_trial.hpp): "# trial_id: ID" on a comment line, then
//                       t, act_x, act_y, act_z, [goal_act_x, goal_act_y, goal_act_z,]
//                       tau_<actuated joint>..., [fell,] [stopped,] [degraded,] [err_<task>...,] anything else
//                       (goal_act_*: the goal task's point, when it is not the scored task;
//                       fell, stopped, degraded: 0 or 1 per row). wbtune's own rollouts write it too
//                       (`wbtune play-trial`), every number with 17 significant digits.
//
// Readers look columns up by these names, never by position.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace wbtune::trial_log {

inline constexpr std::string_view kTime = "t";
inline constexpr std::array<std::string_view, 3> kReference{"ref_x", "ref_y", "ref_z"};
inline constexpr std::array<std::string_view, 3> kActual{"act_x", "act_y", "act_z"};
inline constexpr std::string_view kGoalError = "goal_err";
inline constexpr std::string_view kTorquePrefix = "tau_";      // + actuated joint name
inline constexpr std::string_view kTaskErrorPrefix = "err_";   // + task name (|error| of its rows)
inline constexpr std::string_view kMocapPrefix = "mocap_";     // + body + "_" + axis letter
inline constexpr std::array<std::string_view, 3> kGoalActual{"goal_act_x", "goal_act_y", "goal_act_z"};
inline constexpr std::string_view kFell = "fell";
inline constexpr std::string_view kStopped = "stopped";
inline constexpr std::string_view kDegraded = "degraded";
inline constexpr std::string_view kTrialIdComment = "# trial_id: ";

inline std::string torque_column(std::string_view joint) { return std::string(kTorquePrefix) + std::string(joint); }
inline std::string task_error_column(std::string_view task) { return std::string(kTaskErrorPrefix) + std::string(task); }
inline std::string mocap_column(std::string_view body, int axis) {
  return std::string(kMocapPrefix) + std::string(body) + "_" + "xyz"[axis];
}

// A mocap position column's body and axis (0..2), or nothing for any other column.
struct MocapColumn {
  std::string body;
  int axis = 0;
};
inline std::optional<MocapColumn> parse_mocap_column(std::string_view name) {
  if (!name.starts_with(kMocapPrefix) || name.size() < kMocapPrefix.size() + 3 || name[name.size() - 2] != '_') return {};
  const std::size_t axis = std::string_view("xyz").find(name.back());
  if (axis == std::string_view::npos) return {};
  return MocapColumn{std::string(name.substr(kMocapPrefix.size(), name.size() - kMocapPrefix.size() - 2)), static_cast<int>(axis)};
}

// The qpos columns of trial_NNNN_qpos.csv, one per scene qpos entry, named after its joint
// (an unnamed joint: "joint<id>"): a hinge or slide joint's one entry by the joint's name, a
// free joint's seven and a ball joint's four by the joint's name and these suffixes.
inline constexpr std::array<std::string_view, 7> kFreeJointSuffixes{"_x", "_y", "_z", "_qw", "_qx", "_qy", "_qz"};
inline constexpr std::array<std::string_view, 4> kBallJointSuffixes{"_qw", "_qx", "_qy", "_qz"};
inline std::string unnamed_joint(int id) { return "joint" + std::to_string(id); }
inline std::string qpos_column(std::string_view joint, std::string_view suffix = "") {
  return std::string(joint) + std::string(suffix);
}

}  // namespace wbtune::trial_log
