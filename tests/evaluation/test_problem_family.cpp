// Problem families: deterministic for a seed, each parameter within its range, instance k the
// same whatever the count, and only the family's parameters differ from the base scenario.
#include "../common/expect_error.hpp"
#include "wbtune/scenario/disturbances/actuator_fault.hpp"
#include "wbtune/scenario/disturbances/model_error.hpp"
#include "wbtune/scenario/disturbances/obstacle.hpp"
#include "wbtune/scenario/disturbances/push.hpp"
#include "wbtune/scenario/disturbances/payload.hpp"
#include "wbtune/evaluation/problem_family.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <set>

namespace wbtune::evaluation {
namespace {

scenario::Scenario base(Family family) { return scenario::load_scenario(default_family_scenario(family)); }

TEST(ProblemFamily, ObstacleInstancesAreDeterministicAndWithinTheRanges) {
  const scenario::Scenario obstacle = base(Family::obstacle);
  const std::vector<ProblemInstance> a = generate_instances(Family::obstacle, obstacle, 7, 20);
  const std::vector<ProblemInstance> b = generate_instances(Family::obstacle, obstacle, 7, 20);
  ASSERT_EQ(a.size(), 20u);
  std::set<double> heights;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].index, static_cast<int>(k));
    EXPECT_EQ(a[k].parameters, b[k].parameters);
    const scenario::ObstacleSpec& plate = *a[k].scenario.disturbances.of_type<scenario::ObstacleSpec>().at(0);
    EXPECT_GE(plate.offset.z(), 0.08);
    EXPECT_LE(plate.offset.z(), 0.16);
    EXPECT_GE(plate.time, 0.8);
    EXPECT_LE(plate.time, 1.2);
    EXPECT_DOUBLE_EQ(a[k].parameters.number("plate_height_m"), plate.offset.z());
    EXPECT_DOUBLE_EQ(a[k].parameters.number("plate_time_s"), plate.time);
    // Everything else is the base scenario's.
    EXPECT_EQ(plate.offset.x(), obstacle.disturbances.of_type<scenario::ObstacleSpec>()[0]->offset.x());
    EXPECT_EQ(plate.body, obstacle.disturbances.of_type<scenario::ObstacleSpec>()[0]->body);
    EXPECT_EQ(a[k].scenario.file, obstacle.file);
    EXPECT_EQ(a[k].scenario.name, obstacle.name + "#" + std::to_string(k));
    heights.insert(plate.offset.z());
  }
  EXPECT_EQ(heights.size(), a.size());  // drawn, not repeated
  // Spread over the range, not bunched (20 uniform draws span most of it).
  EXPECT_LT(*heights.begin(), 0.10);
  EXPECT_GT(*heights.rbegin(), 0.14);
}

TEST(ProblemFamily, EarlyObstacleInstancesPutThePlateSoonerAndHigher) {
  const scenario::Scenario obstacle = base(Family::obstacle_early);
  EXPECT_EQ(family_name(Family::obstacle_early), "obstacle_early");
  EXPECT_EQ(family_from_name("obstacle_early"), Family::obstacle_early);
  const std::vector<ProblemInstance> a = generate_instances(Family::obstacle_early, obstacle, 7, 20);
  std::set<double> times;
  for (const ProblemInstance& instance : a) {
    EXPECT_EQ(instance.family, Family::obstacle_early);
    const scenario::ObstacleSpec& plate = *instance.scenario.disturbances.of_type<scenario::ObstacleSpec>().at(0);
    EXPECT_GE(plate.offset.z(), 0.12);
    EXPECT_LE(plate.offset.z(), 0.16);
    EXPECT_GE(plate.time, 0.5);
    EXPECT_LE(plate.time, 0.7);
    EXPECT_DOUBLE_EQ(instance.parameters.number("plate_time_s"), plate.time);
    times.insert(plate.time);
  }
  EXPECT_LT(*times.begin(), 0.55);
  EXPECT_GT(*times.rbegin(), 0.65);
  // The same draws as the obstacle family's, mapped to the other ranges: not the same instances.
  EXPECT_NE(a[0].parameters, generate_instances(Family::obstacle, obstacle, 7, 1)[0].parameters);
}

