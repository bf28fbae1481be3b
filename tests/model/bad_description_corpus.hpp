#pragma once
// The bad-robot-description corpus: each case is the shipped Strider floating description
// (models/strider_floating.robot.yaml, model path made absolute) with one edit that makes it
// invalid, and the fragments its error message must contain besides the file name. The model
// tests (test_bad_descriptions.cpp) load every case; the fuzz dictionary carries its keys.
#include <ostream>
#include <string>
#include <vector>

namespace wbtune::model::test {

struct DescriptionEdit {
  const char* name;
  const char* from;
  const char* to;
  std::vector<std::string> expected;
};

inline void PrintTo(const DescriptionEdit& c, std::ostream* out) { *out << c.name; }

inline const std::vector<DescriptionEdit>& bad_description_corpus() {
  static const std::vector<DescriptionEdit> corpus{
      {"unknown_key", "root: pelvis\n", "root: pelvis\nroots: hip\n", {"roots", "unknown key"}},
      {"missing_model", "model: ", "modell: ", {"model"}},
      {"model_not_found", "strider_floating.xml", "strider_missing.xml", {"strider_missing.xml", "does not exist"}},
      {"unknown_base", "base: floating", "base: hovering", {"base", "hovering", "fixed"}},
      {"base_contradicts_model", "base: floating", "base: fixed", {"base = fixed", "free joint"}},
      {"unknown_role", "  pelvis: pelvis\n", "  pelvis: pelvis\n  tail: pelvis\n", {"frames", "tail", "unknown key"}},
      {"frame_not_in_model", "left_sole: left_foot_sole", "left_sole: left_foot_sol", {"frames.left_sole", "left_foot_sol", "nearest names", "'left_foot_sole'"}},
      {"root_not_in_model", "root: pelvis", "root: hips", {"root", "'hips'", "nearest names"}},
      {"polygon_two_points", "left_sole: [[-0.06, -0.03, 0], [0.04, -0.03, 0], [0.06, -0.01, 0], [0.06, 0.01, 0], [0.04, 0.03, 0], [-0.06, 0.03, 0]]",
       "left_sole: [[-0.095, -0.045, 0], [0.060, -0.045, 0]]", {"contacts.left_sole", "at least 3 points", "got 2"}},
      {"polygon_off_the_sole", "right_sole: [[-0.06, -0.03, 0]", "right_sole: [[-0.06, -0.03, 0.02]", {"contacts.right_sole", "point 0", "not on the sole plane"}},
      {"polygon_collinear", "left_sole: [[-0.06, -0.03, 0], [0.04, -0.03, 0], [0.06, -0.01, 0], [0.06, 0.01, 0], [0.04, 0.03, 0], [-0.06, 0.03, 0]]",
       "left_sole: [[0, 0, 0], [0.05, 0, 0], [0.1, 0, 0]]", {"contacts.left_sole", "no area", "one line"}},
      {"polygon_not_numbers", "right_sole: [[-0.06, -0.03, 0]", "right_sole: [[heel, -0.03, 0]", {"contacts.right_sole", "heel"}},
      {"polygon_row_size", "right_sole: [[-0.06, -0.03, 0]", "right_sole: [[-0.06, -0.03]", {"contacts.right_sole"}},
      {"polygon_without_sole_frame", "  right_sole: right_foot_sole\n", "", {"contacts.right_sole", "frames.right_sole", "no sole frame"}},
      {"unknown_contact", "contacts:\n", "contacts:\n  left_hand: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n", {"contacts", "left_hand", "unknown key"}},
      {"torque_limit_zero", "keyframe: stand", "keyframe: stand\ntorque_limits: {left_knee: 0}", {"torque_limits.left_knee", "positive", "0"}},
      {"torque_limit_nan", "keyframe: stand", "keyframe: stand\ntorque_limits: {left_knee: .nan}", {"torque_limits.left_knee", "finite"}},
      {"velocity_limit_negative", "keyframe: stand", "keyframe: stand\nvelocity_limits: {left_knee: -3}", {"velocity_limits.left_knee", "positive"}},
      {"velocity_limit_unknown_joint", "keyframe: stand", "keyframe: stand\nvelocity_limits: {left_kne: 3}", {"velocity_limits.left_kne", "nearest names", "'left_knee'"}},
      {"unknown_keyframe", "keyframe: stand", "keyframe: crouch", {"keyframe", "'crouch'", "'stand'"}},
      {"keyframe_and_posture", "keyframe: stand", "keyframe: stand\ninitial_posture: {left_knee: 0.3}", {"initial_posture", "either keyframe or initial_posture"}},
      {"posture_unknown_joint", "keyframe: stand", "initial_posture: {knee: 0.3}", {"initial_posture.knee", "nearest names"}},
      {"posture_outside_range", "keyframe: stand", "initial_posture: {left_knee: 5}", {"initial_posture.left_knee", "5", "outside the joint's range"}},
      {"unknown_collisions", "collisions: as_model", "collisions: none", {"collisions", "none", "environment"}},
      {"actuator_unknown_joint", "keyframe: stand", "keyframe: stand\njoint_actuators: {left_kne: left_knee}", {"joint_actuators", "left_kne", "nearest names"}},
      {"actuator_unknown", "keyframe: stand", "keyframe: stand\njoint_actuators: {left_knee: knee_motor}", {"joint_actuators.left_knee", "knee_motor", "nearest names"}},
      {"frames_not_a_map", "frames:                     # bodies or sites of the model\n", "frames: [left_palm]\nframes_old:\n", {"frames", "mapping"}},
      {"duplicate_key", "root: pelvis\n", "root: pelvis\nroot: upper_body\n", {"root", "duplicate key"}},
      {"malformed_yaml", "contacts:\n", "contacts: [\n", {"malformed YAML"}},
  };
  return corpus;
}

}  // namespace wbtune::model::test
