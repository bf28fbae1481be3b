// check_settings(Settings): every field in range and the fields consistent with each other;
// the sub-structs are checked by their own modules. Each refusal names the field.
#include "wbtune/bo/settings.hpp"

#include "wbtune/common/error.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace wbtune::bo {

namespace {

void fail(const std::string& field, const std::string& expected, double value) {
  std::ostringstream msg;
  msg << "bo settings: " << field << " is " << value << "; expected " << expected;
  throw Error(msg.str());
}

// A per-dimension list: empty, or one entry per dimension.
void check_per_dimension(const char* field, std::size_t size, int dimension) {
  if (size == 0 || static_cast<int>(size) == dimension) return;
  std::ostringstream msg;
  msg << "bo settings: " << field << " has " << size << " entries; expected " << dimension << " (one per dimension) or none";
  throw Error(msg.str());
}

}  // namespace

void check_settings(const Settings& s, int dimension) {
  if (!std::isfinite(s.mean_value)) fail("mean_value", "a finite value", s.mean_value);
  if (!std::isfinite(s.length_scale) || !(s.length_scale > 0.0)) fail("length_scale", "a finite value > 0", s.length_scale);
  if (!std::isfinite(s.signal_variance) || !(s.signal_variance > 0.0))
    fail("signal_variance", "a finite value > 0", s.signal_variance);
  if (!std::isfinite(s.noise_variance) || s.noise_variance < 0.0)
    fail("noise_variance", "a finite value >= 0", s.noise_variance);
  if (!std::isfinite(s.jitter) || s.jitter < 0.0 || s.jitter > 1e-2) fail("jitter", "a value in [0, 1e-2]", s.jitter);
  if (s.output_warping != OutputWarping::none) {
    const std::string warping = "bo settings: output_warping " + to_string(s.output_warping);
    if (!s.standardize_outputs) throw Error(warping + " needs standardize_outputs = true");
    if (s.mean != MeanType::data_mean && s.mean != MeanType::learned)
      throw Error(warping + " needs mean data_mean or learned, not " + to_string(s.mean));
  }
  if (!std::isfinite(s.min_suggestion_distance) || s.min_suggestion_distance < 0.0)
    fail("min_suggestion_distance", "a finite value >= 0 (0 = off)", s.min_suggestion_distance);
  if (!std::isfinite(s.repeat_noise_variance) || s.repeat_noise_variance < 0.0)
    fail("repeat_noise_variance", "a finite value >= 0", s.repeat_noise_variance);
  if (!std::isfinite(s.repeat_resolution) || s.repeat_resolution < 0.0)
    fail("repeat_resolution", "a finite value >= 0 (0 = off)", s.repeat_resolution);
  check_per_dimension("resolution", s.resolution.size(), dimension);
  for (double r : s.resolution)
    if (!std::isfinite(r) || !(r > 0.0)) fail("resolution entry", "a finite value > 0 (unit cube)", r);
  check_settings(s.data_driven);
  check_settings(s.likelihood);
  check_settings(s.acquisition);
  check_settings(s.continuous);
  check_settings(s.trust_region);
  if (s.trust_region.enabled && s.search != AcquisitionSearch::continuous)
    throw Error("bo settings: trust_region.enabled needs search = continuous (a grid is searched whole)");
  check_settings(s.safety);
  if (safety_applies(s.safety) && s.search != AcquisitionSearch::continuous)
    throw Error("bo settings: safety.mode '" + to_string(s.safety.mode) +
                "' needs search = continuous (a grid is searched whole); set safety.mode: off");
  check_settings(s.stopping);
  if (s.search == AcquisitionSearch::grid) {
    check_per_dimension("grid_steps", s.grid_steps.size(), dimension);
    for (int steps : s.grid_steps)
      if (steps < 2) fail("grid_steps entry", "an integer >= 2 (steps include both bounds)", steps);
    if (s.grid_steps.empty() && s.grid_steps_per_dimension < 2)
      fail("grid_steps_per_dimension", "an integer >= 2 (steps include both bounds)", s.grid_steps_per_dimension);
  }
  if (s.initial_points < 0) fail("initial_points", "an integer >= 0", s.initial_points);
  if (s.initial_design == InitialDesignType::sobol && s.initial_points > 0 && dimension > 21)
    fail("initial_design sobol dimension", "at most 21 (use latin_hypercube)", dimension);
}

}  // namespace wbtune::bo
