#pragma once
// Robot model layer over MuJoCo, in the Pinocchio style: a constant RobotModel (the mjModel
// plus what the controller needs to know about it) and a mutable RobotData workspace (the
// mjData plus cached dense quantities). Algorithms are free functions (kinematics.hpp,
// dynamics.hpp) taking (const RobotModel&, RobotData&).
//
// Conventions used everywhere in wbtune:
//  * Generalised coordinates are MuJoCo's (qpos nq, qvel nv). A floating base is a free
//    joint on the root body: its 6 velocity dofs come first (linear world, angular local).
//  * A 6-D frame Jacobian has rows 0-2 = linear velocity of the point (world axes),
//    rows 3-5 = angular velocity (world axes).
//  * The controller's model is a robot alone, contacts disabled; the simulation uses a
//    scene that contains the robot (simulation/), mapped by joint names.
#include "wbtune/common/error.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace wbtune::model {

enum class FrameKind { Body, Site };

// A named point-and-orientation on the robot (a MuJoCo body or site).
struct Frame {
  FrameKind kind = FrameKind::Body;
  int id = -1;       // body id or site id
  int body_id = -1;  // the body that carries it
  std::string name;
};

// Robot description: which frames play which role, where the feet touch the floor, and which
// actuator drives which joint. Loaded from a YAML file (robot_description.hpp); a bare model
// file gets an empty description (roles then come from the scenario's own names).
struct RobotDescription {
  enum class Base { AsModel, Fixed, Floating };
  enum class Collisions { AsModel, EnvironmentOnly };

  std::string file;        // the YAML file it came from (absolute), empty for a bare model
  std::string model_file;  // MJCF or URDF, absolute after loading
  std::string root_frame;
  std::string left_hand_frame, right_hand_frame;
  std::string left_sole_frame, right_sole_frame;
  std::string torso_frame, pelvis_frame;
  // Each sole's contact polygon: points in its sole frame (m), >= 3, on the sole plane (z = 0).
  // Empty: the controller's default four points (control/sole_contact.hpp).
  std::vector<Eigen::Vector3d> left_sole_points, right_sole_points;
  // URDF import (model/urdf_import.hpp): fixed root or a free joint added on the root; where the
  // root stands; which geoms collide; motors generated from torque_limits (joint -> N m).
  Base base = Base::AsModel;
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  // world position of the root (m)
  double base_yaw = 0.0;                                     // rotation of the root about z (rad)
  Collisions collisions = Collisions::AsModel;
  std::vector<std::pair<std::string, double>> torque_limits;
  // Initial state: a keyframe of the model, or joint -> position on top of qpos0.
  std::string keyframe;
  std::vector<std::pair<std::string, double>> initial_posture;
  // joint name -> actuator name; empty means "every actuator's own transmission".
  std::vector<std::pair<std::string, std::string>> joint_actuators;
  // joint name -> velocity limit (rad/s or m/s, > 0); MuJoCo models carry none.
  std::vector<std::pair<std::string, double>> joint_velocity_limits;
};

// True for a file named *.urdf (any case): such a model is imported (model/urdf_import.hpp).
bool is_urdf_file(const std::string& file);

class RobotModel {
 public:
  // Loads an MJCF or URDF robot file; throws Error naming the file and MuJoCo's message.
  static RobotModel load(const std::string& model_file);
  // Loads the YAML robot description, then its model file (path relative to the YAML file).
  static RobotModel load_description(const std::string& yaml_file);
  // The same from a description already read (read_robot_description), e.g. by a scenario.
  static RobotModel load_description(RobotDescription description);

  const mjModel* mj() const { return model_.get(); }
  const RobotDescription& description() const { return description_; }

  int nq() const;
  int nv() const;
  int nu() const;  // number of actuated joints (columns of the actuation selection)
  bool floating_base() const { return floating_base_; }
  int base_dofs() const { return floating_base_ ? 6 : 0; }

