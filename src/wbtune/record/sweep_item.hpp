#pragma once
// A work item of the sample-efficiency sweep (evaluation/work_items.hpp), as sent to a worker
// process or an MPI rank: check instance i, or run one optimiser on instance i with a seed.
// Every process builds the same instances from the same options, so the item names the
// instance by index and carries its drawn parameters, which let a process that generated a
// different instance i refuse the item. The result of a check item is an InstanceCheck's text
// (instance_check_record.hpp), of a run item a BenchmarkRun's (benchmark_run_record.hpp).
//
// The JSON form (keys sorted): kind ("check" or "run"), instance, parameters; a run item also
// optimizer and seed, and repeat (only in a sweep with more than one repeat).
// Reading is strict: an Error names the source and the field (an unknown kind names the value).
#include "wbtune/record/instance_parameters.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace wbtune::record {

struct SweepItem {
  enum class Kind { check, run };
  Kind kind = Kind::check;
  int instance = 0;
  InstanceParameters parameters;
  std::string optimizer;   // a run item's; empty for a check item
  std::uint64_t seed = 0;  // a run item's; 0 for a check item
  std::optional<int> repeat;  // a run item's, in a sweep with --repeats > 1

  bool operator==(const SweepItem&) const = default;
};

nlohmann::json to_json(const SweepItem& item);
SweepItem sweep_item_from_json(const nlohmann::json& j, const std::string& where);
// The item as compact JSON text (what the worker pool carries), and read back.
std::string to_text(const SweepItem& item);
SweepItem sweep_item_from_text(const std::string& text, const std::string& where);

}  // namespace wbtune::record
