#pragma once
// Commands register themselves from their own source file, so adding a command (or a
// benchmark) touches one file and no central list. The files are compiled straight into
// the executable, so the static registrars are never dropped by the linker. The exit statuses
// of the executable are defined here, next to exit_status() that a command sets.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace wbtune::cli {

// Adds options and a callback to the sub-command `app` that the registry created.
using CommandSetup = std::function<void(CLI::App& app)>;

struct CommandSpec {
  std::string parent;  // "" for a top-level command, "bench" for a benchmark
  std::string name;
  std::string description;
  CommandSetup setup;
};

std::vector<CommandSpec>& command_registry();

// The process's exit status once the command's callback returns (0 unless the command sets it,
// e.g. kExitInterrupted for a run stopped by a signal).
int& exit_status();
// Any error in the input or the environment, a bad command line included (unknown command or
// flag, missing argument, bad value): the status scenarios/README.md documents for them.
inline constexpr int kExitError = 2;
// An exception that is not wbtune::Error reached main: a bug.
inline constexpr int kExitInternalError = 3;
// `optimize` stopped by SIGINT, SIGTERM or SIGHUP (after writing its summary): 128 + SIGINT, as a shell reports Ctrl-C.
inline constexpr int kExitInterrupted = 130;

struct RegisterCommand {
  explicit RegisterCommand(CommandSpec spec) { command_registry().push_back(std::move(spec)); }
};

}  // namespace wbtune::cli
