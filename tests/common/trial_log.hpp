#pragma once
// A trials.jsonl record without its wall-clock fields, which differ from run to run: what two
// runs of the same scenario, preset and seed must agree on exactly.
#include <nlohmann/json.hpp>

#include <string>

inline nlohmann::json without_clock(const std::string& line) {
  nlohmann::json j = nlohmann::json::parse(line);
  j.erase("rollout_wall_s");
  j.erase("bo_update_s");
  return j;
}
