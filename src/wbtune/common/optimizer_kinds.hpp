#pragma once
// The names of the optimisers that optim::make_optimizer builds. Kept here, below every module,
// so that the scenario loader and the command line can check a name without depending on optim.
#include <string>
#include <vector>

namespace wbtune {

inline const std::vector<std::string>& optimizer_kinds() {
  static const std::vector<std::string> kinds{"bo",     "bo-paper", "bo-default", "cmaes", "random",
                                              "bobyqa", "sbplx",    "neldermead", "crs2",  "direct-l"};
  return kinds;
}

}  // namespace wbtune
