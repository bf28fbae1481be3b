#pragma once
// run.json: what an optimisation was started with, written by optim/task_optimization before
// its first trial and checked by `optimize --resume` (optim/run_resume), which continues a run
// only with the same identity and the same bytes of every input file.
//
// The JSON form (keys sorted): scenario_file, optimizer (the kind asked for, e.g. "bo"), preset,
// seed, omega_names, parallel (the --parallel width; only when > 1, as in runs made before
// --parallel), trials_run_by (the route of trials run outside wbtune: "command", "function",
// "http"; absent for wbtune's own rollouts, as in runs made before the routes), inputs {ROLE: {file, hash}} for the roles "scenario", "robot.model",
// "robot.scene" and, when the scenario has one, "robot.description" (hash: FNV-1a of the
// file's bytes, 16 hex digits, or "unreadable"), context {NAME: value} (scenarios that declare
// one only), experience {store, trials_up_to, run} (runs with --experience only).
// Reading is strict: an Error names the file and the field. The one fallback: run.json of runs
// made before the hashes were recorded has no "inputs" (nullopt; --resume refuses such a run).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::record {

struct InputFile {
  std::string file;  // absolute path
  std::string hash;
};

// The experience store a run learns from and adds to (optim/experience_link.hpp): its file, the
// store's mark when the run began (the trials it learned from: those up to it) and the run's
// row; --resume learns from the same trials again and goes on adding to the same row.
struct RunExperience {
  std::string store;
  std::int64_t trials_up_to = 0;
  std::int64_t run = 0;
  bool operator==(const RunExperience&) const = default;
};

struct RunInfo {
  std::string scenario_file;
  std::string optimizer, preset;
  std::uint64_t seed = 0;
  std::vector<std::string> omega_names;
  int parallel = 1;  // trials at a time
  // Who runs the trials when not wbtune's own rollout ("command", "function", "http"): a run
  // whose trials a robot ran is not continued in simulation, nor the other way round.
  std::string trials_run_by;
  std::optional<std::map<std::string, InputFile>> inputs;  // by role
  // The scenario's context values (scenario/scenario_context.hpp) by name: the instance the run
  // tunes, which --context or with_context may set apart from the file's. Empty (absent) when
  // the scenario declares none; a resumed run must give the same.
  std::map<std::string, double> context;
  std::optional<RunExperience> experience;  // absent without --experience
};

nlohmann::json to_json(const RunInfo& run);
// `where` names the source for messages (the file); throws Error naming it and the field.
RunInfo run_info_from_json(const nlohmann::json& j, const std::string& where);

// FILE (run.json); Error "FILE: unreadable (...)" when it does not parse or is not a JSON
// object, else as run_info_from_json.
RunInfo read_run_info(const std::filesystem::path& file);
// Writes FILE (write_json_file: replaced at once).
void write_run_info(const std::filesystem::path& file, const RunInfo& run);

}  // namespace wbtune::record
