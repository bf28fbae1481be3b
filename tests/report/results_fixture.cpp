#include "results_fixture.hpp"

#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/surrogate_record.hpp"

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace wbtune::report::testing {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kNominalTrial = 0;
constexpr int kOptimizedTrial = 7;
constexpr int kTrials = 8;

double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("fixture: cannot write " + file.string());
}

// Writes trial_NNNN.csv and trial_NNNN_qpos.csv for one trial. `blocked` trials stop rising
// when the plate arrives (the nominal one), the others pass above the plate's height before.
void write_trial_files(const fs::path& dir, int trial, bool blocked, const FixtureOptions& options) {
  char error[1000] = "";
  mjModel* model = mj_loadXML(scene_model_path().c_str(), nullptr, error, sizeof error);
  if (!model) throw std::runtime_error(std::string("fixture: ") + error);
  mjData* data = mj_makeData(model);
  const int key = mj_name2id(model, mjOBJ_KEY, "home");
  const std::vector<double> home(model->key_qpos + model->nq * std::max(key, 0),
                                 model->key_qpos + model->nq * (std::max(key, 0) + 1));
  const int shoulder = model->jnt_qposadr[mj_name2id(model, mjOBJ_JOINT, "r_shoulder_pitch")];
  const int elbow = model->jnt_qposadr[mj_name2id(model, mjOBJ_JOINT, "r_elbow")];
  const int hand = mj_name2id(model, mjOBJ_SITE, "r_hand");
  if (shoulder < 0 || elbow < 0 || hand < 0) throw std::runtime_error("fixture: scene lacks r_shoulder_pitch/r_elbow/r_hand");

  const auto pose_at = [&](double t) {
    std::vector<double> q = home;
    const double rise = blocked ? 0.45 * smoothstep(t / 2.5) : smoothstep(t / 1.6);
    const double held = blocked ? std::min(rise, 0.45 * smoothstep(1.0 / 2.5)) : rise;
    q[static_cast<std::size_t>(shoulder)] = home[static_cast<std::size_t>(shoulder)] - 0.66 * held;
    q[static_cast<std::size_t>(elbow)] = home[static_cast<std::size_t>(elbow)] + 0.3 * held;
    return q;
  };
  const auto hand_at = [&](const std::vector<double>& q) {
    std::copy(q.begin(), q.end(), data->qpos);
    mj_forward(model, data);
    return std::array<double, 3>{data->site_xpos[3 * hand], data->site_xpos[3 * hand + 1], data->site_xpos[3 * hand + 2]};
  };
  const std::array<double, 3> start = hand_at(pose_at(0.0));
  const std::array<double, 3> goal{start[0], start[1], start[2] + 0.25};

  std::ostringstream csv, qpos_csv;
  csv << "t, ref_x, ref_y, ref_z, act_x, act_y, act_z, goal_err, tau_r_shoulder_pitch, tau_r_elbow, err_right_hand, err_posture\n";
  qpos_csv << "t";
  for (int j = 0; j < model->njnt; ++j) qpos_csv << ", " << mj_id2name(model, mjOBJ_JOINT, j);
  qpos_csv << ", mocap_obstacle_x, mocap_obstacle_y, mocap_obstacle_z\n";
  const double duration = blocked ? 3.0 : 2.2;
  for (int step = 0; step * 0.01 <= duration + 1e-9; ++step) {
    const double t = step * 0.01;
    const std::vector<double> q = pose_at(t);
    const std::array<double, 3> act = hand_at(q);
    const double z_ref = blocked ? 0.25 * smoothstep(t / 2.5) : 0.25 * smoothstep(t / 1.8);
    const std::array<double, 3> ref{start[0], start[1], start[2] + z_ref};
    const double goal_err = std::hypot(act[0] - goal[0], act[1] - goal[1], act[2] - goal[2]);
    const double track = std::hypot(act[0] - ref[0], act[1] - ref[1], act[2] - ref[2]);
    csv << t << ", " << ref[0] << ", " << ref[1] << ", " << ref[2] << ", " << act[0] << ", " << act[1] << ", "
        << act[2] << ", " << goal_err << ", " << 2.0 + std::sin(t) << ", " << 1.0 - 0.3 * t << ", " << track << ", "
        << 0.01 * t << "\n";
    qpos_csv << t;
    for (const double v : q) qpos_csv << ", " << v;
    // The plate is parked far to the left until it is teleported above the hand at t = 1 s.
    if (t >= 1.0) qpos_csv << ", " << start[0] << ", " << start[1] << ", " << start[2] + 0.12 << "\n";
    else qpos_csv << ", 0, 5, 1\n";
  }
  char stem[32];
  std::snprintf(stem, sizeof stem, "trial_%04d", trial);
  if (options.trial_csv) write(dir / (std::string(stem) + ".csv"), csv.str());
  if (options.qpos) write(dir / (std::string(stem) + "_qpos.csv"), qpos_csv.str());
  mj_deleteData(data);
  mj_deleteModel(model);
}

