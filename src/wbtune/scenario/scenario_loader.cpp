#include "wbtune/scenario/scenario_loader.hpp"

#include "wbtune/optimizers/optimizer_registry.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/scenario/disturbance_registry.hpp"
#include "wbtune/scenario/scenario_limits.hpp"
#include "wbtune/scenario/scenario_reading.hpp"
#include "wbtune/scenario/task_registry.hpp"
#include "wbtune/io/yaml_map.hpp"
#include "wbtune/model/robot_description.hpp"
#include "wbtune/trajectory/waypoint_timing.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

namespace wbtune::scenario {

namespace fs = std::filesystem;

namespace {

std::string resolve_file(const io::YamlMap& map, const std::string& key, const fs::path& base) {
  const std::string value = map.text(key);
  fs::path path(value);
  if (path.is_relative()) path = base / path;
  path = path.lexically_normal();
  std::error_code ec;  // a name too long or a loop of links is "not found" too, never an exception
  if (const std::string what = io::not_a_regular_file(path.string()); !what.empty())
    map.fail(key, "'" + value + "' " + what + " (" + path.string() + "), expected a model file; it is not opened");
  if (!fs::is_regular_file(path, ec)) map.fail(key, "file '" + value + "' not found (looked for " + path.string() + ")");
  return path.string();
}

// An optimiser's settings block (`bo`) as JSON, for its registry entry to check. Anchors and aliases can make a small
// file describe a huge tree, or an endless one (an alias to an enclosing node): the conversion
// stops after kMaxBoNodes nodes or kMaxBoDepth levels (the settings have 2).
constexpr int kMaxBoNodes = 10000;
constexpr int kMaxBoDepth = 16;

nlohmann::json to_json(const io::YamlMap& map, const std::string& key, const YAML::Node& node, int& budget, int depth = 0) {
  if (--budget < 0) map.fail(key, "is too large (more than " + std::to_string(kMaxBoNodes) + " entries; aliases repeat theirs)");
  if (depth > kMaxBoDepth)
    map.fail(key, "is nested more than " + std::to_string(kMaxBoDepth) + " levels deep (an alias to an enclosing entry?)");
  if (node.IsMap()) {
    nlohmann::json out = nlohmann::json::object();
    io::reject_duplicate_keys(node, map.file(), "optimisation." + key);
    for (const auto& item : node) out[map.key_text(item.first)] = to_json(map, key, item.second, budget, depth + 1);
    return out;
  }
  if (node.IsSequence()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& item : node) out.push_back(to_json(map, key, item, budget, depth + 1));
    return out;
  }
  if (!node.IsScalar()) return nullptr;
  const std::string text = node.Scalar();
  if (node.Tag() == "!") return text;  // quoted: keep as text
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    // Only finite numbers are numbers ("nan", "inf" stay text for record::bo_settings_from_json to reject);
    // whole numbers without a point or exponent become integers when they fit exactly.
    if (used == text.size() && std::isfinite(value)) {
      if (text.find_first_of(".eE") == std::string::npos && std::abs(value) < 9.0e15) return static_cast<long long>(value);
      return value;
    }
  } catch (const std::exception&) {
  }
  if (text == "true") return true;
  if (text == "false") return false;
  return text;
}

