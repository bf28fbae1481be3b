#include "wbtune/report/results_reader.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/report/json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace wbtune::report {
namespace fs = std::filesystem;

namespace {

TrialOutcome read_outcome(const JsonFields& fields) {
  TrialOutcome outcome;
  outcome.trial = fields.integer("trial");
  outcome.success = fields.boolean("success");
  outcome.goal_error_m = fields.number("goal_error_m");
  outcome.omega = fields.numbers("omega");
  return outcome;
}

void require_size(const JsonFields& fields, const std::string& key, std::size_t got, std::size_t expected) {
  if (got != expected)
    throw Error(fields.where() + ": field '" + fields.field_name(key) + "' has " + std::to_string(got) +
                " entries, expected " + std::to_string(expected) + " (one per omega_names entry)");
}

// What a report reads, bounded like the scenario that made it (scenario/scenario_limits.hpp):
// snapshots are rendered images, and a summary that holds megabytes was not written by wbtune.
constexpr std::size_t kMaxSnapshots = 50;
constexpr std::uintmax_t kMaxSummaryBytes = 16u << 20;

std::string trial_file_stem(int trial) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "trial_%04d", trial);
  return buffer;
}

}  // namespace

fs::path trial_csv_path(const fs::path& dir, int trial) { return dir / (trial_file_stem(trial) + ".csv"); }
fs::path trial_qpos_csv_path(const fs::path& dir, int trial) { return dir / (trial_file_stem(trial) + "_qpos.csv"); }

Summary read_summary(const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  if (!fs::exists(file)) throw Error("no summary.json in results directory " + dir.string());
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw Error(file.string() + ": is not a regular file");
  if (const std::uintmax_t bytes = fs::file_size(file, ec); !ec && bytes > kMaxSummaryBytes)
    throw Error(file.string() + ": is " + std::to_string(bytes) + " bytes, more than the " + std::to_string(kMaxSummaryBytes >> 20) +
                " MB a run's summary can be; it was not written by wbtune, or was edited");
  const nlohmann::json json = read_json_file(file);
  const JsonFields f(json, file.string());

  Summary s;
  s.scenario = f.string("scenario");
  s.scenario_file = f.optional_string("scenario_file").value_or("");
  s.scene_model = f.optional_string("scene_model").value_or("");
  s.robot_model = f.optional_string("robot_model").value_or("");
  s.robot_description = f.optional_string("robot_description").value_or("");
  s.preset = f.optional_string("preset").value_or("");
  s.optimizer = f.optional_string("optimizer").value_or("");
  s.seed = f.optional_integer("seed");
  s.omega_names = f.strings("omega_names");
  const std::size_t n = s.omega_names.size();
  s.omega_units = f.has("omega_units") ? f.strings("omega_units") : std::vector<std::string>(n);
  require_size(f, "omega_units", s.omega_units.size(), n);
  if (const auto bounds = f.optional_object("bounds")) {
    s.lower = bounds->numbers("lower");
    s.upper = bounds->numbers("upper");
    require_size(*bounds, "lower", s.lower.size(), n);
    require_size(*bounds, "upper", s.upper.size(), n);
  }
  const JsonFields nominal = f.object("nominal");
  const JsonFields optimized = f.object("optimized");
  s.nominal = read_outcome(nominal);
  s.optimized = read_outcome(optimized);
  require_size(nominal, "omega", s.nominal.omega.size(), n);
  require_size(optimized, "omega", s.optimized.omega.size(), n);
  if (const auto recommended = f.optional_object("recommended")) {  // null or absent: none
    s.recommended = read_outcome(*recommended);
    require_size(*recommended, "omega", s.recommended->omega.size(), n);
  }
  s.trials = f.optional_integer("trials");
  s.trials_to_success = f.optional_integer("trials_to_success");
  s.converged = f.optional_boolean("converged");
  s.confidence = f.optional_number("confidence");
  if (const auto parallel = f.optional_object("parallel")) {
    s.parallel = ParallelRun{parallel->integer("width"), parallel->string("workers"), parallel->integer("batches"),
                             parallel->number("worker_overhead_fraction")};
  }
  s.wall_s = f.optional_number("wall_s");
  s.rollout_realtime_factor = f.optional_number("rollout_realtime_factor");
  if (f.has("snapshot_times")) s.snapshot_times = f.numbers("snapshot_times");
  if (s.snapshot_times.size() > kMaxSnapshots)
    throw Error(file.string() + ": field 'snapshot_times' has " + std::to_string(s.snapshot_times.size()) +
                " entries; at most " + std::to_string(kMaxSnapshots) + " (each is a rendered image)");
  if (const auto camera = f.optional_object("camera")) {
    if (camera->has("lookat")) {
      const std::vector<double> lookat = camera->numbers("lookat");
      if (lookat.size() != 3) require_size(*camera, "lookat", lookat.size(), 3);
      s.camera.lookat = std::array<double, 3>{lookat[0], lookat[1], lookat[2]};
    }
    s.camera.distance = camera->optional_number("distance");
    if (s.camera.distance && *s.camera.distance <= 0.0)
      throw Error(file.string() + ": field 'camera.distance' must be positive, got " +
                  number_text(*s.camera.distance));
    s.camera.azimuth = camera->optional_number("azimuth");
    s.camera.elevation = camera->optional_number("elevation");
  }
  if (f.has("goal")) {
    const std::vector<double> goal = f.numbers("goal");
    if (goal.size() != 3)
      throw Error(file.string() + ": field 'goal' must have 3 entries (x, y, z), got " + std::to_string(goal.size()));
    s.goal = std::array<double, 3>{goal[0], goal[1], goal[2]};
  }
  return s;
}

