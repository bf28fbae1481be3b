#include "wbtune/model/robot_description.hpp"

#include "wbtune/common/text.hpp"
#include "wbtune/io/yaml_map.hpp"

#include <algorithm>
#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace wbtune::model {
namespace {

namespace fs = std::filesystem;
using io::YamlMap;

// A mapping of joint names to names (joint_actuators).
std::vector<std::pair<std::string, std::string>> named_texts(const YamlMap& map, const std::string& key) {
  const YamlMap entries = map.map(key);
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& item : entries.node()) {
    const std::string name = entries.key_text(item.first);
    out.emplace_back(name, entries.text(name));
  }
  return out;
}

// A mapping of joint names to positive finite numbers (torque and velocity limits).
std::vector<std::pair<std::string, double>> positive_numbers(const YamlMap& map, const std::string& key,
                                                             const std::string& unit) {
  if (!map.has(key)) return {};
  const YamlMap entries = map.map(key);
  std::vector<std::pair<std::string, double>> out;
  for (const auto& item : entries.node()) {
    const std::string name = entries.key_text(item.first);
    const double value = entries.number(name);
    if (!(value > 0.0)) entries.fail(name, "expected a positive " + unit + ", got " + number_text(value));
    out.emplace_back(name, value);
  }
  return out;
}

void read_frames(const YamlMap& frames, RobotDescription& d) {
  const std::vector<std::pair<const char*, std::string*>> roles{
      {"left_hand", &d.left_hand_frame}, {"right_hand", &d.right_hand_frame}, {"left_sole", &d.left_sole_frame},
      {"right_sole", &d.right_sole_frame}, {"torso", &d.torso_frame},       {"pelvis", &d.pelvis_frame}};
  for (const auto& [role, slot] : roles) *slot = frames.text_or(role, "");
  frames.reject_unknown_keys();
}

// One sole's polygon: >= 3 points, on the sole plane, not all on one line.
std::vector<Eigen::Vector3d> read_polygon(const YamlMap& contacts, const std::string& sole) {
  const Eigen::MatrixXd rows = contacts.matrix(sole, 3);
  if (rows.rows() < 3)
    contacts.fail(sole, "a contact polygon needs at least 3 points (x, y, z in the sole frame), got " +
                            std::to_string(rows.rows()));
  std::vector<Eigen::Vector3d> points;
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    const Eigen::Vector3d p = rows.row(i).transpose();
    if (std::abs(p.z()) > 1e-6)
      contacts.fail(sole, "point " + std::to_string(i) + " (" + number_text(p.x()) + ", " + number_text(p.y()) + ", " +
                              number_text(p.z()) + ") is not on the sole plane: z must be 0 in the sole frame");
    points.push_back(p);
  }
  // Contact points are a set (the controller uses their convex hull), so any order is fine;
  // they must not all lie on one line.
  double spread = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      spread = std::max(spread, std::abs((points[i] - points[0]).cross(points[j] - points[0]).z()));
  if (spread < 1e-8)
    contacts.fail(sole, "the points enclose no area (all on one line): a foot cannot balance on them");
  return points;
}

void read_contacts(const YamlMap& contacts, RobotDescription& d) {
  if (contacts.has("left_sole")) d.left_sole_points = read_polygon(contacts, "left_sole");
  if (contacts.has("right_sole")) d.right_sole_points = read_polygon(contacts, "right_sole");
  contacts.reject_unknown_keys();
}

void read_base(const YamlMap& root, RobotDescription& d) {
  static const EnumNames<RobotDescription::Base> bases{{RobotDescription::Base::AsModel, "as_model"},
                                                       {RobotDescription::Base::Fixed, "fixed"},
                                                       {RobotDescription::Base::Floating, "floating"}};
  d.base = *bases.value(root.choice_or("base", bases.list(), "as_model"));
  if (root.has("base_position")) {
    d.base_position = root.vector("base_position", 3);
    if (d.base_position.cwiseAbs().maxCoeff() > 100.0)
      root.fail("base_position", "expected metres within 100 m of the origin");
  }
  if (root.has("base_yaw")) d.base_yaw = root.bounded("base_yaw", -2 * std::numbers::pi, 2 * std::numbers::pi, "radians");
  static const EnumNames<RobotDescription::Collisions> collisions{
      {RobotDescription::Collisions::AsModel, "as_model"}, {RobotDescription::Collisions::EnvironmentOnly, "environment"}};
  d.collisions = *collisions.value(root.choice_or("collisions", collisions.list(), "as_model"));
}

}  // namespace

RobotDescription read_robot_description(const std::string& yaml_file) {
  const YamlMap root = YamlMap::load_file(yaml_file);
  RobotDescription d;
  d.file = fs::absolute(yaml_file).lexically_normal().string();
  const fs::path model_path = root.text("model");
  if (model_path.empty()) root.fail("model", "expected the robot's MJCF or URDF file");
  d.model_file = (model_path.is_absolute() ? model_path : fs::path(d.file).parent_path() / model_path)
                     .lexically_normal()
                     .string();
  read_base(root, d);
  d.root_frame = root.text_or("root", "");
  if (auto frames = root.map_if("frames")) read_frames(*frames, d);
  if (auto contacts = root.map_if("contacts")) read_contacts(*contacts, d);
  d.torque_limits = positive_numbers(root, "torque_limits", "torque in N m");
  d.keyframe = root.text_or("keyframe", "");
  if (root.has("initial_posture")) {
    if (!d.keyframe.empty()) root.fail("initial_posture", "give either keyframe or initial_posture, not both");
    d.initial_posture = root.named_numbers("initial_posture");
  }
  if (root.has("joint_actuators")) d.joint_actuators = named_texts(root, "joint_actuators");
  d.joint_velocity_limits = positive_numbers(root, "velocity_limits", "velocity in rad/s or m/s");
  root.reject_unknown_keys();
  return d;
}

}  // namespace wbtune::model