// The optimiser as data (optimizers/optimizer_identity.hpp): its name, preset and every
// kind's settings block, checked now by the registry (unknown names, presets, settings).
optimizers::OptimizerChoice read_optimizer_choice(const io::YamlMap& map) {
  optimizers::OptimizerChoice choice;
  choice.name = map.text_or("optimizer", choice.name);
  if (map.has("preset")) choice.preset = map.text("preset");
  nlohmann::json blocks = nlohmann::json::object();
  for (const optimizers::OptimizerKind& kind : optimizers::optimizer_registry()) {
    if (kind.settings_key.empty() || !map.has(kind.settings_key) || blocks.contains(kind.settings_key)) continue;
    int budget = kMaxBoNodes;
    blocks[kind.settings_key] = to_json(map, kind.settings_key, map.map(kind.settings_key).node(), budget);
  }
  // Text that is not UTF-8 (a YAML key of raw bytes) is kept as replacement characters, so the
  // registry names the setting it does not know instead of the JSON library throwing.
  choice.settings = blocks.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  try {
    (void)optimizers::identify_optimizer(choice);
  } catch (const optimizers::OptimizerChoiceError& e) {
    using Part = optimizers::OptimizerChoiceError::Part;
    map.fail(e.part() == Part::name ? "optimizer" : e.part() == Part::preset ? "preset" : e.settings_key(), e.what());
  }
  return choice;
}

// One entry of `variables`: a waypoint's coordinates and/or its time.
VariableSelection read_variable(const io::YamlMap& variable) {
  VariableSelection selection;
  selection.waypoint = variable.integer("waypoint");
  if (selection.waypoint < 0) variable.fail("waypoint", "must be >= 0");
  if (variable.has("coordinates")) selection.coordinates = variable.texts("coordinates");
  for (const auto& c : selection.coordinates)
    if (c != "x" && c != "y" && c != "z") variable.fail("coordinates", "unknown coordinate '" + c + "' (expected x, y or z)");
  selection.time = variable.boolean_or("time", false);
  if (selection.coordinates.empty() && !selection.time) variable.fail("", "selects nothing: give coordinates or time: true");
  variable.reject_unknown_keys();
  return selection;
}

std::vector<VariableSelection> read_variables(const io::YamlMap& map) {
  map.limit_entries("variables", limits::kMaxVariables, "the search space grows exponentially with each variable");
  std::vector<VariableSelection> variables;
  for (const io::YamlMap& variable : map.maps("variables")) variables.push_back(read_variable(variable));
  if (variables.empty()) map.fail("variables", "must select at least one variable");
  return variables;
}

// `bounds`: the rule and its settings (time margins for min_max, half widths for box).
void read_bounds(const io::YamlMap& map, OptimizationSpec& spec) {
  const io::YamlMap bounds = map.map("bounds");
  const std::string rule = bounds.choice("rule", {"min_max", "box"});
  if (rule == "min_max") {
    spec.bounds = OptimizationSpec::Bounds::MinMax;
    spec.min_max.time_margin_start = bounds.number_or("time_margin_start", 0.0);
    spec.min_max.time_margin_end = bounds.number_or("time_margin_end", 0.0);
  } else {
    spec.bounds = OptimizationSpec::Bounds::Box;
    spec.half_widths = bounds.vector("half_widths");
    for (Eigen::Index i = 0; i < spec.half_widths.size(); ++i)
      if (!(spec.half_widths(i) > 0)) bounds.fail("half_widths", "every half width must be > 0");
    check_lengths(bounds, "half_widths", spec.half_widths);
  }
  bounds.reject_unknown_keys();
}

// `grid`: each setting overrides the default in `grid`.
void read_grid(const io::YamlMap& map, trajectory::GridResolution& grid) {
  grid.position = map.positive_or("position", grid.position);
  grid.joint = map.positive_or("joint", grid.joint);
  grid.time_steps = map.integer_or("time_steps", grid.time_steps);
  if (grid.time_steps < 2) map.fail("time_steps", "must be >= 2");
  map.reject_unknown_keys();
}

