#pragma once
// The names of the optimisers, for the modules below optim/ that check a name without
// depending on optim (the scenario loader; optim depends on scenario, not the other way):
// the one name list of optim/optimizer_registry.hpp's table, which registers each kind with its
// description and factory. The table checks itself against this list the first time it is
// used, and tests/optim asserts that they agree; a new optimiser adds its name here too.
#include <optional>
#include <string>
#include <vector>

namespace wbtune {

inline const std::vector<std::string>& optimizer_kinds() {
  static const std::vector<std::string> kinds{"bo",     "bo-paper", "bo-default", "cmaes", "random",
                                              "bobyqa", "sbplx",    "neldermead", "crs2",  "direct-l"};
  return kinds;
}

// The BO preset an optimiser kind runs with (`preset` is the scenario's or the command's
// choice, used by plain "bo"), or nothing for a kind that is not BO. The registry's bo rows
// (optim/optimizer_registry.cpp) fix the same presets.
inline std::optional<std::string> bo_preset_of(const std::string& kind, const std::string& preset) {
  if (kind == "bo") return preset;
  if (kind == "bo-paper") return std::string("paper");
  if (kind == "bo-default") return std::string("default");
  return std::nullopt;
}

}  // namespace wbtune
