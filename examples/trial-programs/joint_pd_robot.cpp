// A trial program with a controller that is not wbtune's: a joint-space PD tracker (with gravity
// and Coriolis compensation) of the scored task's reference, turned into joint targets by damped
// least-squares inverse kinematics, in a MuJoCo simulation of its own. It uses only MuJoCo, Eigen
// and the reference files `optimize --trial-command` (or `serve`) hands out, so it shows what a
// robot's or another simulator's bridge does with them:
//   joint_pd_robot REFERENCE.json LOG.csv [--qpos QPOS.csv] [--kp N_M_PER_RAD] [--kd N_M_S_PER_RAD]
// It reads the scene and the start state (qpos, mocap bodies) from the reference, moves the
// mocap bodies as the reference's CSV says (an obstacle that comes in), follows the scored
// task's point, and writes the executed log (docs/external-trials.md): t, act_x..z, a tau_ column
// for every actuated joint the reference asks for, fell, stopped, degraded; with --qpos also the
// scene's qpos and mocap positions per control step (wbtune's qpos log: the report's frames,
// the movie). Fixed-base robots only
// (a PD tracker does not balance a humanoid). Exit status 2 with a message for anything it cannot do.
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

struct Fail : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    throw Fail("the reference CSV has no column " + name);
  }
};

Table read_table(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw Fail("cannot read " + path.string());
  Table t;
  std::string line, field;
  std::getline(in, line);
  for (std::istringstream header(line); std::getline(header, field, ',');) t.columns.push_back(field);
  while (std::getline(in, line)) {
    std::vector<double>& row = t.rows.emplace_back();
    for (std::istringstream fields(line); std::getline(fields, field, ',');) row.push_back(std::stod(field));
  }
  return t;
}

// The task's point: a body's or a site's frame with an offset.
struct Point {
  int body = -1, site = -1;
  Eigen::Vector3d offset;
  Eigen::Vector3d world(const mjData* d) const {
    const double* pos = site >= 0 ? d->site_xpos + 3 * site : d->xpos + 3 * body;
    const double* mat = site >= 0 ? d->site_xmat + 9 * site : d->xmat + 9 * body;
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(mat);
    return Eigen::Map<const Eigen::Vector3d>(pos) + R * offset;
  }
  int carrier(const mjModel* m) const { return site >= 0 ? m->site_bodyid[site] : body; }
};

class PdRobot {
 public:
  PdRobot(const Json& reference, const fs::path& reference_dir, double kp, double kd) : ref_(reference), kp_(kp), kd_(kd) {
    if (ref_["termination"]["floating_base"].get<bool>()) throw Fail("a floating-base robot: a joint PD tracker cannot balance it");
    load_scene(ref_["start"]["scene"].get<std::string>());
    samples_ = read_table(reference_dir / ref_["reference_csv"].get<std::string>());
    for (const Json& task : ref_["tasks"])
      if (task["optimised"].get<bool>()) task_ = task;
    point_.offset = Eigen::Vector3d(task_["offset"][0], task_["offset"][1], task_["offset"][2]);
    const std::string frame = task_["frame"];
    point_.body = mj_name2id(m_.get(), mjOBJ_BODY, frame.c_str());
    if (point_.body < 0) point_.site = mj_name2id(m_.get(), mjOBJ_SITE, frame.c_str());
    if (point_.body < 0 && point_.site < 0) throw Fail("the scene has no body or site '" + frame + "'");
    set_start();
  }

  void run(std::ostream& log, std::ostream* qpos) {
    const double period = ref_["control_period"];
    const int substeps = std::max(1, static_cast<int>(std::lround(period / m_->opt.timestep)));
    write_header(log);
    if (qpos) write_qpos_header(*qpos);
    const std::string task = task_["name"];
    const int px = samples_.column(task + "_x"), py = samples_.column(task + "_y"), pz = samples_.column(task + "_z");
    for (std::size_t k = 0; k < samples_.rows.size(); ++k) {
      const std::vector<double>& row = samples_.rows[k];
      move_mocap(row);
      mj_forward(m_.get(), d_.get());
      track(Eigen::Vector3d(row[px], row[py], row[pz]));
      const Eigen::VectorXd tau = torques();
      write_row(log, row[0], tau);
      if (qpos) write_qpos_row(*qpos, row[0]);
      if (k > 0 && goal_reached()) return;
      for (int s = 0; s < substeps; ++s) mj_step(m_.get(), d_.get());
    }
  }

