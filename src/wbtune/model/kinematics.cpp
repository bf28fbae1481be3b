#include "wbtune/model/kinematics.hpp"

#include <string>

namespace wbtune::model {
namespace {

using RowMajor3d = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Eigen::Map<const Eigen::Vector3d> vec3(const mjtNum* p) { return Eigen::Map<const Eigen::Vector3d>(p); }

// MuJoCo expresses each tree's spatial vectors ([angular; linear]) at the centre of mass of
// the tree's root subtree; this is that reference point for `body`.
Eigen::Map<const Eigen::Vector3d> spatial_reference(const mjModel* m, const mjData* d, int body) {
  return vec3(d->subtree_com + 3 * m->body_rootid[body]);
}

Eigen::Vector3d frame_origin(const mjData* d, const Frame& frame) {
  return frame.kind == FrameKind::Body ? Eigen::Vector3d(vec3(d->xpos + 3 * frame.id))
                                       : Eigen::Vector3d(vec3(d->site_xpos + 3 * frame.id));
}

Eigen::Matrix3d frame_rotation(const mjData* d, const Frame& frame) {
  const mjtNum* xmat = frame.kind == FrameKind::Body ? d->xmat + 9 * frame.id : d->site_xmat + 9 * frame.id;
  return Eigen::Map<const RowMajor3d>(xmat);
}

void check_frame(const RobotModel& model, const Frame& frame) {
  const mjModel* m = model.mj();
  const int count = frame.kind == FrameKind::Body ? m->nbody : m->nsite;
  if (frame.id < 0 || frame.id >= count || frame.body_id < 0 || frame.body_id >= m->nbody)
    throw Error("frame '" + frame.name + "' (id " + std::to_string(frame.id) +
                ") does not belong to robot model '" + model.description().model_file + "'");
}

// Classical velocity of a point p fixed to `body`, and the body's angular velocity.
struct PointMotion {
  Eigen::Vector3d angular, linear;
};

PointMotion point_motion(const mjModel* m, const mjData* d, int body, const Eigen::Vector3d& p) {
  const mjtNum* cvel = d->cvel + 6 * body;
  const Eigen::Vector3d angular = vec3(cvel);
  return {angular, vec3(cvel + 3) + angular.cross(p - spatial_reference(m, d, body))};
}

// Classical acceleration of a point p fixed to `body` when qddot = 0 (gravity excluded):
// the spatial acceleration moved to p, plus omega x v (which holds the omega x (omega x r)).
PointMotion point_drift(const mjModel* m, const mjData* d, const RobotData& data, int body,
                        const Eigen::Vector3d& p) {
  const auto acc = data.velocity_product_acceleration.col(body);
  const Eigen::Vector3d angular_acc = acc.head<3>();
  const PointMotion v = point_motion(m, d, body, p);
  return {angular_acc,
          acc.tail<3>() + angular_acc.cross(p - spatial_reference(m, d, body)) + v.angular.cross(v.linear)};
}

}  // namespace

void set_state(const RobotModel& model, RobotData& data, const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
  if (qpos.size() != model.nq() || qvel.size() != model.nv())
    throw Error("set_state: robot model '" + model.description().model_file + "' expects qpos of size " +
                std::to_string(model.nq()) + " and qvel of size " + std::to_string(model.nv()) + ", got " +
                std::to_string(qpos.size()) + " and " + std::to_string(qvel.size()));
  if (!qpos.allFinite() || !qvel.allFinite())
    throw Error("set_state: qpos/qvel for robot model '" + model.description().model_file +
                "' contain NaN or infinity");
  Eigen::Map<Eigen::VectorXd>(data.mj()->qpos, model.nq()) = qpos;
  Eigen::Map<Eigen::VectorXd>(data.mj()->qvel, model.nv()) = qvel;
}

void update(const RobotModel& model, RobotData& data) {
  const mjModel* m = model.mj();
  mjData* d = data.mj();
  if (data.mass_matrix.rows() != m->nv || data.velocity_product_acceleration.cols() != m->nbody)
    throw Error("update: RobotData was made for another robot model than '" + model.description().model_file + "'");
  // Only the smooth-dynamics stages: no collision detection, no constraints.
  mj_kinematics(m, d);
  mj_comPos(m, d);
  if (m->ntendon > 0) {
    mj_tendon(m, d);  // tendon springs/dampers in qfrc_passive need lengths and velocities
    if (mj_isSparse(m)) {
      for (int t = 0; t < m->ntendon; ++t) {
        double v = 0.0;
        for (int k = d->ten_J_rowadr[t]; k < d->ten_J_rowadr[t] + d->ten_J_rownnz[t]; ++k)
          v += d->ten_J[k] * d->qvel[d->ten_J_colind[k]];
        d->ten_velocity[t] = v;
      }
    } else {
      mju_mulMatVec(d->ten_velocity, d->ten_J, d->qvel, m->ntendon, m->nv);
    }
  }
  mj_crb(m, d);
  mj_fullM(m, data.mass_matrix.data(), d->qM);  // symmetric: row/column-major alike
  mj_comVel(m, d);
  mj_passive(m, d);
  mj_rne(m, d, 0, d->qfrc_bias);
  data.bias_forces = Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, m->nv);
  data.passive_forces = Eigen::Map<const Eigen::VectorXd>(d->qfrc_passive, m->nv);

