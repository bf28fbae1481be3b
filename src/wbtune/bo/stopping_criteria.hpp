#pragma once
// When to stop asking for more evaluations. Any enabled criterion stops the run:
//  confidence  C = (1 - var* / prior variance) x 100 at the last suggestion >= threshold
//              (the paper's eq. 14 with prior variance 1; threshold 99);
//  iterations  BO iterations (observations after the initial design) >= max_iterations;
//  stagnation  the best observed value has not improved for `no_improvement_iterations`
//              consecutive BO iterations.
#include <string>
#include <vector>

namespace wbtune::bo {

struct StoppingSettings {
  double confidence_threshold = 99.0;  // percent; <= 0 disables
  int max_iterations = 30;             // <= 0 disables
  int no_improvement_iterations = 0;   // <= 0 disables
};

void check_settings(const StoppingSettings& settings);

struct StoppingState {
  double confidence = 0.0;            // of the last suggestion, percent
  bool has_suggestion = false;        // confidence is meaningful
  int iterations = 0;                 // BO iterations observed
  int iterations_since_improvement = 0;
};

// Empty string = keep going; otherwise why the run should stop.
std::string stop_reason(const StoppingSettings& settings, const StoppingState& state);

}  // namespace wbtune::bo
