#include "wbtune/evaluation/problem_family.hpp"

#include "wbtune/bo/random.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/scenario/disturbances/obstacle.hpp"
#include "wbtune/scenario/disturbances/payload.hpp"

#include <algorithm>

namespace wbtune::evaluation {

namespace {

// SplitMix64 finaliser: decorrelates the streams of neighbouring (seed, index) pairs.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t instance_seed(std::uint64_t seed, int index) { return mix(mix(seed) ^ static_cast<std::uint64_t>(index)); }

ProblemInstance obstacle_instance(const scenario::Scenario& base, int index, bo::Random& random, const FamilyRanges& r) {
  const std::size_t obstacles = base.disturbances.of_type<scenario::ObstacleSpec>().size();
  if (obstacles != 1)
    throw Error(base.file + ": the obstacle family needs exactly one obstacle disturbance, the scenario has " +
                std::to_string(obstacles));
  ProblemInstance instance;
  instance.index = index;
  instance.family = Family::obstacle;
  instance.scenario = base;
  scenario::ObstacleSpec& plate = *instance.scenario.disturbances.of_type<scenario::ObstacleSpec>().front();
  plate.offset.z() = random.uniform(r.plate_height_min, r.plate_height_max);
  plate.time = random.uniform(r.plate_time_min, r.plate_time_max);
  instance.parameters = {{"plate_height_m", plate.offset.z()}, {"plate_time_s", plate.time}};
  return instance;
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
  instance.parameters = {{"payload_mass_kg", payload.mass},
                         {"target_offset_m", {offset.x(), offset.y(), offset.z()}},
                         {"target_m", {target.x(), target.y(), target.z()}}};
  return instance;
}

}  // namespace

Family family_from_name(const std::string& name) {
  if (name == "obstacle") return Family::obstacle;
  if (name == "weight") return Family::weight;
  throw Error("--family '" + name + "' is unknown; expected obstacle or weight");
}

std::string family_name(Family family) { return family == Family::obstacle ? "obstacle" : "weight"; }

std::string default_family_scenario(Family family) {
  return std::string(WBTUNE_SOURCE_DIR) + (family == Family::obstacle ? "/scenarios/obstacle_avoidance.yaml" : "/scenarios/heavy_weight.yaml");
}

std::vector<ProblemInstance> generate_instances(Family family, const scenario::Scenario& base, std::uint64_t seed, int count,
                                                const FamilyRanges& ranges) {
  if (count < 1) throw Error("--instances must be >= 1, got " + std::to_string(count));
  std::vector<ProblemInstance> instances;
  for (int k = 0; k < count; ++k) {
    bo::Random random(instance_seed(seed, k));
    instances.push_back(family == Family::obstacle ? obstacle_instance(base, k, random, ranges)
                                                   : weight_instance(base, k, random, ranges));
    instances.back().scenario.name = base.name + "#" + std::to_string(k);
  }
  return instances;
}

}  // namespace wbtune::evaluation
