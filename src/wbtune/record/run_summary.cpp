#include "wbtune/record/run_summary.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/record/json_fields.hpp"

#include <system_error>

namespace wbtune::record {

namespace {

// What a report reads is bounded like the scenario that made it (scenario/scenario_limits.hpp):
// snapshots are rendered images, and a summary that holds megabytes was not written by wbtune.
constexpr std::size_t kMaxSnapshots = 50;
constexpr std::uintmax_t kMaxSummaryBytes = 16u << 20;

template <class T>
nlohmann::json nullable(const std::optional<T>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

nlohmann::json outcome_json(const TrialOutcome& t) {
  return {{"trial", t.trial}, {"success", t.success}, {"goal_error_m", nullable(t.goal_error_m)},
          {"omega", t.omega}, {"cost", t.cost},       {"fell", t.fell}};
}

void require_size(const JsonFields& f, const std::string& key, std::size_t got, std::size_t expected, const char* what) {
  if (got != expected)
    throw Error(f.where() + ": field '" + f.field_name(key) + "' has " + std::to_string(got) + " entries, expected " +
                std::to_string(expected) + " (" + what + ")");
}

std::optional<std::array<double, 3>> point_from(const JsonFields& f, const std::string& key) {
  if (!f.has(key)) return std::nullopt;
  const std::vector<double> p = f.numbers(key);
  require_size(f, key, p.size(), 3, "x, y, z");
  return std::array<double, 3>{p[0], p[1], p[2]};
}

TrialOutcome outcome_from(const JsonFields& f, std::size_t omega_size) {
  TrialOutcome t;
  t.trial = f.integer("trial");
  t.success = f.boolean("success");
  t.goal_error_m = f.nullable_number("goal_error_m");
  t.omega = f.numbers("omega");
  require_size(f, "omega", t.omega.size(), omega_size, "one per omega_names entry");
  t.cost = f.number("cost");
  t.fell = f.boolean("fell");
  return t;
}

nlohmann::json parallel_json(const ParallelRun& p) {
  return {{"width", p.width},
          {"workers", p.workers},
          {"batches", p.batches},
          {"trials_in_workers", p.trials_in_workers},
          {"worker_overhead_s", p.worker_overhead_s},
          {"worker_overhead_fraction", p.worker_overhead_fraction}};
}

ParallelRun parallel_from(const JsonFields& f) {
  ParallelRun p;
  p.width = f.integer("width");
  p.workers = f.string("workers");
  p.batches = f.integer("batches");
  p.trials_in_workers = f.integer("trials_in_workers");
  p.worker_overhead_s = f.number("worker_overhead_s");
  p.worker_overhead_fraction = f.number("worker_overhead_fraction");
  return p;
}

void add_optimisation(nlohmann::json& j, const OptimizationEnd& o) {
  j["seed"] = o.seed;
  j["recommended"] = o.recommended ? outcome_json(*o.recommended) : nlohmann::json(nullptr);
  j["stop_reason"] = o.stop_reason;
  j["interrupted"] = o.interrupted;
  j["resumed_trials"] = o.resumed_trials;
  j["cost_scalings"] = {{"first_trial_max_energy", nullable(o.cost_scalings.first_trial_max_energy)},
                        {"first_trial_total", nullable(o.cost_scalings.first_trial_total)}};
  if (o.parallel) j["parallel"] = parallel_json(*o.parallel);
}

// An optimisation's summary has stop_reason and seed; a rollout's has neither.
std::optional<OptimizationEnd> optimisation_from(const JsonFields& f, std::size_t omega_size) {
  if (!f.contains("stop_reason") && !f.contains("seed")) return std::nullopt;
  OptimizationEnd o;
  o.seed = f.unsigned_integer("seed");
  o.stop_reason = f.string("stop_reason");
  // Fallbacks of older summaries: "recommended" (null or absent: none), "interrupted" and
  // "resumed_trials" (from before --resume) were recorded later.
  if (const auto recommended = f.optional_object("recommended")) o.recommended = outcome_from(*recommended, omega_size);
  o.interrupted = f.optional_boolean("interrupted").value_or(false);
  o.resumed_trials = f.optional_integer("resumed_trials").value_or(0);
  const JsonFields scalings = f.object("cost_scalings");
  o.cost_scalings.first_trial_max_energy = scalings.nullable_number("first_trial_max_energy");
  o.cost_scalings.first_trial_total = scalings.nullable_number("first_trial_total");
  if (const auto parallel = f.optional_object("parallel")) o.parallel = parallel_from(*parallel);
  return o;
}

// The scenario, its files and its variables.
void read_scenario_fields(const JsonFields& f, RunSummary& s) {
  s.scenario = f.string("scenario");
  s.scenario_file = f.string("scenario_file");
  s.scene_model = f.string("scene_model");
  // Fallback of older summaries: the robot model was recorded later.
  s.robot_model = f.optional_string("robot_model").value_or("");
  s.robot_description = f.optional_string("robot_description").value_or("");
  s.omega_names = f.strings("omega_names");
  const std::size_t n = s.omega_names.size();
  s.omega_units = f.strings("omega_units");
  require_size(f, "omega_units", s.omega_units.size(), n, "one per omega_names entry");
  const JsonFields bounds = f.object("bounds");
  s.lower = bounds.numbers("lower");
  s.upper = bounds.numbers("upper");
  require_size(bounds, "lower", s.lower.size(), n, "one per omega_names entry");
  require_size(bounds, "upper", s.upper.size(), n, "one per omega_names entry");
  // A summary without a camera (as edited by hand) is one whose scenario gave no camera keys.
  if (f.has("camera")) s.camera = camera_from_json(f.json().at("camera"), f.where());
}

}  // namespace

TrialOutcome outcome_of(const TrialRecord& t) {
  return {t.trial, t.success, t.goal_error_m, t.omega, t.cost.objective, t.fell};
}

nlohmann::json to_json(const CameraSettings& c) {
  nlohmann::json j = nlohmann::json::object();
  if (c.lookat) j["lookat"] = *c.lookat;
  if (c.distance) j["distance"] = *c.distance;
  if (c.azimuth) j["azimuth"] = *c.azimuth;
  if (c.elevation) j["elevation"] = *c.elevation;
  return j;
}

CameraSettings camera_from_json(const nlohmann::json& j, const std::string& where, const std::string& path) {
  const JsonFields f(j, where, path);
  CameraSettings c;
  c.lookat = point_from(f, "lookat");
  c.distance = f.optional_number("distance");
  if (c.distance && *c.distance <= 0.0)
    throw Error(where + ": field '" + f.field_name("distance") + "' must be positive, got " + number_text(*c.distance));
  c.azimuth = f.optional_number("azimuth");
  c.elevation = f.optional_number("elevation");
  return c;
}

bool RunSummary::surrogate_expected() const { return !preset.empty() && omega_names.size() >= 2 && !nominal.success; }

nlohmann::json to_json(const RunSummary& s) {
  nlohmann::json j;
  j["scenario"] = s.scenario;
  j["scenario_file"] = s.scenario_file;
  j["scene_model"] = s.scene_model;
  j["robot_model"] = s.robot_model;
  if (!s.robot_description.empty()) j["robot_description"] = s.robot_description;
  j["omega_names"] = s.omega_names;
  j["omega_units"] = s.omega_units;
  j["bounds"] = {{"lower", s.lower}, {"upper", s.upper}};
  j["snapshot_times"] = s.snapshot_times;
  j["camera"] = to_json(s.camera);
  j["preset"] = s.preset;
  j["optimizer"] = s.optimizer;
  if (!s.trials_run_by.empty()) j["trials_run_by"] = s.trials_run_by;
  if (!s.context.empty()) j["context"] = s.context;
  if (s.experience) j["experience"] = {{"store", s.experience->store}, {"trials_learned_from", s.experience->trials_learned_from}};
  j["goal"] = nullable(s.goal);
  j["nominal"] = outcome_json(s.nominal);
  j["optimized"] = outcome_json(s.optimized);
  j["trials"] = s.trials;
  j["trials_to_success"] = nullable(s.trials_to_success);
  if (s.failed_trials) j["failed_trials"] = to_json(*s.failed_trials);
  j["confidence"] = nullable(s.confidence);
  j["converged"] = s.converged;
  j["sim_s"] = s.sim_s;
  j["rollout_wall_s"] = s.rollout_wall_s;
  j["rollout_realtime_factor"] = s.rollout_realtime_factor;
  j["wall_s"] = s.wall_s;
  if (s.optimisation) add_optimisation(j, *s.optimisation);
  if (s.already_finished) j["already_finished"] = true;
  return j;
}

RunSummary run_summary_from_json(const nlohmann::json& j, const std::string& where) {
  const JsonFields f(j, where);
  RunSummary s;
  // Bounded first: each snapshot is a rendered image.
  if (f.has("snapshot_times")) s.snapshot_times = f.numbers("snapshot_times");
  if (s.snapshot_times.size() > kMaxSnapshots)
    throw Error(where + ": field 'snapshot_times' has " + std::to_string(s.snapshot_times.size()) + " entries; at most " +
                std::to_string(kMaxSnapshots) + " (each is a rendered image)");
  read_scenario_fields(f, s);
  s.preset = f.string("preset");
  s.optimizer = f.string("optimizer");
  s.trials_run_by = f.optional_string("trials_run_by").value_or("");
  if (const std::optional<JsonFields> context = f.optional_object("context"))
    for (const auto& item : context->json().items()) s.context.emplace(item.key(), context->number(item.key()));
  if (const std::optional<JsonFields> experience = f.optional_object("experience"))
    s.experience = RunSummary::Experience{experience->string("store"), experience->integer("trials_learned_from")};
  s.goal = point_from(f, "goal");  // fallback of older summaries: absent, like null (unknown)
  const std::size_t n = s.omega_names.size();
  s.nominal = outcome_from(f.object("nominal"), n);
  s.optimized = outcome_from(f.object("optimized"), n);
  s.trials = f.integer("trials");
  if (!f.contains("trials_to_success")) throw Error(where + ": missing field 'trials_to_success'");
  s.trials_to_success = f.optional_integer("trials_to_success");
  // Fallback of older summaries: absent, unknown.
  if (f.has("failed_trials")) s.failed_trials = run_failed_trials_from_json(j.at("failed_trials"), where, "failed_trials");
  s.confidence = f.nullable_number("confidence");
  s.converged = f.boolean("converged");
  s.sim_s = f.number("sim_s");
  s.rollout_wall_s = f.number("rollout_wall_s");
  s.rollout_realtime_factor = f.number("rollout_realtime_factor");
  s.wall_s = f.number("wall_s");
  s.optimisation = optimisation_from(f, n);
  s.already_finished = f.optional_boolean("already_finished").value_or(false);
  return s;
}

RunSummary read_run_summary(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw Error(file.string() + ": not found");
  if (!std::filesystem::is_regular_file(file, ec)) throw Error(file.string() + ": is not a regular file");
  if (const std::uintmax_t bytes = std::filesystem::file_size(file, ec); !ec && bytes > kMaxSummaryBytes)
    throw Error(file.string() + ": is " + std::to_string(bytes) + " bytes, more than the " +
                std::to_string(kMaxSummaryBytes >> 20) + " MB a run's summary can be; it was not written by wbtune, or was edited");
  return run_summary_from_json(read_json_file(file), file.string());
}

void write_run_summary(const std::filesystem::path& file, const RunSummary& summary) {
  write_json_file(file, to_json(summary));
}

}  // namespace wbtune::record