 private:
  void load_scene(const std::string& scene) {
    char error[1000] = "";
    m_.reset(mj_loadXML(scene.c_str(), nullptr, error, sizeof error));
    if (!m_) throw Fail("cannot load the scene " + scene + ": " + error);
    d_.reset(mj_makeData(m_.get()));
    target_.reset(mj_makeData(m_.get()));
  }

  void set_start() {
    const std::vector<double> qpos = ref_["start"]["qpos"];
    if (static_cast<int>(qpos.size()) != m_->nq) throw Fail("the start qpos has " + std::to_string(qpos.size()) + " values; the scene has nq = " + std::to_string(m_->nq));
    for (int i = 0; i < m_->nq; ++i) d_->qpos[i] = qpos[static_cast<std::size_t>(i)];
    q_target_ = Eigen::Map<const Eigen::VectorXd>(d_->qpos, m_->nq);
    for (const auto& [body, position] : ref_["start"]["mocap_pos"].items()) {
      const int b = mj_name2id(m_.get(), mjOBJ_BODY, body.c_str());
      if (b < 0 || m_->body_mocapid[b] < 0) throw Fail("the scene has no mocap body '" + body + "'");
      mocap_[body] = m_->body_mocapid[b];
      for (int a = 0; a < 3; ++a) d_->mocap_pos[3 * m_->body_mocapid[b] + a] = position[static_cast<std::size_t>(a)];
    }
    for (const auto& [body, id] : mocap_)
      for (int a = 0; a < 3; ++a) mocap_columns_.push_back({id, a, samples_.column("mocap_" + body + "_" + "xyz"[a])});
  }

  void move_mocap(const std::vector<double>& row) {
    for (const auto& c : mocap_columns_) d_->mocap_pos[3 * c.id + c.axis] = row[static_cast<std::size_t>(c.column)];
  }

  // One damped least-squares step of the joint targets towards the reference point.
  void track(const Eigen::Vector3d& reference) {
    for (int i = 0; i < m_->nq; ++i) target_->qpos[i] = q_target_(i);
    mj_kinematics(m_.get(), target_.get());
    mj_comPos(m_.get(), target_.get());
    const Eigen::Vector3d p = point_.world(target_.get());
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> J(3, m_->nv);
    mj_jac(m_.get(), target_.get(), J.data(), nullptr, p.data(), point_.carrier(m_.get()));
    const double damping = 0.05;
    const Eigen::Vector3d step = (J * J.transpose() + damping * damping * Eigen::Matrix3d::Identity()).ldlt().solve(reference - p);
    const Eigen::VectorXd dq = J.transpose() * step;
    for (int j = 0; j < m_->njnt; ++j) {
      if (m_->jnt_type[j] != mjJNT_HINGE && m_->jnt_type[j] != mjJNT_SLIDE) continue;
      double& q = q_target_(m_->jnt_qposadr[j]);
      q += dq(m_->jnt_dofadr[j]);
      if (m_->jnt_limited[j]) q = std::clamp(q, m_->jnt_range[2 * j], m_->jnt_range[2 * j + 1]);
    }
  }

  // PD on every actuated joint, with the bias forces (gravity, Coriolis) compensated; the
  // command within the actuator's range. Returns the joint torques applied, by actuator.
  Eigen::VectorXd torques() {
    Eigen::VectorXd tau(m_->nu);
    for (int a = 0; a < m_->nu; ++a) {
      const int j = m_->actuator_trnid[2 * a];
      const int qa = m_->jnt_qposadr[j], da = m_->jnt_dofadr[j];
      const double wanted = kp_ * (q_target_(qa) - d_->qpos[qa]) - kd_ * d_->qvel[da] + d_->qfrc_bias[da];
      const double gear = m_->actuator_gear[6 * a];
      double ctrl = wanted / gear;
      if (m_->actuator_ctrllimited[a]) ctrl = std::clamp(ctrl, m_->actuator_ctrlrange[2 * a], m_->actuator_ctrlrange[2 * a + 1]);
      d_->ctrl[a] = ctrl;
      tau(a) = ctrl * gear;
    }
    return tau;
  }

