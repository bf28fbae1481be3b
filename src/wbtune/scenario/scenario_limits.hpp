#pragma once
// The documented limits of a scenario (scenarios/README.md, "Limits"), checked when the file is
// read, before anything is allocated or simulated. Each keeps a run bounded in time, disk and
// memory; the messages give the limit and the reason.
#include <cstddef>

namespace wbtune::scenario::limits {

// Simulated time of a trial (termination.time_limit, every waypoint time, a trajectory's end):
// each control step writes two CSV rows (about 1 MB per simulated minute).
inline constexpr double kMaxSimulatedSeconds = 600.0;
// control.period, and the control steps of one trial (time_limit / period).
inline constexpr double kMinControlPeriod = 1e-4;
inline constexpr double kMaxControlPeriod = 1.0;
inline constexpr double kMaxControlSteps = 1e6;
// Waypoints of one trajectory, inserted optimisation waypoints, optimisation variables.
inline constexpr std::size_t kMaxWaypoints = 1000;
inline constexpr std::size_t kMaxInsertedWaypoints = 100;
inline constexpr std::size_t kMaxVariables = 20;
// Tasks, disturbances, joints named in one task, report snapshots.
inline constexpr std::size_t kMaxTasks = 100;
inline constexpr std::size_t kMaxDisturbances = 100;
inline constexpr std::size_t kMaxNamedJoints = 1000;
inline constexpr std::size_t kMaxSnapshots = 50;
// Lengths (waypoint coordinates, offsets, half widths): far beyond any robot's reach, small
// enough that squares and sums stay finite.
inline constexpr double kMaxLength = 1000.0;
// optimisation.max_trials (as --max-trials), termination.failure_cost and cost weights.
inline constexpr int kMaxTrials = 100000;
inline constexpr double kMaxCost = 1e6;

}  // namespace wbtune::scenario::limits