std::vector<double> omega_of_trial(int trial, int dims) {
  // A deterministic spread over the bounds, converging to the optimum at trial 7.
  std::vector<double> omega{0.03 + 0.012 * trial, 1.25 - 0.06 * trial};
  if (trial == kNominalTrial) omega = {0.0625, 1.25};
  for (int k = 2; k < dims; ++k) omega.push_back(0.1 * k + 0.01 * trial);
  return omega;
}

// summary.json as a real BO run with the paper's preset writes it (record::write_run_summary,
// the writer optimize uses): "optimizer" is the optimiser's own name, "bo-paper".
void write_summary(const fs::path& dir, int n) {
  record::RunSummary s;
  s.scenario = "obstacle_avoidance";
  s.scenario_file = std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml";
  s.scene_model = scene_model_path().string();
  s.robot_model = (fs::path(WBTUNE_SOURCE_DIR) / "models" / "icub_fixed.xml").string();
  s.omega_names = {"z'", "t'"};
  s.omega_units = {"m", "s"};
  s.lower = {-0.1, 0.25};
  s.upper = {0.35, 2.4};
  for (int k = 2; k < n; ++k) {
    s.omega_names.push_back("w_" + std::to_string(k));
    s.omega_units.push_back("");
    s.lower.push_back(0.0);
    s.upper.push_back(1.0);
  }
  s.snapshot_times = {0.5, 1.0, 1.5, 2.5};
  s.camera = {std::array<double, 3>{0.0, -0.1, 0.75}, 1.7, 150.0, -15.0};
  s.preset = "paper";
  s.optimizer = "bo-paper";
  s.nominal = {kNominalTrial, false, 0.1, omega_of_trial(kNominalTrial, n), 1.0, false};
  s.optimized = {kOptimizedTrial, true, 0.02, omega_of_trial(kOptimizedTrial, n), 0.35, false};
  s.trials = kTrials;
  s.trials_to_success = kOptimizedTrial;
  s.failed_trials = record::RunFailedTrials{{0, 0, 6}, {0, 0, 6}};  // the trials before it fail their goal
  s.confidence = 99.2;
  s.converged = true;
  s.sim_s = 72.2;
  s.rollout_wall_s = 2.41;
  s.rollout_realtime_factor = 30.0;
  s.wall_s = 20.1;
  record::OptimizationEnd& end = s.optimisation.emplace();
  end.seed = 1;
  end.recommended = s.optimized;
  end.stop_reason = "confidence 99.2 % reached the target";
  end.cost_scalings = {250.0, 12.0};
  record::write_run_summary(dir / "summary.json", s);
}

