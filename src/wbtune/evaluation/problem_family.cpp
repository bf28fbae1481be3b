#include "wbtune/evaluation/problem_family.hpp"

#include "wbtune/bo/random.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/evaluation/seed_mix.hpp"
#include "wbtune/scenario/disturbances/actuator_fault.hpp"
#include "wbtune/scenario/disturbances/model_error.hpp"
#include "wbtune/scenario/disturbances/obstacle.hpp"
#include "wbtune/scenario/disturbances/payload.hpp"
#include "wbtune/scenario/disturbances/push.hpp"

#include <algorithm>

namespace wbtune::evaluation {

namespace {

std::uint64_t instance_seed(std::uint64_t seed, int index) { return mix64(mix64(seed) ^ static_cast<std::uint64_t>(index)); }

// The instance's context values (scenario/scenario_context.hpp), by the names the family gives
// what it drew; nothing for a base scenario that declares no context. Its declared names must be
// the family's, and each value within its declared range.
void fill_context(ProblemInstance& instance, const std::vector<std::pair<std::string, double>>& drawn) {
  scenario::ScenarioContext& context = instance.scenario.context;
  if (!context.declared()) return;
  std::vector<std::string> names;
  for (const auto& [name, value] : drawn) names.push_back(name);
  if (context.entries.size() != drawn.size())
    throw Error(instance.scenario.file + ": the " + family_name(instance.family) + " family fills the context " + joined(names) +
                "; the scenario declares " + joined(context.names()));
  for (const auto& [name, value] : drawn) {
    const scenario::ContextEntry& entry = context.entries[static_cast<std::size_t>(context.index(name))];
    if (value < entry.low || value > entry.high)
      throw Error(entry.where + ": " + name + ": the " + family_name(instance.family) + " family drew " + number_text(value) +
                  ", outside the declared range [" + number_text(entry.low) + ", " + number_text(entry.high) + "]");
    context.values(context.index(name)) = value;
  }
}

// The scenario's one plate moved to a height and an appearance time drawn from `ranges`.
ProblemInstance plate_instance(const scenario::Scenario& base, int index, Family family, bo::Random& random,
                               const PlateRanges& ranges) {
  const std::size_t obstacles = base.disturbances.of_type<scenario::ObstacleSpec>().size();
  if (obstacles != 1)
    throw Error(base.file + ": the " + family_name(family) + " family needs exactly one obstacle disturbance, the scenario has " +
                std::to_string(obstacles));
  ProblemInstance instance;
  instance.index = index;
  instance.family = family;
  instance.scenario = base;
  scenario::ObstacleSpec& plate = *instance.scenario.disturbances.of_type<scenario::ObstacleSpec>().front();
  plate.offset.z() = random.uniform(ranges.height_min, ranges.height_max);
  plate.time = random.uniform(ranges.time_min, ranges.time_max);
  instance.parameters.values = {{"plate_height_m", plate.offset.z()}, {"plate_time_s", plate.time}};
  fill_context(instance, {{"plate_height_m", plate.offset.z()}, {"plate_time_s", plate.time}});
  return instance;
}

ProblemInstance obstacle_instance(const scenario::Scenario& base, int index, bo::Random& random, const FamilyRanges& r) {
  return plate_instance(base, index, Family::obstacle, random, r.plate);
}

ProblemInstance obstacle_early_instance(const scenario::Scenario& base, int index, bo::Random& random, const FamilyRanges& r) {
  return plate_instance(base, index, Family::obstacle_early, random, r.early_plate);
}

ProblemInstance weight_instance(const scenario::Scenario& base, int index, bo::Random& random, const FamilyRanges& r) {
  if (base.disturbances.of_type<scenario::PayloadSpec>().empty()) throw Error(base.file + ": the weight family needs a payload disturbance, the scenario has none");
  const auto task = std::find_if(base.tasks.begin(), base.tasks.end(),
                                 [&](const scenario::TaskSpec& t) { return t.name == base.optimisation.task; });
  if (task == base.tasks.end() || !task->trajectory || task->trajectory->points.rows() < 2)
    throw Error(base.file + ": the weight family moves the last waypoint of the optimised task '" + base.optimisation.task +
                "', which has no trajectory of at least two waypoints");
  ProblemInstance instance;
  instance.index = index;
  instance.family = Family::weight;
  instance.scenario = base;
  scenario::PayloadSpec& payload = *instance.scenario.disturbances.of_type<scenario::PayloadSpec>().front();
  payload.mass = random.uniform(r.mass_min, r.mass_max);
  Eigen::Vector3d offset;
  for (int axis = 0; axis < 3; ++axis) offset(axis) = random.uniform(-r.target_offset, r.target_offset);
  scenario::TaskSpec& edited = *std::find_if(instance.scenario.tasks.begin(), instance.scenario.tasks.end(),
                                             [&](const scenario::TaskSpec& t) { return t.name == base.optimisation.task; });
  Eigen::MatrixXd& points = edited.trajectory->points;
  points.row(points.rows() - 1) += offset.transpose();
  const Eigen::Vector3d target = points.row(points.rows() - 1).transpose();
  instance.parameters.values = {{"payload_mass_kg", payload.mass},
                                {"target_offset_m", std::vector<double>{offset.x(), offset.y(), offset.z()}},
                                {"target_m", std::vector<double>{target.x(), target.y(), target.z()}}};
  fill_context(instance, {{"payload_mass_kg", payload.mass}, {"target_x_m", target.x()}, {"target_y_m", target.y()}, {"target_z_m", target.z()}});
  return instance;
}

// The one disturbance of type T that a family edits, in the instance's copy of the scenario.
template <class T>
T& only_disturbance(ProblemInstance& instance, const std::string& family, const std::string& type) {
  const auto found = instance.scenario.disturbances.of_type<T>();
  if (found.size() != 1)
    throw Error(instance.scenario.file + ": the " + family + " family needs exactly one " + type + " disturbance, the scenario has " +
                std::to_string(found.size()));
  return *found.front();
}

ProblemInstance blank_instance(const scenario::Scenario& base, int index, Family family) {
  ProblemInstance instance;
  instance.index = index;
  instance.family = family;
  instance.scenario = base;
  return instance;
}

ProblemInstance push_instance(const scenario::Scenario& base, int index, bo::Random& random, const FamilyRanges& r) {
  ProblemInstance instance = blank_instance(base, index, Family::push);
  scenario::PushSpec& push = only_disturbance<scenario::PushSpec>(instance, "push", "push");
  if (!(push.force.norm() > 0.0)) throw Error(base.file + ": the push family scales the push's force, which is zero");
  const double force = random.uniform(r.push_force_min, r.push_force_max);
  push.force *= force / push.force.norm();
  push.time = random.uniform(r.push_time_min, r.push_time_max);
  push.duration = std::max(push.duration, base.termination.time_limit - push.time);  // to the end, as shipped
  instance.parameters.values = {{"push_force_n", force}, {"push_time_s", push.time}};
  fill_context(instance, {{"push_force_n", force}, {"push_time_s", push.time}});
  return instance;
}

ProblemInstance model_error_instance(const scenario::Scenario& base, int index, bo::Random& random, const FamilyRanges& r) {
  ProblemInstance instance = blank_instance(base, index, Family::model_error);
  scenario::ModelErrorSpec& error = only_disturbance<scenario::ModelErrorSpec>(instance, "model_error", "model_error");
  if (error.bodies.empty()) throw Error(base.file + ": the model_error family scales body masses; the model error names no body");
  error.mass_scale = random.uniform(r.mass_scale_min, r.mass_scale_max);
  error.inertia_scale = error.mass_scale;
  instance.parameters.values = {{"mass_scale", error.mass_scale}};
  fill_context(instance, {{"mass_scale", error.mass_scale}});
  return instance;
}

ProblemInstance actuator_instance(const scenario::Scenario& base, int index, bo::Random& random, const FamilyRanges& r) {
  ProblemInstance instance = blank_instance(base, index, Family::actuator);
  scenario::ActuatorFaultSpec& fault = only_disturbance<scenario::ActuatorFaultSpec>(instance, "actuator", "actuator");
  fault.torque_scale = random.uniform(r.torque_scale_min, r.torque_scale_max);
  instance.parameters.values = {{"torque_scale", fault.torque_scale}};
  fill_context(instance, {{"torque_scale", fault.torque_scale}});
  return instance;
}

// The course family: the scenario's two plates (low first, as shipped) raised or lowered, and
// the weave between them as the witness: out (y -0.15 m) and under the low plate's edge by
// 0.75 s, up to 1 cm above the middle between the plates by 1.5 s, back in (y +0.05 m) by
// 2.25 s, x unchanged. It needs the shipped layout of omega: three waypoints x [x, y, z, t].
ProblemInstance course_instance(const scenario::Scenario& base, int index, bo::Random& random, const FamilyRanges& r) {
  ProblemInstance instance = blank_instance(base, index, Family::course);
  const auto plates = instance.scenario.disturbances.of_type<scenario::ObstacleSpec>();
  const scenario::OptimizationSpec& o = base.optimisation;
  const bool layout = o.insert_times.size() == 3 && o.variables.size() == 3 &&
                      std::all_of(o.variables.begin(), o.variables.end(), [](const scenario::VariableSelection& v) {
                        return v.time && v.coordinates == std::vector<std::string>{"x", "y", "z"};
                      });
  if (plates.size() != 2 || !layout)
    throw Error(base.file + ": the course family needs two obstacle disturbances (the low plate first) and three inserted "
                "waypoints optimised in x, y, z and time, as scenarios/obstacle_course.yaml");
  scenario::ObstacleSpec& low = *plates[0];
  scenario::ObstacleSpec& high = *plates[1];
  low.offset.z() = random.uniform(r.low_plate_height_min, r.low_plate_height_max);
  high.offset.z() = random.uniform(r.high_plate_height_min, r.high_plate_height_max);
  instance.parameters.values = {{"low_plate_height_m", low.offset.z()}, {"high_plate_height_m", high.offset.z()}};
  fill_context(instance, {{"low_plate_height_m", low.offset.z()}, {"high_plate_height_m", high.offset.z()}});
  const double between = 0.5 * (low.offset.z() + high.offset.z()) + 0.01;
  const std::vector<double>& t = o.insert_times;
  Eigen::VectorXd weave(12);
  weave << 0.0, -0.15, 0.03, t[0], 0.0, -0.15, between, t[1], 0.0, 0.05, between, t[2];
  instance.witnesses.push_back(weave);
  return instance;
}

using InstanceGenerator = ProblemInstance (*)(const scenario::Scenario&, int, bo::Random&, const FamilyRanges&);

struct FamilyDefinition {
  Family family;
  const char* name;
  const char* scenario;  // under scenarios/
  int check_levels;      // 5^2 points for 2 variables, 3^4 for 4; 0: the instances carry witnesses
  InstanceGenerator generate;
};

// The one list of families.
const std::vector<FamilyDefinition>& families() {
  static const std::vector<FamilyDefinition> table{
      {Family::obstacle, "obstacle", "obstacle_avoidance.yaml", 5, obstacle_instance},
      {Family::obstacle_early, "obstacle_early", "obstacle_avoidance.yaml", 5, obstacle_early_instance},
      {Family::weight, "weight", "heavy_weight.yaml", 3, weight_instance},
      {Family::push, "push", "push_reach.yaml", 3, push_instance},
      {Family::model_error, "model_error", "model_error_reach.yaml", 3, model_error_instance},
      {Family::actuator, "actuator", "weak_arm_reach.yaml", 3, actuator_instance},
      {Family::course, "course", "obstacle_course.yaml", 0, course_instance},
  };
  return table;
}

const FamilyDefinition& definition(Family family) {
  for (const FamilyDefinition& d : families())
    if (d.family == family) return d;
  throw Error("problem family " + std::to_string(static_cast<int>(family)) + " is not registered");
}

}  // namespace

std::vector<std::string> family_names() {
  std::vector<std::string> names;
  for (const FamilyDefinition& d : families()) names.emplace_back(d.name);
  return names;
}

Family family_from_name(const std::string& name) {
  for (const FamilyDefinition& d : families())
    if (name == d.name) return d.family;
  throw Error("--family '" + name + "' is unknown; expected one of " + joined(family_names()));
}

std::string family_name(Family family) { return definition(family).name; }

std::string default_family_scenario(Family family) {
  return std::string(WBTUNE_SOURCE_DIR) + "/scenarios/" + definition(family).scenario;
}

int family_check_levels(Family family) { return definition(family).check_levels; }

std::vector<ProblemInstance> generate_instances(Family family, const scenario::Scenario& base, std::uint64_t seed, int count,
                                                const FamilyRanges& ranges) {
  if (count < 1) throw Error("--instances must be >= 1, got " + std::to_string(count));
  std::vector<ProblemInstance> instances;
  for (int k = 0; k < count; ++k) {
    bo::Random random(instance_seed(seed, k));
    instances.push_back(definition(family).generate(base, k, random, ranges));
    instances.back().scenario.name = base.name + "#" + std::to_string(k);
  }
  return instances;
}

}  // namespace wbtune::evaluation
