#include "wbtune/model/robot_description.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace wbtune::model {
namespace {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? file + ":" + std::to_string(mark.line + 1) : file;
}

std::string describe(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

std::string read_name(const std::string& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar() || node.Scalar().empty())
    throw Error("robot description " + where(file, node) + ": '" + key + "' must be a non-empty name, got " +
                describe(node));
  return node.Scalar();
}

void check_map(const std::string& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsMap())
    throw Error("robot description " + where(file, node) + ": '" + key + "' must be a map, got " + describe(node));
}

}  // namespace

RobotDescription read_robot_description(const std::string& yaml_file) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(yaml_file))
    throw Error("robot description '" + yaml_file + "' does not exist or is not a file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_file);
  } catch (const YAML::Exception& e) {
    throw Error("robot description '" + yaml_file + "' is not valid YAML: " + e.what());
  }
  if (!root.IsMap())
    throw Error("robot description '" + yaml_file + "' must be a map with keys model, root, frames, "
                "joint_actuators, velocity_limits; got " + describe(root));

  static const std::set<std::string> top_keys{"model", "root", "frames", "joint_actuators", "velocity_limits"};
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (!top_keys.count(key))
      throw Error("robot description " + where(yaml_file, entry.first) + ": unknown key '" + key +
                  "' (expected model, root, frames, joint_actuators, velocity_limits)");
  }
  for (const char* required : {"model", "root"})
    if (!root[required])
      throw Error("robot description '" + yaml_file + "': missing required key '" + required + "'");

  RobotDescription description;
  const fs::path model_path = read_name(yaml_file, root["model"], "model");
  description.model_file =
      (model_path.is_absolute() ? model_path : fs::absolute(yaml_file).parent_path() / model_path)
          .lexically_normal()
          .string();
  description.root_frame = read_name(yaml_file, root["root"], "root");

  if (const YAML::Node frames = root["frames"]) {
    check_map(yaml_file, frames, "frames");
    const std::vector<std::pair<std::string, std::string*>> slots{
        {"left_hand", &description.left_hand_frame},   {"right_hand", &description.right_hand_frame},
        {"left_sole", &description.left_sole_frame},   {"right_sole", &description.right_sole_frame},
        {"torso", &description.torso_frame}};
    for (const auto& entry : frames) {
      const std::string key = entry.first.as<std::string>();
      auto slot = std::find_if(slots.begin(), slots.end(), [&](const auto& s) { return s.first == key; });
      if (slot == slots.end())
        throw Error("robot description " + where(yaml_file, entry.first) + ": unknown key 'frames." + key +
                    "' (expected left_hand, right_hand, left_sole, right_sole, torso)");
      *slot->second = read_name(yaml_file, entry.second, "frames." + key);
    }
  }

  if (const YAML::Node map = root["joint_actuators"]) {
    check_map(yaml_file, map, "joint_actuators");
    for (const auto& entry : map) {
      const std::string joint = entry.first.as<std::string>();
      description.joint_actuators.emplace_back(joint,
                                               read_name(yaml_file, entry.second, "joint_actuators." + joint));
    }
  }

  if (const YAML::Node map = root["velocity_limits"]) {
    check_map(yaml_file, map, "velocity_limits");
    for (const auto& entry : map) {
      const std::string joint = entry.first.as<std::string>();
      const std::string key = "velocity_limits." + joint;
      double limit = 0.0;
      bool is_number = entry.second.IsScalar();
      if (is_number) {
        try {
          limit = entry.second.as<double>();
        } catch (const YAML::Exception&) {
          is_number = false;
        }
      }
      if (!is_number || !std::isfinite(limit) || limit <= 0.0)
        throw Error("robot description " + where(yaml_file, entry.second) + ": '" + key +
                    "' must be a positive finite number, got " + describe(entry.second));
      description.joint_velocity_limits.emplace_back(joint, limit);
    }
  }
  return description;
}

}  // namespace wbtune::model
