// wbtune.Scenario: a loaded scenario (its optimisation variables, bounds, nominal omega) and
// single trials of it (rollout) with their cost components and time series as NumPy arrays.
#include "bindings.hpp"

#include "conversions.hpp"
#include "trial_program.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/common/trial_log_columns.hpp"
#include "wbtune/io/scratch_folder.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/optim/rollout_task.hpp"
#include "wbtune/report/csv_table.hpp"
#include "wbtune/report/results_reader.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <filesystem>
#include <string_view>

namespace wbtune::python {

namespace fs = std::filesystem;

namespace {

// The columns of trial_0000.csv whose names start with `prefix`, as an N x k array, and their names.
std::pair<py::array_t<double>, py::list> columns_with_prefix(const report::CsvTable& table, std::string_view prefix) {
  std::vector<std::size_t> picked;
  py::list names;
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    if (table.columns[c].rfind(prefix, 0) == 0) {
      picked.push_back(c);
      names.append(table.columns[c].substr(prefix.size()));
    }
  Eigen::MatrixXd values(static_cast<Eigen::Index>(table.rows.size()), static_cast<Eigen::Index>(picked.size()));
  for (std::size_t r = 0; r < table.rows.size(); ++r)
    for (std::size_t k = 0; k < picked.size(); ++k)
      values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = table.rows[r][picked[k]];
  return {to_numpy(values), names};
}

Eigen::MatrixXd columns_named(const report::CsvTable& table, const std::vector<std::string_view>& names) {
  Eigen::MatrixXd values(static_cast<Eigen::Index>(table.rows.size()), static_cast<Eigen::Index>(names.size()));
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::size_t c = table.column(names[k]);
    for (std::size_t r = 0; r < table.rows.size(); ++r)
      values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = table.rows[r][c];
  }
  return values;
}

// The per-control-step series of trial_0000.csv, by the column names of
// common/trial_log_columns.hpp.
py::dict trajectories(const report::CsvTable& table) {
  namespace columns = trial_log;
  const auto three = [](const std::array<std::string_view, 3>& names) { return std::vector<std::string_view>(names.begin(), names.end()); };
  py::dict series;
  series["t"] = to_numpy(Eigen::VectorXd(columns_named(table, {columns::kTime}).col(0)));
  series["reference"] = to_numpy(columns_named(table, three(columns::kReference)));
  series["actual"] = to_numpy(columns_named(table, three(columns::kActual)));
  series["goal_error"] = to_numpy(Eigen::VectorXd(columns_named(table, {columns::kGoalError}).col(0)));
  auto [torques, joints] = columns_with_prefix(table, columns::kTorquePrefix);
  series["torques"] = torques;
  series["torque_names"] = joints;
  auto [errors, tasks] = columns_with_prefix(table, columns::kTaskErrorPrefix);
  series["task_errors"] = errors;
  series["task_names"] = tasks;
  return series;
}

// The rollout's trials.jsonl record, read like every other reader does (record/trial_record.hpp).
record::TrialRecord first_trial_record(const std::string& dir) {
  const fs::path path = fs::path(dir) / "trials.jsonl";
  const record::TrialLogFile log = record::read_trial_log(path);
  if (log.records.empty()) throw Error(path.string() + ": the rollout wrote no trial record");
  return log.records.front();
}

// The rollout's record as a namespace: cost (j_T), costs (components),
// success, failure, goal errors, timings, and the trajectories.
py::object rollout_result(const record::TrialRecord& trial, const report::CsvTable& table, const std::string& out) {
  py::dict fields;
  const nlohmann::json json = record::to_json(trial);
  const std::vector<double>& omega = trial.omega;
  fields["omega"] = to_numpy(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(omega.data(), static_cast<Eigen::Index>(omega.size()))));
  fields["cost"] = to_python(json["cost"]["j_T"]);
  fields["costs"] = to_python(json["cost"]);
  for (const char* key : {"success", "failure", "fell", "goal_error_m", "closest_goal_error_m", "degraded_control_steps", "sim_s",
                          "rollout_wall_s"})
    fields[key] = to_python(json[key]);
  const std::array<double, 3> goal = trial.goal_m.value();  // always written by a rollout
  fields["goal"] = to_numpy(Eigen::VectorXd(Eigen::Vector3d(goal[0], goal[1], goal[2])));
  fields["trajectories"] = trajectories(table);
  fields["out"] = out.empty() ? py::object(py::none()) : py::object(py::str(out));
  return py::module_::import("types").attr("SimpleNamespace")(**fields);
}

}  // namespace

Eigen::VectorXd PyScenario::checked_omega(const py::handle& value) const {
  const std::vector<std::string> names = runner->variable_names();
  const Eigen::VectorXd omega = to_vector(value, "omega");
  if (omega.size() != static_cast<Eigen::Index>(names.size()))
    throw Error("omega: " + std::to_string(omega.size()) + " values; the scenario has " + std::to_string(names.size()) +
                " optimisation variables (" + joined(names) + ")");
  try {
    trajectory::OptimizableTrajectory check = runner->default_trajectory();
    check.set_omega(omega);
  } catch (const Error& e) {
    throw Error(std::string("omega: ") + e.what());
  }
  return omega;
}

