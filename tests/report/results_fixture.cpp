#include "results_fixture.hpp"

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

}  // namespace

fs::path scene_model_path() { return fs::path(WBTUNE_SOURCE_DIR) / "models" / "scene_obstacle.xml"; }

fs::path make_results_dir(const std::string& name, const FixtureOptions& options) {
  const fs::path dir = fs::temp_directory_path() / ("wbtune_report_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int n = options.omega_dims;

  json names = json::array({"z'", "t'"}), units = json::array({"m", "s"}), lower = json::array({-0.1, 0.25}),
       upper = json::array({0.35, 2.4});
  for (int k = 2; k < n; ++k) {
    names.push_back("w_" + std::to_string(k));
    units.push_back("");
    lower.push_back(0.0);
    upper.push_back(1.0);
  }
  json summary = {
      {"scenario", "obstacle_avoidance"},
      {"scenario_file", std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml"},
      {"scene_model", scene_model_path().string()},
      {"preset", "paper"},
      {"optimizer", "bo"},
      {"seed", 1},
      {"omega_names", names},
      {"omega_units", units},
      {"bounds", {{"lower", lower}, {"upper", upper}}},
      {"nominal", {{"trial", kNominalTrial}, {"success", false}, {"goal_error_m", 0.1}, {"omega", omega_of_trial(0, n)}}},
      {"optimized",
       {{"trial", kOptimizedTrial}, {"success", true}, {"goal_error_m", 0.02}, {"omega", omega_of_trial(7, n)}}},
      {"trials", kTrials},
      {"trials_to_success", 7},
      {"converged", true},
      {"confidence", 99.2},
      {"wall_s", 20.1},
      {"rollout_realtime_factor", 30.0},
      {"snapshot_times", {0.5, 1.0, 1.5, 2.5}},
      {"camera", {{"lookat", {0.0, -0.1, 0.75}}, {"distance", 1.7}, {"azimuth", 150}, {"elevation", -15}}}};
  write(dir / "summary.json", summary.dump(2));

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
    lines += record.dump() + "\n";
  }
  if (options.half_written_last_line) lines += R"({"trial": 8, "omega": [0.1, 1.0], "cost": {"track)";
  write(dir / "trials.jsonl", lines);

  write_trial_files(dir, kNominalTrial, true, options);
  write_trial_files(dir, kOptimizedTrial, false, options);

  if (options.surrogate) {
    // Mean: a bowl around the optimum; std: small near samples, large away from them.
    const std::vector<double> optimum = omega_of_trial(kOptimizedTrial, n);
    json x = json::array(), y = json::array(), mean = json::array(), stdev = json::array(), samples = json::array(),
         costs = json::array();
    for (int i = 0; i < 46; ++i) x.push_back(-0.1 + 0.01 * i);
    for (int j = 0; j < 44; ++j) y.push_back(0.25 + 0.05 * j);
    for (int trial = 0; trial < kTrials; ++trial) {
      samples.push_back(omega_of_trial(trial, n));
      costs.push_back(trial == kOptimizedTrial ? 0.35 : 1.0);
    }
    for (const auto& yj : y) {
      json mean_row = json::array(), std_row = json::array();
      for (const auto& xi : x) {
        const double dx = (xi.get<double>() - optimum[0]) / 0.15, dy = (yj.get<double>() - optimum[1]) / 0.8;
        mean_row.push_back(0.35 + dx * dx + dy * dy + 0.2 * std::sin(8.0 * xi.get<double>()));
        double nearest = 1e9;
        for (const auto& s : samples) {
          const double ex = (xi.get<double>() - s[0].get<double>()) / 0.1, ey = (yj.get<double>() - s[1].get<double>()) / 0.5;
          nearest = std::min(nearest, ex * ex + ey * ey);
        }
        std_row.push_back(0.05 + 0.5 * (1.0 - std::exp(-nearest)));
      }
      mean.push_back(mean_row);
      stdev.push_back(std_row);
    }
    json surrogate = {{"dims", {0, 1}}, {"names", {"z'", "t'"}}, {"x", x},       {"y", y},
                      {"mean", mean},   {"std", stdev},          {"samples", samples}, {"costs", costs},
                      {"optimum", optimum}, {"slice", nullptr}};
    if (n > 2) {
      json fixed = json::object();
      for (int k = 2; k < n; ++k) fixed[std::to_string(k)] = optimum[static_cast<std::size_t>(k)];
      surrogate["slice"] = {{"fixed", fixed}};
    }
    write(dir / "surrogate.json", surrogate.dump());
  }
  return dir;
}

}  // namespace wbtune::report::testing