OptimizationSpec read_optimisation(const io::YamlMap& map) {
  OptimizationSpec spec;
  spec.task = map.text("task");
  if (map.has("insert_waypoints")) {
    map.limit_entries("insert_waypoints", limits::kMaxInsertedWaypoints, "each one adds optimisation variables");
    const Eigen::VectorXd times = map.vector("insert_waypoints");
    spec.insert_times.assign(times.data(), times.data() + times.size());
  }
  spec.variables = read_variables(map);
  read_bounds(map, spec);
  if (auto grid = map.map_if("grid")) read_grid(*grid, spec.grid);
  spec.max_trials = map.integer_or("max_trials", spec.max_trials);
  if (spec.max_trials > limits::kMaxTrials)
    map.fail("max_trials", std::to_string(spec.max_trials) + " is more than the limit of " + std::to_string(limits::kMaxTrials) +
                               " (as --max-trials; each BO step grows with the cube of the trials)");
  if (spec.max_trials < 1) map.fail("max_trials", "must be >= 1");
  const int seed = map.integer_or("seed", 1);
  if (seed < 0) map.fail("seed", "must be >= 0");
  spec.seed = static_cast<std::uint64_t>(seed);
  spec.optimizer = read_optimizer_choice(map);
  map.reject_unknown_keys();
  return spec;
}

}  // namespace

const TaskSpec& Scenario::task(const std::string& task_name) const {
  for (const TaskSpec& t : tasks)
    if (t.name == task_name) return t;
  throw Error(file + ": no task named '" + task_name + "' (tasks: " + joined(tasks, [](const TaskSpec& t) { return t.name; }) + ")");
}

