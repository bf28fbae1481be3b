#include "wbtune/bo/stopping_criteria.hpp"

#include "wbtune/common/error.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace wbtune::bo {

void check_settings(const StoppingSettings& settings) {
  if (!std::isfinite(settings.confidence_threshold) || settings.confidence_threshold > 100.0) {
    std::ostringstream msg;
    msg << "bo: stopping confidence threshold is " << settings.confidence_threshold
        << "; expected a percentage <= 100 (<= 0 disables it)";
    throw Error(msg.str());
  }
}

std::string stop_reason(const StoppingSettings& settings, const StoppingState& state) {
  std::ostringstream msg;
  if (settings.confidence_threshold > 0.0 && state.has_suggestion && state.confidence >= settings.confidence_threshold) {
    msg << "confidence " << state.confidence << " % >= " << settings.confidence_threshold << " %";
    return msg.str();
  }
  if (settings.max_iterations > 0 && state.iterations >= settings.max_iterations) {
    msg << "reached " << state.iterations << " iterations";
    return msg.str();
  }
  if (settings.no_improvement_iterations > 0 && state.iterations_since_improvement >= settings.no_improvement_iterations) {
    msg << "no improvement for " << state.iterations_since_improvement << " iterations";
    return msg.str();
  }
  return {};
}

std::string stop_before_running(const StoppingSettings& settings, const StoppingState& state) {
  if (!settings.stop_at_repeat || state.repeated_trial < 0) return {};
  return "the acquisition's optimum repeats trial " + std::to_string(state.repeated_trial) +
         " (the model expects nothing new from another trial)";
}

}  // namespace wbtune::bo