TEST(ProblemFamily, InstanceKIsTheSameWhateverTheCountAndTheSeedMatters) {
  const scenario::Scenario obstacle = base(Family::obstacle);
  const std::vector<ProblemInstance> few = generate_instances(Family::obstacle, obstacle, 3, 2);
  const std::vector<ProblemInstance> many = generate_instances(Family::obstacle, obstacle, 3, 12);
  EXPECT_EQ(few[1].parameters, many[1].parameters);
  const std::vector<ProblemInstance> other = generate_instances(Family::obstacle, obstacle, 4, 2);
  EXPECT_NE(few[0].parameters, other[0].parameters);
}

TEST(ProblemFamily, WeightInstancesMoveTheTargetAndSetTheMass) {
  const scenario::Scenario weight = base(Family::weight);
  const std::vector<ProblemInstance> instances = generate_instances(Family::weight, weight, 11, 15);
  const auto& task = [](const scenario::Scenario& s) -> const scenario::TaskSpec& { return s.task(s.optimisation.task); };
  const Eigen::MatrixXd& base_points = task(weight).trajectory->points;
  for (const ProblemInstance& instance : instances) {
    const double mass = instance.scenario.disturbances.of_type<scenario::PayloadSpec>().at(0)->mass;
    EXPECT_GE(mass, 0.8);
    EXPECT_LE(mass, 1.5);
    EXPECT_DOUBLE_EQ(instance.parameters.number("payload_mass_kg"), mass);
    const Eigen::MatrixXd& points = task(instance.scenario).trajectory->points;
    ASSERT_EQ(points.rows(), base_points.rows());
    // Only the last waypoint moved, by at most 3 cm per axis, as the parameters say.
    EXPECT_EQ(points.topRows(points.rows() - 1), base_points.topRows(base_points.rows() - 1));
    const Eigen::RowVector3d moved = points.bottomRows(1) - base_points.bottomRows(1);
    EXPECT_LE(moved.cwiseAbs().maxCoeff(), 0.03 + 1e-15);
    EXPECT_GT(moved.cwiseAbs().maxCoeff(), 0.0);
    const std::vector<double> offset = instance.parameters.numbers("target_offset_m");
    for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(moved(axis), offset[static_cast<std::size_t>(axis)], 1e-15);
  }
}

TEST(ProblemFamily, MissingPiecesAreErrorsNamingTheScenario) {
  scenario::Scenario no_plate = base(Family::obstacle);
  no_plate.disturbances.remove_type<scenario::ObstacleSpec>();
  expect_error_mentioning([&] { generate_instances(Family::obstacle, no_plate, 1, 1); },
                          {"obstacle_avoidance.yaml", "exactly one obstacle"});
  scenario::Scenario no_payload = base(Family::weight);
  no_payload.disturbances.remove_type<scenario::PayloadSpec>();
  expect_error_mentioning([&] { generate_instances(Family::weight, no_payload, 1, 1); }, {"heavy_weight.yaml", "payload"});
  expect_error_mentioning([&] { generate_instances(Family::weight, base(Family::weight), 1, 0); }, {"--instances", "0"});
  expect_error_mentioning([] { family_from_name("stairs"); }, {"--family", "'stairs'", "obstacle, obstacle_early, weight, push, model_error, actuator, course"});
  expect_error_mentioning([&] { generate_instances(Family::obstacle_early, no_plate, 1, 1); },
                          {"obstacle_avoidance.yaml", "obstacle_early family", "exactly one obstacle"});
}

