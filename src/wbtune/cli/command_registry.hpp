#pragma once
// Commands register themselves from their own source file, so adding a command (or a
// benchmark) touches one file and no central list. The files are compiled straight into
// the executable, so the static registrars are never dropped by the linker.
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

struct RegisterCommand {
  explicit RegisterCommand(CommandSpec spec) { command_registry().push_back(std::move(spec)); }
};

}  // namespace wbtune::cli
