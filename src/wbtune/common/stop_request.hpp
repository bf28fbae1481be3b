#pragma once
// A request to stop the run under way, shared by every layer of one process: the command
// line's signal handlers (SIGINT, SIGTERM, SIGHUP) or the Python module set it; the trial loop
// checks it once per control period and the grid acquisition search once per block of grid
// points, and each then throws or reports Interrupted, so that a stop is honoured within one
// control period or one block of a BO step instead of after the trial or the BO step.
// A plain lock-free atomic (constant-initialised), so a signal handler may set it.
#include "wbtune/common/error.hpp"

#include <atomic>
#include <string>

namespace wbtune {

inline std::atomic<bool> g_stop_request{false};

inline void request_stop() noexcept { g_stop_request.store(true, std::memory_order_relaxed); }
inline bool stop_requested() noexcept { return g_stop_request.load(std::memory_order_relaxed); }
inline void clear_stop_request() noexcept { g_stop_request.store(false, std::memory_order_relaxed); }

// Thrown where a stop request cuts work short; it is an Error, so code that does not know it
// still ends cleanly with its message.
class Interrupted : public Error {
 public:
  explicit Interrupted(const std::string& what) : Error(what) {}
};

}  // namespace wbtune