namespace {

// The tasks, each checked, with unique names. The controller names its centre-of-mass task
// "com" and its full posture task "posture", whatever the scenario calls them: there can be
// one of each, and no other task of that name beside it.
std::vector<TaskSpec> read_tasks(const io::YamlMap& root) {
  std::vector<TaskSpec> tasks;
  std::set<std::string> names;
  root.limit_entries("tasks", limits::kMaxTasks, "each task adds rows to every control step's QP");
  std::map<std::string, std::string> internal;  // controller name -> the task's own name
  for (const io::YamlMap& task : root.maps("tasks")) {
    TaskSpec spec = read_task(task);
    if (!names.insert(spec.name).second) task.fail("name", "task name '" + spec.name + "' is used twice");
    const std::string fixed = spec.definition->controller_name();
    if (!fixed.empty() && internal.count(fixed))
      task.fail("type", "a second " + fixed + " task ('" + spec.name + "'); task '" + internal[fixed] +
                            "' is one already and the controller has only one");
    if (!fixed.empty()) internal[fixed] = spec.name;
    tasks.push_back(std::move(spec));
  }
  for (const TaskSpec& t : tasks)
    for (const auto& [fixed, owner] : internal)
      if (t.name == fixed && owner != fixed)
        throw Error(root.where("tasks") + "task '" + t.name + "' has the controller's name of the " + fixed + " task '" + owner +
                    "'; give one of them another name");

  return tasks;
}

// The termination section, after the control period it is checked against.
void read_termination(const io::YamlMap& termination, Scenario& s) {
  s.termination.goal_tolerance = termination.positive_or("goal_tolerance", s.termination.goal_tolerance);
  s.termination.time_limit = termination.positive("time_limit");
  if (s.termination.time_limit > limits::kMaxSimulatedSeconds)
    termination.fail("time_limit", number_text(s.termination.time_limit) + " s is more than the limit of " +
                                       number_text(limits::kMaxSimulatedSeconds) +
                                       " s (each simulated second writes CSV logs; a longer trial never ends in practice)");
  if (s.termination.time_limit / s.control_period > limits::kMaxControlSteps)
    termination.fail("time_limit", number_text(s.termination.time_limit) + " s at control.period " + number_text(s.control_period) +
                                       " s is " + number_text(s.termination.time_limit / s.control_period) +
                                       " control steps, more than the limit of " + number_text(limits::kMaxControlSteps));
  s.termination.fall_height = termination.positive_or("fall_height", s.termination.fall_height);
  s.termination.fall_tilt = termination.positive_or("fall_tilt", s.termination.fall_tilt);
  if (termination.has("failure_cost"))
    s.termination.failure_cost = termination.bounded("failure_cost", 1e-6, limits::kMaxCost,
                                                     "an objective the optimiser's model must still fit");
  termination.reject_unknown_keys();
}

// The robot: a robot description (model/robot_description.hpp), or `model` alone as a shorthand
// for a description that names nothing but the model file (then no description is returned).
std::optional<model::RobotDescription> read_robot_model(const io::YamlMap& robot, const fs::path& base, Scenario& s) {
  if (robot.has("description") && robot.has("model"))
    robot.fail("model", "give either robot.description or robot.model, not both (the description names its model)");
  if (!robot.has("description")) {
    s.robot_model = resolve_file(robot, "model", base);
    return std::nullopt;
  }
  s.robot_description = resolve_file(robot, "description", base);
  try {
    model::RobotDescription d = model::read_robot_description(s.robot_description);
    s.robot_model = d.model_file;
    return d;
  } catch (const Error& e) {
    robot.fail("description", e.what());
  }
}

// The robot section: robot, scene file, keyframe, contacts, friction, torque limit.
void read_robot(const io::YamlMap& robot, const fs::path& base, Scenario& s) {
  s.described_robot = read_robot_model(robot, base, s);
  const std::optional<model::RobotDescription>& d = s.described_robot;
  s.scene = resolve_file(robot, "scene", base);
  s.keyframe = robot.text_or("keyframe", "");
  // A robot described as floating, with both soles, stands on them unless told otherwise.
  const bool stands = d && d->base == model::RobotDescription::Base::Floating && !d->left_sole_frame.empty() &&
                      !d->right_sole_frame.empty();
  s.contacts = robot.choice_or("contacts", {"none", "soles"}, stands ? "soles" : "none") == "soles";
  s.friction = robot.positive_or("friction", s.friction);
  if (robot.has("torque_limit")) s.torque_limit = robot.positive("torque_limit");
  robot.reject_unknown_keys();
}

void read_cost(const io::YamlMap& cost, cost::CostOptions& options) {
  if (auto weights = cost.map_if("weights")) {
    const auto weight = [&](const char* key) {
      return weights->has(key) ? weights->bounded(key, 0.0, limits::kMaxCost, "a cost weight; the sum stays finite") : 1.0;
    };
    options.weights.tracking = weight("tracking");
    options.weights.goal = weight("goal");
    options.weights.energy = weight("energy");
    weights->reject_unknown_keys();
  }
  options.averaging = cost.choice_or("averaging", {"paper_sum", "integral"}, "paper_sum") == "integral"
                          ? cost::TimeAveraging::Integral
                          : cost::TimeAveraging::PaperSum;
  options.goal_error = cost.choice_or("goal_error", {"instantaneous", "closest_so_far"}, "instantaneous") == "closest_so_far"
                           ? cost::GoalError::ClosestSoFar
                           : cost::GoalError::Instantaneous;
  cost.reject_unknown_keys();
}

record::CameraSettings read_camera(const io::YamlMap& camera) {
  record::CameraSettings out;
  if (camera.has("lookat")) {
    const Eigen::VectorXd lookat = camera.vector("lookat", 3);
    out.lookat = std::array<double, 3>{lookat(0), lookat(1), lookat(2)};
  }
  if (camera.has("distance")) out.distance = camera.positive("distance");
  if (camera.has("azimuth")) out.azimuth = camera.number("azimuth");
  if (camera.has("elevation")) out.elevation = camera.number("elevation");
  camera.reject_unknown_keys();
  return out;
}

// The report section, after the termination (snapshots must fall within the trial).
void read_report(const io::YamlMap& report, Scenario& s) {
  if (report.has("snapshot_times")) {
    report.limit_entries("snapshot_times", limits::kMaxSnapshots, "each snapshot is a rendered image in the report");
    const Eigen::VectorXd t = report.vector("snapshot_times");
    for (Eigen::Index i = 0; i < t.size(); ++i)
      if (!(t(i) >= 0.0 && t(i) <= s.termination.time_limit))
        report.fail("snapshot_times", "time " + number_text(t(i)) + " s is outside the trial, [0, time_limit " +
                                          number_text(s.termination.time_limit) + "] s");
    s.report.snapshot_times.assign(t.data(), t.data() + t.size());
  }
  if (report.has("camera")) s.report.camera = read_camera(report.map("camera"));
  if (report.has("surrogate_dims")) {
    const Eigen::VectorXd dims = report.vector("surrogate_dims", 2);
    for (Eigen::Index i = 0; i < 2; ++i)
      if (dims(i) != std::floor(dims(i)) || dims(i) < 0 || dims(i) > 1000)
        report.fail("surrogate_dims", "expected two omega indices (whole numbers >= 0), got " + number_text(dims(i)));
    if (dims(0) == dims(1)) report.fail("surrogate_dims", "the two omega indices must differ");
    s.report.surrogate_dims = {static_cast<int>(dims(0)), static_cast<int>(dims(1))};
  }
  report.reject_unknown_keys();
}

// Everything below the top-level mapping; `base` is where relative model paths start. Sections
// are read in dependency order: tasks before what names them, the termination before the
// disturbances and snapshots that are checked against the trial's length.
Scenario read_scenario(const io::YamlMap& root, const std::string& file, const fs::path& base) {
  Scenario s;
  s.file = file;
  s.name = root.text("name");
  s.description = root.text_or("description", "");
  read_robot(root.map("robot"), base, s);
  if (auto control = root.map_if("control")) {
    if (control->has("period"))
      s.control_period = control->bounded("period", limits::kMinControlPeriod, limits::kMaxControlPeriod,
                                          "seconds between controller updates");
    control->reject_unknown_keys();
  }
  s.tasks = read_tasks(root);

  const io::YamlMap optimisation = root.map("optimisation");
  s.optimisation = read_optimisation(optimisation);
  require_trajectory_task(optimisation, "task", s.optimisation.task, s);

  const io::YamlMap termination = root.map("termination");
  s.termination.task = termination.text_or("task", s.optimisation.task);
  require_trajectory_task(termination, "task", s.termination.task, s);
  read_termination(termination, s);

  root.limit_entries("disturbances", limits::kMaxDisturbances, "each is applied at every control step");
  if (root.has("disturbances"))
    for (const io::YamlMap& d : root.maps("disturbances")) s.disturbances.add(read_disturbance(d, s));

  if (auto cost = root.map_if("cost")) read_cost(*cost, s.cost);
  if (auto report = root.map_if("report")) read_report(*report, s);
  std::vector<std::string> identity_files{s.robot_model, s.scene};
  if (!s.robot_description.empty()) identity_files.insert(identity_files.begin(), s.robot_description);
  s.context = read_context(root, YAML::Dump(root.node()), base.string(), identity_files);
  root.reject_unknown_keys();
  return s;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const io::YamlMap root = io::YamlMap::load_file(path);
  std::error_code ec;
  const fs::path absolute = fs::absolute(fs::path(path), ec);
  if (ec) throw Error(path + ": cannot resolve the path (" + ec.message() + ")");
  return read_scenario(root, absolute.lexically_normal().string(), absolute.parent_path());
}

Scenario parse_scenario(const std::string& text, const std::string& display_name, const std::string& base_dir) {
  return read_scenario(io::YamlMap::parse(text, display_name), display_name, fs::path(base_dir));
}

Scenario with_context(const Scenario& scenario, const Eigen::VectorXd& values) {
  const std::string text = text_with_context(scenario.context, values, scenario.file);
  Scenario edited = parse_scenario(text, scenario.file + " (context " + context_text(scenario.context, values) + ")",
                                   scenario.context.base_dir);
  edited.file = scenario.file;
  return edited;
}

}  // namespace wbtune::scenario
