// The per-step half of the controller must not touch the heap: task updates (the axis-subset
// tasks and the posture task) and WholeBodyFormulation::build() of every variant, once
// resize() has sized the problem for the contact set. This binary counts every malloc by
// interposing glibc's allocator entry points (Eigen and operator new both end there), so it
// is kept apart from test_control; sanitizer builds own malloc, so there the test is skipped.
#include "../common/malloc_counter.hpp"
#include "test_helpers.hpp"
#include "wbtune/control/com_task.hpp"
#include "wbtune/control/orientation_task.hpp"
#include "wbtune/control/position_task.hpp"
#include "wbtune/control/posture_task.hpp"
#include "wbtune/control/whole_body_formulation.hpp"

#include <gtest/gtest.h>

using wbtune::testing::heap_calls;

namespace wbtune::control {
namespace {

using testing::displaced;
using testing::model_path;
using testing::random_vector;

TEST(BuildAllocations, TaskUpdatesAndBuildOfEveryVariantDoNotAllocate) {
  if (!WBTUNE_COUNT_MALLOC) GTEST_SKIP() << "malloc belongs to the sanitizer in this build";
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  model::RobotData data(model);
  const Eigen::VectorXd key = model.keyframe_qpos("stand");
  std::mt19937 rng(8);
  model::set_state(model, data, displaced(model, key, random_vector(rng, model.nv(), 0.02)),
                   random_vector(rng, model.nv(), 0.2));
  model::update(model, data);

  std::vector<std::unique_ptr<Task>> tasks;
  tasks.push_back(make_full_posture_task(model, 5.0));
  tasks.push_back(std::make_unique<PositionTask>(model, "hand", "r_hand", Eigen::Vector3d(0.05, 0, 0), "xz", 70.0));
  tasks.push_back(std::make_unique<OrientationTask>(model, "hand_orientation", "r_hand", "zy", 80.0));
  tasks.push_back(std::make_unique<ComTask>(model, "xy", 50.0));
  SoleContact left(model, "left_sole", model.description().left_sole_frame);
  SoleContact right(model, "right_sole", model.description().right_sole_frame);
  const std::vector<const SoleContact*> contacts{&left, &right};
  const ControllerSettings settings;
  const Eigen::VectorXd known_force = Eigen::VectorXd::Zero(model.nv());
  struct Stage {
    WholeBodyFormulation formulation;
    qp::QpProblem problem;
  };
  std::vector<Stage> stages;
  for (const Variant variant : {Variant::Reduced, Variant::Explicit, Variant::Softened})
    stages.push_back({WholeBodyFormulation(model, variant), {}});
  for (Stage& stage : stages) stage.formulation.resize(model, contacts, settings, stage.problem);

  const long before = heap_calls.load();
  bool built = true;
  for (int repeat = 0; repeat < 3; ++repeat) {
    for (const auto& task : tasks) task->update(model, data);
    left.update(model, data);
    right.update(model, data);
    for (Stage& stage : stages)
      built = stage.formulation.build(data, tasks, contacts, settings, model.torque_lower(), model.torque_upper(),
                                      known_force, stage.problem) && built;
  }
  EXPECT_EQ(heap_calls.load() - before, 0);
  EXPECT_TRUE(built);
  EXPECT_TRUE(stages[0].problem.H.allFinite());
  // The counter does see allocations (the check above cannot pass vacuously).
  const long probe = heap_calls.load();
  const Eigen::MatrixXd fresh = stages[0].problem.H * 2.0;
  EXPECT_GT(heap_calls.load(), probe);
  EXPECT_EQ(fresh.rows(), stages[0].problem.H.rows());
}

}  // namespace
}  // namespace wbtune::control
