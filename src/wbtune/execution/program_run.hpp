#pragma once
// One run of a user's shell command for a trial: `/bin/sh -c COMMAND` in a process group of
// its own, stdin from /dev/null, stdout and stderr appended to a file, extra environment
// variables set; waited for until it exits, the timeout passes or a stop is requested
// (common/stop_request.hpp). A program that overruns or is stopped is sent SIGTERM, then
// SIGKILL two seconds later, with every process it started (its group); it also dies when this
// process dies (PR_SET_PDEATHSIG), so no trial program runs on unattended.
// Written here because no Debian package runs a child with a timeout and a group kill from
// C++ (Boost.Process would, at the cost of a Boost dependency for one function).
#include <map>
#include <string>

namespace wbtune::execution {

struct ProgramRun {
  enum class End { Exited, Signalled, TimedOut, Stopped };
  End end = End::Exited;
  int code = 0;        // the exit status, or the signal
  double wall_s = 0.0;
  bool ok() const { return end == End::Exited && code == 0; }
  std::string describe() const;  // "exited with status 3", "killed by signal 9 (Killed)", ...
};

// Throws Error when the process cannot be started (fork fails, the output file cannot be opened).
ProgramRun run_program(const std::string& command, const std::map<std::string, std::string>& environment,
                       const std::string& output_file, double timeout_s);

// The last `max_chars` characters of a text file (its last lines), for messages; empty when unreadable.
std::string file_tail(const std::string& path, std::size_t max_chars = 600);

}  // namespace wbtune::execution
