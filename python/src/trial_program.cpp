#include "trial_program.hpp"

#include "conversions.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/io/scratch_folder.hpp"
#include "wbtune/report/csv_table.hpp"

#include <charconv>
#include <string>
#include <vector>

namespace wbtune::python {

namespace {

py::dict samples_of(const scenario::TrialReference& r) {
  const std::vector<double> times = r.control_times();
  const auto n = static_cast<Eigen::Index>(times.size());
  py::dict samples;
  samples["t"] = to_numpy(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(times.data(), n)));
  for (const scenario::DrivenReference& d : r.driven) {
    Eigen::MatrixXd values(n, 9);
    for (Eigen::Index k = 0; k < n; ++k) {
      const trajectory::TrajectorySample s = d.sample(times[static_cast<std::size_t>(k)]);
      values.row(k) << s.position.transpose(), s.velocity.transpose(), s.acceleration.transpose();
    }
    int column = 0;
    for (const char* kind : {"", "v", "a"})
      for (const char* axis : {"x", "y", "z"}) samples[py::str(d.name + "_" + kind + axis)] = to_numpy(Eigen::VectorXd(values.col(column++)));
  }
  return samples;
}

void append_number(std::string& out, double v) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
  out.append(text, ec == std::errc() ? end : text);
}

// A dict of equally long 1-D columns as CSV text; an empty string and `why` set when the columns
// do not make a table (a refusal: the trial may be run again).
std::string columns_csv(const py::dict& columns, const std::string& what, std::string& why) {
  std::vector<std::string> names;
  std::vector<py::array_t<double, py::array::c_style | py::array::forcecast>> values;
  for (const auto& [key, value] : columns) {
    if (!py::isinstance<py::str>(key)) throw py::type_error(what + ": a column name is not a str: " + std::string(py::repr(key)));
    const std::string name = key.cast<std::string>();
    if (name == "qpos") continue;
    auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!array) throw py::type_error(what + ": column '" + name + "' is not an array of numbers");
    if (array.ndim() != 1) {
      why = what + ": column '" + name + "' has " + std::to_string(array.ndim()) + " dimensions; a column is 1-D";
      return {};
    }
    if (!values.empty() && array.shape(0) != values.front().shape(0)) {
      why = what + ": column '" + name + "' has " + std::to_string(array.shape(0)) + " values, column '" + names.front() + "' " +
            std::to_string(values.front().shape(0));
      return {};
    }
    names.push_back(name);
    values.push_back(array);
  }
  std::string text;
  for (std::size_t c = 0; c < names.size(); ++c) text += (c ? "," : "") + names[c];
  text += "\n";
  const py::ssize_t rows = values.empty() ? 0 : values.front().shape(0);
  for (py::ssize_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < values.size(); ++c) {
      if (c) text += ',';
      append_number(text, values[c].at(r));
    }
    text += "\n";
  }
  return text;
}

execution::TrialAnswer answer_from(const py::object& result, int index) {
  const std::string what = "run_trial's answer for trial " + std::to_string(index);
  if (!py::isinstance<py::dict>(result))
    throw py::type_error(what + ": expected a dict of the log's columns (NumPy arrays), got " +
                         std::string(py::str(result.get_type().attr("__name__"))));
  const py::dict columns = result.cast<py::dict>();
  execution::TrialAnswer answer;
  std::string why;
  answer.log_text = columns_csv(columns, what, why);
  if (!why.empty()) return execution::TrialAnswer::refused(why);
  if (columns.contains("qpos")) {
    const py::object qpos = columns["qpos"];
    if (!py::isinstance<py::dict>(qpos)) throw py::type_error(what + ": 'qpos' is not a dict of columns");
    answer.qpos_text = columns_csv(qpos.cast<py::dict>(), what + ", qpos", why);
    if (!why.empty()) return execution::TrialAnswer::refused(why);
  }
  answer.kind = execution::TrialAnswer::Kind::Log;
  return answer;
}

py::dict table_dict(const report::CsvTable& table) {
  py::dict d;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(table.rows.size()));
    for (std::size_t r = 0; r < table.rows.size(); ++r) v(static_cast<Eigen::Index>(r)) = table.rows[r][c];
    d[py::str(table.columns[c])] = to_numpy(v);
  }
  return d;
}

}  // namespace

std::unique_ptr<execution::FunctionExecutor> python_trial_executor(const py::object& run_trial, int attempts, std::exception_ptr& raised) {
  if (!PyCallable_Check(run_trial.ptr()))
    throw py::type_error("run_trial: expected a callable taking the trial's reference (a dict), got " +
                         std::string(py::str(run_trial.get_type().attr("__name__"))));
  const auto call = [run_trial, &raised](const execution::TrialRequest& request) {
    py::gil_scoped_acquire acquire;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C: KeyboardInterrupt
      py::dict reference = to_python(request.reference_json).cast<py::dict>();
      reference["samples"] = samples_of(request.reference);
      return answer_from(run_trial(reference), request.index);
    } catch (py::error_already_set&) {
      raised = std::current_exception();
      throw PythonRaised{};
    } catch (py::builtin_exception&) {
      raised = std::current_exception();
      throw PythonRaised{};
    }
  };
  return std::make_unique<execution::FunctionExecutor>(call, "run_trial", attempts);
}

py::dict play_trial(const PyScenario& scenario, const py::dict& reference) {
  if (!reference.contains("omega") || !py::isinstance<py::dict>(reference["omega"]) ||
      !reference["omega"].cast<py::dict>().contains("values"))
    throw Error("reference: no omega.values (expected a trial's reference dict, as run_trial is given it)");
  const Eigen::VectorXd omega = scenario.checked_omega(reference["omega"]["values"]);
  const io::ScratchFolder scratch("wbtune-play-trial-");
  scenario::TrialLogFiles logs;
  logs.executed_csv = (scratch.path() / "executed.csv").string();
  logs.qpos_csv = (scratch.path() / "qpos.csv").string();
  {
    py::gil_scoped_release release;
    scenario.runner->run(omega, logs);
  }
  py::dict log = table_dict(report::read_csv(logs.executed_csv));
  log["qpos"] = table_dict(report::read_csv(logs.qpos_csv));
  return log;
}

}  // namespace wbtune::python