  bool goal_reached() const {
    const Eigen::Vector3d p = point_.world(d_.get());
    const std::string axes = task_["axes"];
    double squared = 0.0;
    for (char axis : axes) {
      const int a = axis - 'x';
      squared += std::pow(task_["goal"][static_cast<std::size_t>(a)].get<double>() - p(a), 2);
    }
    return std::sqrt(squared) <= ref_["termination"]["goal_tolerance"].get<double>();
  }

  void write_header(std::ostream& log) {
    log.precision(std::numeric_limits<double>::max_digits10);
    log << "# trial_id: " << ref_["trial_id"].get<std::string>() << "\n" << "t,act_x,act_y,act_z";
    for (const Json& column : ref_["log"]["required_columns"]) {
      const std::string name = column;
      if (name.rfind("tau_", 0) != 0) continue;
      const int joint = mj_name2id(m_.get(), mjOBJ_JOINT, name.substr(4).c_str());
      int actuator = -1;
      for (int a = 0; a < m_->nu; ++a)
        if (m_->actuator_trntype[a] == mjTRN_JOINT && m_->actuator_trnid[2 * a] == joint) actuator = a;
      torque_columns_.push_back(actuator);
      log << "," << name;
    }
    log << ",fell,stopped,degraded\n";
  }

  void write_row(std::ostream& log, double t, const Eigen::VectorXd& tau) {
    const Eigen::Vector3d p = point_.world(d_.get());
    log << t << "," << p(0) << "," << p(1) << "," << p(2);
    for (int a : torque_columns_) log << "," << (a >= 0 ? tau(a) : 0.0);
    log << ",0,0,0\n";
  }

  void write_qpos_header(std::ostream& out) const {
    out.precision(std::numeric_limits<double>::max_digits10);
    out << "t";
    for (const Json& name : ref_["start"]["qpos_names"]) out << "," << name.get<std::string>();
    for (const auto& [body, id] : mocap_) out << ",mocap_" << body << "_x,mocap_" << body << "_y,mocap_" << body << "_z";
    out << "\n";
  }

  void write_qpos_row(std::ostream& out, double t) const {
    out << t;
    for (int i = 0; i < m_->nq; ++i) out << "," << d_->qpos[i];
    for (const auto& [body, id] : mocap_) out << "," << d_->mocap_pos[3 * id] << "," << d_->mocap_pos[3 * id + 1] << "," << d_->mocap_pos[3 * id + 2];
    out << "\n";
  }

  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  struct MocapColumn {
    int id, axis, column;
  };

  Json ref_;
  double kp_, kd_;
  std::unique_ptr<mjModel, ModelDeleter> m_;
  std::unique_ptr<mjData, DataDeleter> d_, target_;
  Table samples_;
  Json task_;
  Point point_;
  Eigen::VectorXd q_target_;
  std::map<std::string, int> mocap_;
  std::vector<MocapColumn> mocap_columns_;
  std::vector<int> torque_columns_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: joint_pd_robot REFERENCE.json LOG.csv [--qpos QPOS.csv] [--kp N_M_PER_RAD] [--kd N_M_S_PER_RAD]\n";
    return 2;
  }
  double kp = 200.0, kd = 20.0;
  std::string qpos_file;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--qpos") qpos_file = argv[i + 1];
    else if (flag == "--kp") kp = std::stod(argv[i + 1]);
    else if (flag == "--kd") kd = std::stod(argv[i + 1]);
    else {
      std::cerr << "joint_pd_robot: unknown flag " << flag << "\n";
      return 2;
    }
  }
  try {
    std::ifstream in(argv[1]);
    if (!in) throw Fail(std::string("cannot read ") + argv[1]);
    const Json reference = Json::parse(in);
    PdRobot robot(reference, fs::path(argv[1]).parent_path(), kp, kd);
    std::ofstream log(argv[2]);
    std::ofstream qpos;
    if (!qpos_file.empty()) qpos.open(qpos_file);
    robot.run(log, qpos_file.empty() ? nullptr : &qpos);
    log.close();
    if (!log) throw Fail(std::string("cannot write ") + argv[2]);
    if (!qpos_file.empty() && (qpos.close(), !qpos)) throw Fail("cannot write " + qpos_file);
  } catch (const std::exception& e) {
    std::cerr << "joint_pd_robot: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
