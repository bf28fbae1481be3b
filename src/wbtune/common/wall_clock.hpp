#pragma once
// Wall-clock durations for the figures a run reports about itself (rollout_wall_s, bo_update_s,
// wall_s): a steady clock, so a change of the system time never gives a negative duration.
#include <chrono>

namespace wbtune {

using WallClock = std::chrono::steady_clock;

inline double seconds_since(WallClock::time_point start) {
  return std::chrono::duration<double>(WallClock::now() - start).count();
}

}  // namespace wbtune
