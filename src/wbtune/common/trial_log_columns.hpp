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
