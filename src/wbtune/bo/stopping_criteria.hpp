#pragma once
// When to stop asking for more evaluations. Any enabled criterion stops the run:
//  confidence  C = (1 - var* / prior variance) x 100 at the last suggestion >= threshold
//              (the paper's eq. 14 with prior variance 1; threshold 99);
//  iterations  BO iterations (observations after the initial design) >= max_iterations;
//  stagnation  the best observed value has not improved for `no_improvement_iterations`
//              consecutive BO iterations;
//  repeat      the acquisition's optimum for the next trial repeats one already run (closer
//              than min_suggestion_distance, or within half the caller's resolution on every
//              axis; bayesian_optimizer.hpp) while the noise cannot be the reason: the model's
//              best next trial is one whose outcome it already has, so the run ends before that
//              trial instead of sending the robot to the most uncertain point. It works with a
//              learned noise, where the confidence above tops out below 99 %. Checked on the
//              suggestion not yet run (BayesianOptimizer::stop_before_running); the trial loop
//              asks only once a trial has succeeded (optim/trial_loop.cpp), since before that
//              a repeat says the model has not found the success region yet, and only of
//              trials run one at a time (a batch's points are proposed together).
#include <string>
#include <vector>

namespace wbtune::bo {

struct StoppingSettings {
  double confidence_threshold = 99.0;  // percent; <= 0 disables
  int max_iterations = 30;             // <= 0 disables
  int no_improvement_iterations = 0;   // <= 0 disables
  bool stop_at_repeat = true;
};

void check_settings(const StoppingSettings& settings);

struct StoppingState {
  double confidence = 0.0;            // of the last suggestion, percent
  bool has_suggestion = false;        // confidence is meaningful
  int iterations = 0;                 // BO iterations observed
  int iterations_since_improvement = 0;
  int repeated_trial = -1;            // the trial the pending suggestion's optimum repeats, or -1
};

// Empty string = keep going; otherwise why the run should stop. The repeat rule only speaks
// through stop_before_running, the others only through stop_reason.
std::string stop_reason(const StoppingSettings& settings, const StoppingState& state);
std::string stop_before_running(const StoppingSettings& settings, const StoppingState& state);

}  // namespace wbtune::bo
