#pragma once
// Dense active-set QP solver (contract; see the implementation file for the method and why a
// hand-written solver is used). Warm start: each solve first tries the previous solve's active
// set when the problem has the same dimensions.
#include "wbtune/qp/qp_problem.hpp"

#include <memory>

namespace wbtune::qp {

struct ActiveSetSettings {
  int max_iterations = 0;      // 0: automatic (a multiple of the number of constraints)
  double tolerance = 1e-9;     // primal feasibility / dual sign tolerance
  bool warm_start = true;
};

class ActiveSetSolver {
 public:
  explicit ActiveSetSolver(ActiveSetSettings settings = {});
  QpResult solve(const QpProblem& problem);
  void clear_warm_start();
  const ActiveSetSettings& settings() const { return settings_; }

 private:
  ActiveSetSettings settings_;
  struct WarmStart;
  std::shared_ptr<WarmStart> warm_;  // previous active set and dimensions
};

}  // namespace wbtune::qp