TEST(ProblemFamily, DisturbanceFamiliesDrawTheirParameterWithinTheRangesAndEditOnlyIt) {
  const FamilyRanges r;
  for (const Family family : {Family::push, Family::model_error, Family::actuator}) {
    const scenario::Scenario base = scenario::load_scenario(default_family_scenario(family));
    const auto instances = generate_instances(family, base, 7, 6);
    const auto again = generate_instances(family, base, 7, 6);
    std::set<double> drawn;
    for (std::size_t k = 0; k < instances.size(); ++k) {
      const scenario::Scenario& s = instances[k].scenario;
      EXPECT_EQ(instances[k].parameters, again[k].parameters);
      ASSERT_EQ(s.disturbances.size(), base.disturbances.size());
      if (family == Family::push) {
        const scenario::PushSpec& push = *s.disturbances.of_type<scenario::PushSpec>().at(0);
        const scenario::PushSpec& shipped = *base.disturbances.of_type<scenario::PushSpec>().at(0);
        EXPECT_GE(push.force.norm(), r.push_force_min - 1e-12);
        EXPECT_LE(push.force.norm(), r.push_force_max + 1e-12);
        EXPECT_NEAR(push.force.normalized().dot(shipped.force.normalized()), 1.0, 1e-12);  // direction kept
        EXPECT_GE(push.time, r.push_time_min);
        EXPECT_LE(push.time, r.push_time_max);
        EXPECT_GE(push.time + push.duration, base.termination.time_limit - 1e-9);  // lasts to the end
        drawn.insert(push.force.norm());
      } else if (family == Family::model_error) {
        const double scale = s.disturbances.of_type<scenario::ModelErrorSpec>().at(0)->mass_scale;
        EXPECT_GE(scale, r.mass_scale_min);
        EXPECT_LE(scale, r.mass_scale_max);
        EXPECT_EQ(s.disturbances.of_type<scenario::ModelErrorSpec>().at(0)->inertia_scale, scale);
        drawn.insert(scale);
      } else {
        const double scale = s.disturbances.of_type<scenario::ActuatorFaultSpec>().at(0)->torque_scale;
        EXPECT_GE(scale, r.torque_scale_min);
        EXPECT_LE(scale, r.torque_scale_max);
        drawn.insert(scale);
      }
      // The base scenario is untouched (the copy is deep).
      EXPECT_EQ(base.disturbances.all().at(0)->type(), s.disturbances.all().at(0)->type());
    }
    EXPECT_EQ(drawn.size(), instances.size()) << family_name(family);
    EXPECT_EQ(family_from_name(family_name(family)), family);
  }
  const scenario::Scenario shipped = scenario::load_scenario(default_family_scenario(Family::model_error));
  EXPECT_EQ(shipped.disturbances.of_type<scenario::ModelErrorSpec>().at(0)->mass_scale, 1.5);
}

TEST(ProblemFamily, DisturbanceFamilyWithoutItsDisturbanceIsAnErrorNamingTheScenario) {
  const scenario::Scenario obstacle = scenario::load_scenario(default_family_scenario(Family::obstacle));
  for (const Family family : {Family::push, Family::model_error, Family::actuator})
    expect_error_mentioning([&] { generate_instances(family, obstacle, 1, 1); },
                            {"obstacle_avoidance.yaml", "the " + family_name(family) + " family needs exactly one"});
}

TEST(ProblemFamily, CourseInstancesMoveBothPlatesAndCarryTheWeaveAsTheirWitness) {
  const scenario::Scenario shipped = base(Family::course);
  const std::vector<ProblemInstance> instances = generate_instances(Family::course, shipped, 3, 6);
  const FamilyRanges r;
  for (const ProblemInstance& instance : instances) {
    const auto plates = instance.scenario.disturbances.of_type<scenario::ObstacleSpec>();
    ASSERT_EQ(plates.size(), 2u);
    const double low = instance.parameters.number("low_plate_height_m");
    const double high = instance.parameters.number("high_plate_height_m");
    EXPECT_EQ(plates[0]->offset.z(), low);
    EXPECT_EQ(plates[1]->offset.z(), high);
    EXPECT_GE(low, r.low_plate_height_min);
    EXPECT_LE(low, r.low_plate_height_max);
    EXPECT_GE(high, r.high_plate_height_min);
    EXPECT_LE(high, r.high_plate_height_max);
    // Only the heights change: the plates' sides and times are the shipped ones.
    EXPECT_EQ(plates[0]->offset.y(), 0.11);
    EXPECT_EQ(plates[1]->offset.y(), -0.22);
    ASSERT_EQ(instance.witnesses.size(), 1u);
    const Eigen::VectorXd& w = instance.witnesses.front();
    ASSERT_EQ(w.size(), 12);
    EXPECT_NEAR(w[6], 0.5 * (low + high) + 0.01, 1e-15);  // z'2: between the plates
    EXPECT_EQ(w[1], -0.15);                               // y': out
    EXPECT_EQ(w[9], 0.05);                                // y'3: back in
  }
  scenario::Scenario one_plate = shipped;
  one_plate.disturbances.remove_type<scenario::ObstacleSpec>();
  expect_error_mentioning([&] { generate_instances(Family::course, one_plate, 1, 1); },
                          {"obstacle_course.yaml", "two obstacle disturbances"});
}

}  // namespace
}  // namespace wbtune::evaluation