// surrogate.json as optimize writes it (record::write_surrogate_record). Mean: a bowl around the
// optimum; std: small near samples, large away from them.
void write_surrogate(const fs::path& dir, int n) {
  record::SurrogateRecord g;
  g.names = {"z'", "t'"};
  g.optimum = omega_of_trial(kOptimizedTrial, n);
  for (int i = 0; i < 46; ++i) g.x.push_back(-0.1 + 0.01 * i);
  for (int j = 0; j < 44; ++j) g.y.push_back(0.25 + 0.05 * j);
  for (int trial = 0; trial < kTrials; ++trial) {
    g.samples.push_back(omega_of_trial(trial, n));
    g.costs.push_back(trial == kOptimizedTrial ? 0.35 : 1.0);
  }
  for (const double y : g.y) {
    std::vector<double> mean_row, std_row;
    for (const double x : g.x) {
      const double dx = (x - g.optimum[0]) / 0.15, dy = (y - g.optimum[1]) / 0.8;
      mean_row.push_back(0.35 + dx * dx + dy * dy + 0.2 * std::sin(8.0 * x));
      double nearest = 1e9;
      for (const std::vector<double>& sample : g.samples) {
        const double ex = (x - sample[0]) / 0.1, ey = (y - sample[1]) / 0.5;
        nearest = std::min(nearest, ex * ex + ey * ey);
      }
      std_row.push_back(0.05 + 0.5 * (1.0 - std::exp(-nearest)));
    }
    g.mean.push_back(mean_row);
    g.std.push_back(std_row);
  }
  for (int k = 2; k < n; ++k) g.slice_fixed[k] = g.optimum[static_cast<std::size_t>(k)];
  record::write_surrogate_record(dir / "surrogate.json", g);
}

}  // namespace

fs::path scene_model_path() { return fs::path(WBTUNE_SOURCE_DIR) / "models" / "scene_obstacle.xml"; }

fs::path make_results_dir(const std::string& name, const FixtureOptions& options) {
  const fs::path dir = fs::temp_directory_path() / ("wbtune_report_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int n = options.omega_dims;

  json names = json::array({"z'", "t'"});
  for (int k = 2; k < n; ++k) names.push_back("w_" + std::to_string(k));
  write_summary(dir, n);

  std::string lines;
  for (int trial = 0; trial < kTrials; ++trial) {
    const bool success = trial == kOptimizedTrial;
    const double cost = success ? 0.35 : 1.0 + 0.5 * std::sin(1.7 * trial) + (trial == 3 ? 6.0 : 0.0);
    // Every field `wbtune optimize` writes (record/trial_record.hpp), as it writes them.
    json record = {{"trial", trial},
                   {"omega", omega_of_trial(trial, n)},
                   {"omega_names", names},
                   {"cost", {{"tracking", 0.4 * cost}, {"goal", 0.5 * cost}, {"energy", 0.1 * cost}, {"j_T", 12.0 * cost},
                             {"j_T_normalised", cost}, {"objective", cost}}},
                   {"success", success},
                   {"goal_error_m", success ? 0.02 : 0.1 + 0.01 * trial},
                   {"goal_m", {0.3, -0.1, 0.9}},
                   {"fell", false},
                   {"failure", success ? json(nullptr) : json(trial == 3 ? "hand stuck under the <plate>" : "goal not reached in 10 s")},
                   {"degraded_control_steps", 0},
                   {"sim_s", success ? 2.2 : 10.0},
                   {"rollout_wall_s", success ? 0.08 : 0.33},
                   {"bo_update_s", trial == 0 ? 0.0 : 0.01 * trial},
                   {"confidence", trial < 2 ? json(nullptr) : json(50.0 + 7.0 * trial)},
                   {"replay", false},
                   {"cost_scalings", {{"first_trial_max_energy", 250.0}, {"first_trial_total", 12.0}}}};
    // Trial 0 without the closest approach and the goal, as in logs written before they were logged.
    if (trial > 0) record["closest_goal_error_m"] = success ? 0.02 : 0.05 + 0.001 * trial;
    if (trial == 0) record.erase("goal_m");
    // Two trials chosen with a failure classifier, the second when no candidate met its bound.
    if (trial == 5 || trial == 6) {
      record["predicted_failure_probability"] = trial == 5 ? 0.125 : 0.375;
      record["safety_bound_met"] = trial == 5;
    }
    lines += record.dump() + "\n";
  }
  if (options.half_written_last_line) lines += R"({"trial": 8, "omega": [0.1, 1.0], "cost": {"track)";
  write(dir / "trials.jsonl", lines);

  write_trial_files(dir, kNominalTrial, true, options);
  write_trial_files(dir, kOptimizedTrial, false, options);

  if (options.surrogate) write_surrogate(dir, n);
  return dir;
}

}  // namespace wbtune::report::testing
