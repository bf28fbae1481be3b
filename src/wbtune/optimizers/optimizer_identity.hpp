#pragma once
// Which optimiser runs, and with what: one identity, parsed once by the registry
// (optimizer_registry.hpp) from what a user wrote, and asked by every other place (the scenario
// loader, the optimize command, the benchmark, the Python module, the records).
//
// A user writes an OptimizerChoice: a name (a registered kind such as "bo" or "cmaes", or a
// kind with its preset fixed, "bo-paper"), optionally a preset, and the settings blocks of a
// scenario's optimisation section (BO's under "bo"). identify_optimizer turns it into an
// OptimizerIdentity or throws an OptimizerChoiceError naming the part that is wrong. The
// settings stay data (JSON text) that only the kind's own registry entry reads, so a new
// optimiser with settings of its own adds a registry row and touches no struct here.
#include "wbtune/common/error.hpp"

#include <optional>
#include <string>

namespace wbtune::optimizers {

struct OptimizerChoice {
  std::string name = "bo";            // a kind, or kind-preset ("bo-paper")
  std::optional<std::string> preset;  // for a kind with presets; none: the name's, else the kind's first
  // A JSON object of settings blocks, each under its kind's key ("bo": {...}): a scenario keeps
  // every block it has, so that a command line that switches the kind finds its settings.
  std::string settings = "{}";
};

struct OptimizerIdentity {
  std::string kind;             // a registered kind: "bo", "cmaes", "random", "bobyqa", ...
  std::string preset;           // the kind's preset ("paper" | "default" for bo); empty when it has none
  std::string settings = "{}";  // this kind's own settings block (a JSON object), checked by its entry
  // What records and the console call it: the kind, with its preset when it has one ("bo-default").
  std::string name() const { return preset.empty() ? kind : kind + "-" + preset; }
  bool operator==(const OptimizerIdentity&) const = default;
};

// Which part of a choice is wrong, for a message that names the scenario key or the flag.
class OptimizerChoiceError : public Error {
 public:
  enum class Part { name, preset, settings };
  OptimizerChoiceError(Part part, std::string settings_key, const std::string& message)
      : Error(message), part_(part), settings_key_(std::move(settings_key)) {}
  Part part() const { return part_; }
  const std::string& settings_key() const { return settings_key_; }  // the block at fault (Part::settings)

 private:
  Part part_;
  std::string settings_key_;
};

}  // namespace wbtune::optimizers