  // Finds a body or site by name; an unknown name throws Error listing the nearest names.
  Frame frame(std::string_view name) const;
  // Index of a hinge/slide joint's dof in qvel, and of its coordinate in qpos.
  int joint_dof(std::string_view joint_name) const;
  int joint_qpos(std::string_view joint_name) const;
  const std::vector<std::string>& actuated_joint_names() const { return actuated_joint_names_; }
  // Per column of the actuation selection: the MuJoCo actuator id and the qvel index it drives.
  const std::vector<int>& actuator_ids() const { return actuator_ids_; }
  const std::vector<int>& actuated_dofs() const { return actuated_dofs_; }

  // nv x nu: generalised force = S * tau for actuator torques tau. S is a 0/1 selection: tau is
  // the joint torque (N m) or force (N), i.e. MuJoCo's actuator force times its gear.
  const Eigen::MatrixXd& actuation_selection() const { return selection_; }
  // Per actuator (nu): torque limits (gear * forcerange; else gear * gain * ctrlrange for a
  // ctrl-limited motor-like actuator; +-inf when unlimited).
  const Eigen::VectorXd& torque_lower() const { return torque_lower_; }
  const Eigen::VectorXd& torque_upper() const { return torque_upper_; }
  // Per dof (nv): position limits for limited hinge/slide dofs (+-inf otherwise and on the base).
  const Eigen::VectorXd& position_lower() const { return position_lower_; }
  const Eigen::VectorXd& position_upper() const { return position_upper_; }
  // Per dof (nv): velocity limits (+inf where the model states none).
  const Eigen::VectorXd& velocity_limit() const { return velocity_limit_; }
  // Keyframe qpos by name (throws Error listing keyframes when unknown); qpos0 when name empty.
  Eigen::VectorXd keyframe_qpos(std::string_view name = {}) const;
  // The description's initial state: its keyframe, else qpos0 with initial_posture applied.
  Eigen::VectorXd initial_qpos() const;

 private:
  struct MjModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  // Loads description.model_file and checks every name in the description; `source` names
  // where the description came from (the YAML file or the model file) for error messages.
  static RobotModel build(RobotDescription description, const std::string& source);
  // The steps of build, in order; each throws Error naming source_ and the offending key.
  void load_mujoco(const std::string& source);
  void check_base();
  void check_frames();
  void build_actuation();
  void read_limits();
  void check_initial_state();
  std::string source_;  // "robot description 'FILE'" or "robot model 'FILE'", for messages
  std::vector<std::string> frame_names() const;
  std::vector<std::string> joint_names() const;
  std::shared_ptr<mjModel> model_;
  RobotDescription description_;
  bool floating_base_ = false;
  std::vector<std::string> actuated_joint_names_;
  std::vector<int> actuator_ids_, actuated_dofs_;
  Eigen::MatrixXd selection_;
  Eigen::VectorXd torque_lower_, torque_upper_;
  Eigen::VectorXd position_lower_, position_upper_, velocity_limit_;
};

// Mutable workspace for one RobotModel: the mjData and the dense quantities of the last update.
class RobotData {
 public:
  explicit RobotData(const RobotModel& model);
  mjData* mj() { return data_.get(); }
  const mjData* mj() const { return data_.get(); }

  Eigen::MatrixXd mass_matrix;     // nv x nv, dense M(q)
  Eigen::VectorXd bias_forces;     // nv, h = C(q, qd) qd + g(q)  (MuJoCo qfrc_bias)
  Eigen::VectorXd passive_forces;  // nv, damping/springs (MuJoCo qfrc_passive)
  // 6 x nbody: each body's spatial acceleration when qddot = 0 and gravity is off, in MuJoCo's
  // com-based convention ([angular; linear] at subtree_com of the body's root, like cacc).
  // The drift terms Jdot*qdot are read from it.
  Eigen::Matrix<double, 6, Eigen::Dynamic> velocity_product_acceleration;

 private:
  struct MjDataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  std::unique_ptr<mjData, MjDataDeleter> data_;
};

}  // namespace wbtune::model