namespace wbtune::evaluation {
namespace {

// Every instance carries its context (scenario/scenario_context.hpp), and writing those values
// into the base file (with_context) gives the instance's disturbance: what the experience store
// records as the context is what the trial ran in.
TEST(ProblemFamily, InstancesCarryTheirContextAndTheFileWithItIsTheSameInstance) {
  for (const Family family : {Family::obstacle, Family::obstacle_early, Family::weight, Family::push, Family::model_error,
                              Family::actuator, Family::course}) {
    const scenario::Scenario shipped = base(family);
    for (const ProblemInstance& instance : generate_instances(family, shipped, 5, 3)) {
      const scenario::ScenarioContext& c = instance.scenario.context;
      ASSERT_TRUE(c.declared()) << family_name(family);
      EXPECT_EQ(c.identity, shipped.context.identity);
      EXPECT_NE(c.values, shipped.context.values) << family_name(family) << " #" << instance.index;
      const scenario::Scenario written = scenario::with_context(shipped, c.values);
      const auto& d = written.disturbances;
      const auto& e = instance.scenario.disturbances;
      for (std::size_t k = 0; k < d.of_type<scenario::ObstacleSpec>().size(); ++k) {
        EXPECT_EQ(d.of_type<scenario::ObstacleSpec>()[k]->offset, e.of_type<scenario::ObstacleSpec>()[k]->offset);
        EXPECT_EQ(d.of_type<scenario::ObstacleSpec>()[k]->time, e.of_type<scenario::ObstacleSpec>()[k]->time);
      }
      if (!d.of_type<scenario::PayloadSpec>().empty()) {
        EXPECT_EQ(d.of_type<scenario::PayloadSpec>().front()->mass, e.of_type<scenario::PayloadSpec>().front()->mass);
        const auto& target = [](const scenario::Scenario& s) { return s.task(s.optimisation.task).trajectory->points; };
        EXPECT_EQ(target(written).row(2), target(instance.scenario).row(2));
      }
      if (!d.of_type<scenario::PushSpec>().empty()) {
        EXPECT_TRUE(d.of_type<scenario::PushSpec>().front()->force.isApprox(e.of_type<scenario::PushSpec>().front()->force, 1e-15));
        EXPECT_EQ(d.of_type<scenario::PushSpec>().front()->time, e.of_type<scenario::PushSpec>().front()->time);
      }
      if (!d.of_type<scenario::ModelErrorSpec>().empty()) {
        EXPECT_EQ(d.of_type<scenario::ModelErrorSpec>().front()->mass_scale, e.of_type<scenario::ModelErrorSpec>().front()->mass_scale);
        EXPECT_EQ(d.of_type<scenario::ModelErrorSpec>().front()->inertia_scale, e.of_type<scenario::ModelErrorSpec>().front()->inertia_scale);
      }
      if (!d.of_type<scenario::ActuatorFaultSpec>().empty()) {
        EXPECT_EQ(d.of_type<scenario::ActuatorFaultSpec>().front()->torque_scale,
                  e.of_type<scenario::ActuatorFaultSpec>().front()->torque_scale);
      }
    }
  }
}

}  // namespace
}  // namespace wbtune::evaluation