  // Velocity-product spatial accelerations (qddot = 0, no gravity): the forward pass of RNE.
  // Parents precede children in MuJoCo's body order.
  auto& acc = data.velocity_product_acceleration;
  acc.col(0).setZero();
  for (int b = 1; b < m->nbody; ++b) {
    acc.col(b) = acc.col(m->body_parentid[b]);
    for (int k = m->body_dofadr[b]; k < m->body_dofadr[b] + m->body_dofnum[b]; ++k)
      acc.col(b) += Eigen::Map<const Vector6>(d->cdof_dot + 6 * k) * d->qvel[k];
  }
}

Pose frame_pose(const RobotModel& model, const RobotData& data, const Frame& frame) {
  check_frame(model, frame);
  return {frame_origin(data.mj(), frame), frame_rotation(data.mj(), frame)};
}

Eigen::Vector3d point_position(const RobotModel& model, const RobotData& data, const Frame& frame,
                               const Eigen::Vector3d& offset) {
  check_frame(model, frame);
  return frame_origin(data.mj(), frame) + frame_rotation(data.mj(), frame) * offset;
}

void frame_jacobian(const RobotModel& model, const RobotData& data, const Frame& frame, const Eigen::Vector3d& offset,
                    Matrix6X& jacobian) {
  const mjModel* m = model.mj();
  const mjData* d = data.mj();
  const Eigen::Vector3d r = point_position(model, data, frame, offset) - spatial_reference(m, d, frame.body_id);
  jacobian.setZero(6, m->nv);
  // Same construction as mj_jac, written straight into column-major storage: walk the dofs
  // from the body up to the root, each column is cdof moved to the point.
  int body = frame.body_id;
  while (body > 0 && m->body_dofnum[body] == 0) body = m->body_parentid[body];
  if (body == 0) return;
  for (int k = m->body_dofadr[body] + m->body_dofnum[body] - 1; k >= 0; k = m->dof_parentid[k]) {
    const Eigen::Map<const Eigen::Vector3d> angular(d->cdof + 6 * k), linear(d->cdof + 6 * k + 3);
    jacobian.col(k).head<3>() = linear + angular.cross(r);
    jacobian.col(k).tail<3>() = angular;
  }
}

Vector6 frame_velocity(const RobotModel& model, const RobotData& data, const Frame& frame,
                       const Eigen::Vector3d& offset) {
  const PointMotion v =
      point_motion(model.mj(), data.mj(), frame.body_id, point_position(model, data, frame, offset));
  Vector6 twist;
  twist << v.linear, v.angular;
  return twist;
}

Vector6 frame_drift(const RobotModel& model, const RobotData& data, const Frame& frame,
                    const Eigen::Vector3d& offset) {
  const PointMotion a =
      point_drift(model.mj(), data.mj(), data, frame.body_id, point_position(model, data, frame, offset));
  Vector6 drift;
  drift << a.linear, a.angular;
  return drift;
}

Eigen::Vector3d com_position(const RobotModel&, const RobotData& data) { return vec3(data.mj()->subtree_com); }

double total_mass(const RobotModel& model) { return model.mj()->body_subtreemass[0]; }

Eigen::Vector3d com_velocity(const RobotModel& model, const RobotData& data) {
  const mjModel* m = model.mj();
  const mjData* d = data.mj();
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  for (int b = 1; b < m->nbody; ++b)
    momentum += m->body_mass[b] * point_motion(m, d, b, vec3(d->xipos + 3 * b)).linear;
  return momentum / total_mass(model);
}

void com_jacobian(const RobotModel& model, const RobotData& data, Matrix3X& jacobian) {
  const mjModel* m = model.mj();
  const mjData* d = data.mj();
  jacobian.resize(3, m->nv);
  // Dof k moves exactly the subtree of its body, so its column is the velocity it gives the
  // subtree's centre of mass, weighted by the subtree's share of the total mass.
  const double mass = total_mass(model);
  for (int k = 0; k < m->nv; ++k) {
    const int body = m->dof_bodyid[k];
    const Eigen::Map<const Eigen::Vector3d> angular(d->cdof + 6 * k), linear(d->cdof + 6 * k + 3);
    const Eigen::Vector3d r = vec3(d->subtree_com + 3 * body) - spatial_reference(m, d, body);
    jacobian.col(k) = (m->body_subtreemass[body] / mass) * (linear + angular.cross(r));
  }
}

Eigen::Vector3d com_drift(const RobotModel& model, const RobotData& data) {
  const mjModel* m = model.mj();
  const mjData* d = data.mj();
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (int b = 1; b < m->nbody; ++b)
    weighted += m->body_mass[b] * point_drift(m, d, data, b, vec3(d->xipos + 3 * b)).linear;
  return weighted / total_mass(model);
}

}  // namespace wbtune::model