TrialLog read_trials(const fs::path& dir) {
  TrialLog log;
  const fs::path file = dir / "trials.jsonl";
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    log.warnings.push_back("no trials.jsonl in " + dir.string() + ": trials table and cost figure omitted");
    return log;
  }
  record::TrialLogFile read = record::read_trial_log(file);
  log.trials = std::move(read.records);
  if (read.dropped) log.warnings.push_back(*read.dropped);
  return log;
}

std::optional<SurrogateGrid> read_surrogate(const fs::path& dir) {
  const fs::path file = dir / "surrogate.json";
  if (!fs::exists(file)) return std::nullopt;
  const nlohmann::json json = read_json_file(file);
  const JsonFields f(json, file.string());
  SurrogateGrid g;
  const std::vector<double> dims = f.numbers("dims");
  if (dims.size() != 2) throw Error(file.string() + ": field 'dims' must have 2 entries, got " + std::to_string(dims.size()));
  for (int k = 0; k < 2; ++k) {
    if (!(dims[k] >= 0.0 && dims[k] <= 1000.0) || dims[k] != std::floor(dims[k]))
      throw Error(file.string() + ": field 'dims' must hold omega indices (integers >= 0), got " + json["dims"].dump());
    g.dims[k] = static_cast<int>(dims[k]);
  }
  if (f.has("names")) {
    const std::vector<std::string> names = f.strings("names");
    if (names.size() != 2) throw Error(file.string() + ": field 'names' must have 2 entries");
    g.names = {names[0], names[1]};
  }
  g.x = f.numbers("x");
  g.y = f.numbers("y");
  if (g.x.size() < 2 || g.y.size() < 2)
    throw Error(file.string() + ": fields 'x' and 'y' need at least 2 grid values each, got " +
                std::to_string(g.x.size()) + " and " + std::to_string(g.y.size()));
  g.mean = f.matrix("mean");
  const auto check_shape = [&](const std::vector<std::vector<double>>& m, const char* key) {
    if (m.size() != g.y.size() || m.front().size() != g.x.size())
      throw Error(file.string() + ": field '" + key + "' is " + std::to_string(m.size()) + " x " +
                  std::to_string(m.front().size()) + ", expected len(y) x len(x) = " + std::to_string(g.y.size()) +
                  " x " + std::to_string(g.x.size()));
  };
  check_shape(g.mean, "mean");
  if (f.has("std")) {
    g.std = f.matrix("std");
    check_shape(g.std, "std");
  }
  if (f.has("samples")) {
    const nlohmann::json& samples = json["samples"];
    if (!samples.is_array()) throw Error(file.string() + ": field 'samples' must be an array of omega arrays");
    if (!samples.empty()) g.samples = f.matrix("samples");
  }
  if (f.has("costs")) g.costs = f.numbers("costs");
  if (!g.costs.empty() && g.costs.size() != g.samples.size())
    throw Error(file.string() + ": field 'costs' has " + std::to_string(g.costs.size()) + " entries but 'samples' has " +
                std::to_string(g.samples.size()));
  if (f.has("optimum")) g.optimum = f.numbers("optimum");
  const auto max_dim = static_cast<std::size_t>(std::max(g.dims[0], g.dims[1]));
  const auto check_dim = [&](const std::vector<double>& omega, const std::string& what) {
    if (omega.size() <= max_dim)
      throw Error(file.string() + ": " + what + " has " + std::to_string(omega.size()) +
                  " components, but 'dims' refers to component " + std::to_string(max_dim));
  };
  for (std::size_t i = 0; i < g.samples.size(); ++i) check_dim(g.samples[i], "samples[" + std::to_string(i) + "]");
  if (!g.optimum.empty()) check_dim(g.optimum, "optimum");
  if (const auto slice = f.optional_object("slice")) {
    const JsonFields fixed = slice->object("fixed");
    for (const auto& [key, value] : fixed.json().items()) {
      int index = -1;
      try {
        std::size_t used = 0;
        index = std::stoi(key, &used);
        if (used != key.size()) index = -1;
      } catch (const std::exception&) {
      }
      if (index < 0) throw Error(file.string() + ": field 'slice.fixed' has key '" + key + "', expected an omega index");
      g.slice_fixed[index] = fixed.number(key);
    }
  }
  return g;
}

}  // namespace wbtune::report
