#include "wbtune/execution/reference_files.hpp"

#include "wbtune/common/trial_log_columns.hpp"
#include "wbtune/io/file_hash.hpp"
#include "wbtune/record/json_fields.hpp"

#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

namespace wbtune::execution {

namespace {

nlohmann::json vector_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

std::string axes_text(const std::vector<int>& axes) {
  std::string text;
  for (int a : axes) text += "xyz"[a];
  return text;
}

nlohmann::json task_json(const scenario::DrivenReference& d) {
  nlohmann::json points = nlohmann::json::array();
  const Eigen::MatrixXd& p = d.trajectory.points();
  for (Eigen::Index r = 0; r < p.rows(); ++r) points.push_back(vector_json(p.row(r).transpose()));
  return {{"name", d.name},
          {"frame", d.frame},
          {"offset", vector_json(d.offset)},
          {"axes", axes_text(d.axes)},
          {"origin", vector_json(d.origin)},
          {"goal", vector_json(d.goal())},
          {"optimised", d.optimised},
          {"decides_goal", d.decides_goal},
          {"waypoints", {{"times", vector_json(d.trajectory.times())}, {"points", points}}}};
}

nlohmann::json log_columns_json(const scenario::TrialReference& r, const TrialFiles& files) {
  std::vector<std::string> required{std::string(trial_log::kTime)};
  for (auto c : trial_log::kActual) required.emplace_back(c);
  if (r.goal_task().name != r.scored().name)
    for (auto c : trial_log::kGoalActual) required.emplace_back(c);
  for (const std::string& joint : r.torque_joints) required.push_back(trial_log::torque_column(joint));
  std::vector<std::string> optional{std::string(trial_log::kFell), std::string(trial_log::kStopped), std::string(trial_log::kDegraded),
                                    std::string(trial_log::kTaskErrorPrefix) + "<task>"};
  return {{"path", files.log}, {"qpos_path", files.qpos}, {"required_columns", required}, {"optional_columns", optional}};
}

nlohmann::json start_json(const scenario::TrialReference& r) {
  nlohmann::json mocap = nlohmann::json::object();
  for (const auto& [body, position] : r.start_mocap) mocap[body] = vector_json(position);
  return {{"scene", r.scene_file}, {"qpos_names", r.qpos_names}, {"qpos", r.start_qpos}, {"mocap_pos", mocap}};
}

}  // namespace

TrialFiles trial_files(const std::string& stem) {
  return {stem + "_reference.json", stem + "_reference.csv", stem + "_executed.csv", stem + "_executed_qpos.csv",
          stem + "_program.txt"};
}

std::string trial_id(int index, const Eigen::VectorXd& omega) {
  const std::uint64_t hash =
      io::fnv1a(std::string_view(reinterpret_cast<const char*>(omega.data()), sizeof(double) * static_cast<std::size_t>(omega.size())));
  char text[48];
  std::snprintf(text, sizeof text, "trial_%04d-%016llx", index, static_cast<unsigned long long>(hash));
  return text;
}

nlohmann::json reference_json(const scenario::TrialReference& r, int index, const std::string& id, const std::string& scenario_file,
                              const TrialFiles& files) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const scenario::DrivenReference& d : r.driven) tasks.push_back(task_json(d));
  nlohmann::json held = nlohmann::json::array();
  for (const scenario::HeldTask& h : r.held) held.push_back({{"name", h.name}, {"type", h.type}});
  return {{"format", "wbtune-trial-reference"},
          {"version", 1},
          {"trial", index},
          {"trial_id", id},
          {"scenario", std::filesystem::absolute(scenario_file).lexically_normal().string()},
          {"omega", {{"names", r.omega_names}, {"units", r.omega_units}, {"values", vector_json(r.omega)}}},
          {"control_period", r.control_period},
          {"time_limit", r.time_limit},
          {"termination",
           {{"goal_task", r.goal_task().name},
            {"goal_tolerance", r.goal_tolerance},
            {"fall_height", r.fall_height},
            {"fall_tilt", r.fall_tilt},
            {"floating_base", r.floating_base}}},
          {"start", start_json(r)},
          {"tasks", tasks},
          {"held_tasks", held},
          {"reference_csv", std::filesystem::path(files.reference_csv).filename().string()},
          {"log", log_columns_json(r, files)}};
}

std::string reference_csv_text(const scenario::TrialReference& r) {
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);
  out << trial_log::kTime;
  for (const scenario::DrivenReference& d : r.driven)
    for (const char* kind : {"", "v", "a"})
      for (const char axis : {'x', 'y', 'z'}) out << "," << d.name << "_" << kind << axis;
  for (const auto& [body, position] : r.start_mocap)
    for (int axis = 0; axis < 3; ++axis) out << "," << trial_log::mocap_column(body, axis);
  out << "\n";
  const std::vector<double> times = r.control_times();
  for (std::size_t k = 0; k < times.size(); ++k) {
    out << times[k];
    for (const scenario::DrivenReference& d : r.driven) {
      const trajectory::TrajectorySample s = d.sample(times[k]);
      for (const Eigen::VectorXd* v : {&s.position, &s.velocity, &s.acceleration})
        for (Eigen::Index i = 0; i < 3; ++i) out << "," << (*v)(i);
    }
    for (Eigen::Index c = 0; c < r.mocap_series.cols(); ++c) out << "," << r.mocap_series(static_cast<Eigen::Index>(k), c);
    out << "\n";
  }
  return out.str();
}

ReferenceHeader read_reference_header(const std::string& path) {
  const nlohmann::json j = record::read_json_file(path);
  const record::JsonFields f(j, path);
  if (f.string("format") != "wbtune-trial-reference" || f.integer("version") != 1)
    throw Error(path + ": not a wbtune trial reference of version 1 (format '" + f.string("format") + "', version " +
                std::to_string(f.integer("version")) + ")");
  const std::vector<double> omega = f.object("omega").numbers("values");
  const record::JsonFields log = f.object("log");
  return {f.integer("trial"), f.string("trial_id"), f.string("scenario"), log.string("path"), log.string("qpos_path"),
          Eigen::Map<const Eigen::VectorXd>(omega.data(), static_cast<Eigen::Index>(omega.size()))};
}

}  // namespace wbtune::execution