py::object PyScenario::rollout(const py::object& omega_value, const py::object& out_value) const {
  const Eigen::VectorXd omega = omega_value.is_none() ? runner->default_omega() : checked_omega(omega_value);
  const std::string out = out_value.is_none() ? "" : to_path(out_value, "out");
  std::optional<io::ScratchFolder> scratch;  // without `out`: a folder of its own, removed after
  if (out.empty()) scratch.emplace("wbtune-rollout-");
  const std::string dir = out.empty() ? scratch->path().string() : out;
  record::TrialRecord trial;
  report::CsvTable table;
  {
    py::gil_scoped_release release;  // the trial only reads the runner
    optim::rollout_task(*runner, omega, dir, nullptr);
    trial = first_trial_record(dir);
    table = report::read_csv(report::trial_csv_path(dir, 0));
  }
  return rollout_result(trial, table, out);
}

namespace {

// The context as a dict, name -> value, in declared order.
py::dict context_dict(const scenario::Scenario& s) {
  py::dict d;
  for (std::size_t i = 0; i < s.context.entries.size(); ++i) d[py::str(s.context.entries[i].name)] = s.context.values(static_cast<Eigen::Index>(i));
  return d;
}

// with_context(values=None, **named): the scenario with those context values set.
PyScenario scenario_with_context(const PyScenario& s, const py::object& values, const py::kwargs& named) {
  const scenario::Scenario& base = s.runner->scenario();
  Eigen::VectorXd v = base.context.values;
  const auto set = [&](const py::handle& key, const py::handle& value) {
    if (!py::isinstance<py::str>(key)) throw py::type_error("with_context: context names are strings");
    const std::string name = py::cast<std::string>(key);
    v(base.context.index(name)) = to_number(value, name);
  };
  if (!values.is_none()) {
    if (!py::isinstance<py::dict>(values)) throw py::type_error("with_context: expected a dict of name: value");
    for (const auto& item : py::reinterpret_borrow<py::dict>(values)) set(item.first, item.second);
  }
  for (const auto& item : named) set(item.first, item.second);
  py::gil_scoped_release release;
  return PyScenario{std::make_shared<const scenario::TrialRunner>(scenario::with_context(base, v))};
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario", "A scenario YAML file, loaded (scenarios/README.md describes the format).")
      .def_static(
          "load",
          [](const py::object& path) {
            const std::string file = to_path(path, "path");
            py::gil_scoped_release release;
            return PyScenario{std::make_shared<const scenario::TrialRunner>(scenario::load_scenario(file))};
          },
          py::arg("path"), "Reads and checks a scenario file; raises wbtune.Error naming file, line, key and value.")
      .def_property_readonly("name", [](const PyScenario& s) { return s.runner->scenario().name; })
      .def_property_readonly("file", [](const PyScenario& s) { return s.runner->scenario().file; })
      .def_property_readonly("description", [](const PyScenario& s) { return s.runner->scenario().description; })
      .def_property_readonly("variables", [](const PyScenario& s) { return s.runner->variable_names(); },
                             "Names of the optimisation variables omega, in order.")
      .def_property_readonly("units", [](const PyScenario& s) { return s.runner->variable_units(); })
      .def_property_readonly("lower", [](const PyScenario& s) { return to_numpy(s.runner->bounds().lower); })
      .def_property_readonly("upper", [](const PyScenario& s) { return to_numpy(s.runner->bounds().upper); })
      .def_property_readonly("bounds", [](const PyScenario& s) {
        return py::make_tuple(to_numpy(s.runner->bounds().lower), to_numpy(s.runner->bounds().upper));
      }, "(lower, upper) of omega, real units.")
      .def_property_readonly("nominal_omega", [](const PyScenario& s) { return to_numpy(s.runner->default_omega()); })
      .def_property_readonly("grid_steps", [](const PyScenario& s) { return to_numpy(s.runner->grid_steps()); })
      .def_property_readonly("context", [](const PyScenario& s) { return context_dict(s.runner->scenario()); },
                             "The context values (the file's context: section), name -> value; empty when it declares none.")
      .def_property_readonly("context_ranges", [](const PyScenario& s) {
        py::dict d;
        for (const scenario::ContextEntry& e : s.runner->scenario().context.entries) d[py::str(e.name)] = py::make_tuple(e.low, e.high);
        return d;
      }, "name -> (low, high) of each context entry.")
      .def("with_context", &scenario_with_context, py::arg("values") = py::none(),
           "The same scenario in another instance: with_context({'payload_mass_kg': 1.3}) or with_context(payload_mass_kg=1.3);\n"
           "the names not given keep their values. Raises wbtune.Error for a name the scenario does not declare or a value\n"
           "outside its range (docs/experience.md).")
      .def("play_trial", &play_trial, py::arg("reference"),
           "Plays the robot for a trial reference (as optimize's run_trial is given it) with wbtune's own rollout of its\n"
           "omega: returns the executed log as run_trial returns it, a dict of column arrays with \"qpos\".")
      .def("rollout", &PyScenario::rollout, py::arg("omega") = py::none(), py::arg("out") = py::none(),
           "One trial at omega (default: the nominal one). Writes its logs into `out` (a temporary folder when\n"
           "None) and returns a namespace: cost (the task-quality cost j_T, eq. 11; an optimisation divides it by\n"
           "the nominal trial's), costs (tracking, goal, energy, j_T, and j_T_normalised and objective relative to\n"
           "this trial alone), success, failure, fell, goal_error_m,\n"
           "closest_goal_error_m, goal, sim_s, rollout_wall_s, and trajectories: t, reference and actual (N x 3),\n"
           "goal_error (N), torques (N x joints) with torque_names, task_errors (N x tasks) with task_names.")
      .def("__repr__", [](const PyScenario& s) {
        return "<wbtune.Scenario '" + s.runner->scenario().name + "' omega " + joined(s.runner->variable_names()) + ">";
      });
}

}  // namespace wbtune::python
