// The control loop calls update() and the kinematic getters every step: they must not touch
// the heap. The test binary counts every malloc (Eigen and operator new both end there) by
// interposing glibc's allocator entry points; sanitizer builds own malloc, so there the test
// is skipped.
#include "../common/malloc_counter.hpp"
#include "model_test_support.hpp"

#include "wbtune/model/dynamics.hpp"
#include "wbtune/model/kinematics.hpp"

#include <gtest/gtest.h>

using wbtune::testing::heap_calls;

namespace wbtune::model::test {
namespace {

TEST(Allocations, UpdateAndGettersDoNotAllocate) {
  if (!WBTUNE_COUNT_MALLOC) GTEST_SKIP() << "malloc belongs to the sanitizer in this build";
  const RobotModel model = RobotModel::load(data_file("floating_chain.xml"));
  RobotData data(model);
  std::mt19937 rng(37);
  Eigen::VectorXd qpos, qvel;
  random_state(model, rng, qpos, qvel);
  const Frame hand = model.frame("r_hand"), pelvis = model.frame("pelvis");
  const Eigen::Vector3d offset(0.05, 0.0, 0.0);
  Matrix6X jacobian(6, model.nv());
  Matrix3X com_jac(3, model.nv());
  Eigen::VectorXd qddot = Eigen::VectorXd::Ones(model.nv()), force(model.nv());
  double sink = 0.0;

  const long before = heap_calls.load();
  for (int repeat = 0; repeat < 3; ++repeat) {
    set_state(model, data, qpos, qvel);
    update(model, data);
    for (const Frame& frame : {hand, pelvis}) {
      sink += frame_pose(model, data, frame).position.x() + point_position(model, data, frame, offset).y();
      frame_jacobian(model, data, frame, offset, jacobian);
      sink += frame_velocity(model, data, frame, offset)[0] + frame_drift(model, data, frame, offset)[1];
    }
    com_jacobian(model, data, com_jac);
    sink += com_position(model, data).z() + com_velocity(model, data).x() + com_drift(model, data).y();
    inverse_dynamics(model, data, qddot, force);
    sink += jacobian(0, 0) + com_jac(0, 0) + force[0];
  }
  EXPECT_EQ(heap_calls.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter does see allocations (the check above cannot pass vacuously).
  const long probe = heap_calls.load();
  Eigen::VectorXd fresh = nonlinear_forces(data);
  EXPECT_GT(heap_calls.load(), probe);
  EXPECT_EQ(fresh.size(), model.nv());
}

}  // namespace
}  // namespace wbtune::model::test
