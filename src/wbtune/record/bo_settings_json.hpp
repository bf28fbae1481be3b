#pragma once
// The JSON form of the BO settings (bo/settings.hpp): a scenario's `settings:` block for the bo
// optimiser, `wbtune bench bo --bo-overrides`, the Python module's settings dict and the
// "settings" of a saved optimiser (bo_state_json.hpp).
//
// The JSON form: "preset" and one key per field of bo::Settings under its own name, enums by
// name (bo::to_string), the sub-structs as nested objects (data_driven, likelihood,
// acquisition, continuous, trust_region, stopping); to_json writes every field.
// Reading is strict and accepts a partial object: fields not present keep the value from the
// preset named by "preset" ("paper" | "default") if given, else from `base`. Unknown keys,
// wrong types, unknown enum names and integers that are not whole or out of range are refused
// with a wbtune::Error "bo settings: ..." naming the key (the first fault in reading order; an
// unknown key only after every field of its object). Values are not checked for consistency
// here: bo::check_settings does that when an optimiser is built.
#include "wbtune/bo/settings.hpp"

#include <nlohmann/json.hpp>

namespace wbtune::record {

nlohmann::json to_json(const bo::Settings& settings);
bo::Settings bo_settings_from_json(const nlohmann::json& j, const bo::Settings& base = bo::default_settings());
// The "trust_region" object of to_json(Settings), written from the same field list.
nlohmann::json to_json(const bo::TrustRegionSettings& settings);

}  // namespace wbtune::record
