// Contact polygons: SoleContact accepts any polygon of >= 3 finite points on the sole plane
// that spans an area, and rejects the others naming the contact, the point and its value;
// add_sole_contacts() uses the description's polygons and the defaults where it has none.
#include "../common/expect_error.hpp"
#include "test_helpers.hpp"
#include "wbtune/control/sole_contact.hpp"
#include "wbtune/control/whole_body_controller.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace wbtune::control {
namespace {

using testing::data_path;
using testing::model_path;

TEST(SoleContact, RejectsPolygonsThatAreNotAFlatArea) {
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  const auto construct = [&](std::vector<Eigen::Vector3d> points) {
    return [&model, points] { SoleContact contact(model, "left_sole", "l_sole", points); };
  };
  expect_error_mentioning(construct({{0, 0, 0}, {0.05, 0, 0}}), {"left_sole", "2 contact points", "at least 3"});
  expect_error_mentioning(construct({{0, 0, 0}, {0.05, 0, 0}, {0, std::numeric_limits<double>::quiet_NaN(), 0}}),
                          {"left_sole", "point 2", "not finite"});
  expect_error_mentioning(construct({{0, 0, 0}, {0.05, 0, 0}, {0.05, 0.02, 0}, {0, 0.02, 0.003}}),
                          {"left_sole", "point 3 (0, 0.02, 0.003)", "off the sole plane", "z = 0.003"});
  expect_error_mentioning(construct({{0, 0, 0}, {0.02, 0.01, 0}, {0.06, 0.03, 0}, {0.04, 0.02, 0}}),
                          {"left_sole", "span no area", "point 0 (0, 0, 0)", "point 2 (0.06, 0.03, 0)"});
  expect_error_mentioning(construct({{0.01, 0, 0}, {0.01, 0, 0}, {0.01, 0, 0}}), {"left_sole", "span no area"});
  // Within the plane tolerance, and any shape that spans an area, is accepted.
  EXPECT_NO_THROW(SoleContact(model, "s", "l_sole", {{0, 0, 1e-7}, {0.05, 0, 0}, {0, 0.001, 0}}));
  SoleContact pentagon(model, "s", "l_sole", {{0, 0, 0}, {0.05, 0, 0}, {0.06, 0.02, 0}, {0.03, 0.04, 0}, {-0.01, 0.02, 0}});
  EXPECT_EQ(pentagon.point_count(), 5);
}

TEST(SoleContact, SoleContactsTakeTheDescriptionsPolygons) {
  const model::RobotModel model = model::RobotModel::load_description(model_path("strider_floating.robot.yaml"));
  ASSERT_EQ(model.description().left_sole_points.size(), 6u);  // a hexagon
  WholeBodyController controller(model);
  controller.add_sole_contacts();
  ASSERT_EQ(controller.contacts().size(), 2u);
  EXPECT_EQ(controller.contacts()[0]->points(), model.description().left_sole_points);
  EXPECT_EQ(controller.contacts()[1]->points(), model.description().right_sole_points);
  EXPECT_EQ(controller.contacts()[0]->frame().name, "left_foot_sole");
}

TEST(SoleContact, SoleContactsTakeTheDefaultPolygonWhenTheDescriptionHasNone) {
  const model::RobotModel model = model::RobotModel::load_description(data_path("legs_5_7.robot.yaml"));
  ASSERT_TRUE(model.description().left_sole_points.empty());
  WholeBodyController controller(model);
  controller.add_sole_contacts();
  ASSERT_EQ(controller.contacts().size(), 2u);
  for (const auto& contact : controller.contacts()) EXPECT_EQ(contact->points(), default_sole_points());
}

}  // namespace
}  // namespace wbtune::control
