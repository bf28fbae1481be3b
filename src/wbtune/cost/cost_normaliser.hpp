#pragma once
// Turns a trial's component sums into the task-quality cost j_T (paper eqs. 10-12), holding
// the two first-trial scalings:
//   E_1 = max_t ||tau(t)||^2 of the FIRST trial              (eq. 10)
//   J_1 = j_T of the first trial (after energy scaling)       (eq. 12)
// Formula implemented, per trial, with component weights w (default 1):
//   PaperSum (default, eq. 11 as printed):
//     j_T = (1 / t_e) sum_k [ w_t tracking(t_k) + w_g goal(t_k) + w_e energy(t_k) / E_1 ]
//     sum over EVERY control step k fed to the accumulator, t_e = time of the last step.
//     This depends on the control rate: at a constant period dt it is about (1/dt) times
//     the true time average (x100 at the 100 Hz of the authors' controller). The authors'
//     code is the same formula evaluated every 10 ms control step and divided by the
//     execution time, so at 100 Hz the two coincide.
//   Integral (option, rate independent):
//     j_T = (1 / t_e) sum_k [ ... ] (t_k - t_{k-1}),  t_{-1} = 0, i.e. the time average of
//     the integral over [0, t_e].
//   normalised j_T(i) = j_T(i) / J_1                          (eq. 12; 1 for the first trial)
// The first trial scored sets E_1 and J_1; scalings()/restore() save and reload them so a
// resumed run scores exactly as the original one.
#include "wbtune/cost/cost_accumulator.hpp"

#include <optional>

namespace wbtune::cost {

enum class TimeAveraging { PaperSum, Integral };

struct CostWeights {
  double tracking = 1.0;
  double goal = 1.0;
  double energy = 1.0;
};

struct CostOptions {
  CostWeights weights;
  TimeAveraging averaging = TimeAveraging::PaperSum;
  GoalError goal_error = GoalError::Instantaneous;  // used by the accumulator (cost_accumulator.hpp)
};

struct CostScalings {
  double first_trial_max_energy = 0.0;  // E_1, N^2 m^2
  double first_trial_total = 0.0;       // J_1
};

// Every component of one trial, for logs. Averages are unweighted and formed with the
// chosen TimeAveraging; energy ones are divided by E_1.
struct TrialCost {
  CostSums sums;               // raw sums from the accumulator (energy unscaled)
  double tracking = 0.0;       // time average of eq. 7
  double goal = 0.0;           // time average of eq. 8
  double energy = 0.0;         // time average of eq. 9 / E_1
  double max_energy = 0.0;     // this trial's max ||tau||^2 / E_1
  double total = 0.0;          // j_T, eq. 11 (weighted sum of the three averages)
  double normalised = 0.0;     // eq. 12
  CostScalings scalings;       // the E_1 and J_1 used
};

class CostNormaliser {
 public:
  // Weights must be finite and >= 0 with at least one > 0. Throws wbtune::Error otherwise.
  explicit CostNormaliser(CostOptions options = {});

  // Scores one trial. The first call (unless restore() was called) takes E_1 and J_1 from
  // this trial. Throws wbtune::Error for a trial without steps or duration, and when the
  // first trial gives E_1 = 0 or J_1 = 0 (eq. 10/12 would divide by zero).
  TrialCost score(const CostSums& trial);

  bool has_scalings() const { return scalings_.has_value(); }
  // Throws wbtune::Error before the first trial was scored or restored.
  CostScalings scalings() const;
  // Both values finite and > 0; replaces any current scalings.
  void restore(const CostScalings& scalings);
  const CostOptions& options() const { return options_; }

 private:
  CostOptions options_;
  std::optional<CostScalings> scalings_;
};

}  // namespace wbtune::cost
