#pragma once
// The JSON form of a saved Bayesian optimiser (bo::BoState, bo/optimizer_state.hpp): the
// Python module's BayesianOptimizer.to_json / from_json / save / load.
//
// The JSON form (keys sorted): format "wbtune.bo.optimizer", version 1, settings
// (bo_settings_json.hpp), lower, upper, default_point (or null), design (the unit-cube rows),
// samples {x (rows), y, failed, believed}, hyperparameters {length_scales, signal_variance,
// noise_variance, jitter (informative)}, samples_at_last_fit, random_state, pending (or null),
// last_bo (or null; {x, confidence, mean, variance, acquisition, kappa, iteration}).
// Reading checks the form: another format or version, a missing key or a wrong type is a
// wbtune::Error "bo state: ..." ("bo state: malformed JSON (...)" with nlohmann's message for
// the last two), as is samples.x or samples.failed differing in length from samples.y; what
// the values mean is checked by bo::BayesianOptimizer::from_state. Older states are read:
// without samples.failed no trial was flagged, without samples.believed none is a lie, and
// hyperparameters.jitter is never required.
#include "wbtune/bo/optimizer_state.hpp"

#include <nlohmann/json.hpp>

namespace wbtune::record {

nlohmann::json to_json(const bo::BoState& state);
bo::BoState bo_state_from_json(const nlohmann::json& j);

}  // namespace wbtune::record
