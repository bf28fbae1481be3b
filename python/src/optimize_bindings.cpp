// wbtune.optimize(): Algorithm 1 on a scenario, writing the same results directory as
// `wbtune optimize` (trials, summary, movie, report), and wbtune.movie() as `wbtune movie`.
// The C++ work runs without the GIL; on_trial and Ctrl-C are handled between trials.
#include "bindings.hpp"

#include "conversions.hpp"
#include "trial_program.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/optim/experience_link.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/optimizers/optimizer_registry.hpp"
#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/report/movie.hpp"
#include "wbtune/report/write_report.hpp"

#include <exception>
#include <filesystem>
#include <iostream>

namespace wbtune::python {

namespace {

void warn(const std::string& message) {
  py::module_::import("warnings").attr("warn")(message, py::module_::import("builtins").attr("RuntimeWarning"), 2);
}

std::string checked_choice(const py::object& value, const std::string& name, const std::vector<std::string>& choices) {
  if (!py::isinstance<py::str>(value)) throw py::type_error(name + ": expected a str, got " + std::string(py::str(value.get_type().attr("__name__"))));
  const std::string text = value.cast<std::string>();
  for (const auto& c : choices)
    if (c == text) return text;
  throw Error(name + ": '" + text + "' is not one of " + wbtune::joined(choices));
}

long long checked_int(const py::object& value, const std::string& name, long long minimum) {
  if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value))
    throw py::type_error(name + ": expected an int, got " + std::string(py::str(value.get_type().attr("__name__"))));
  const long long n = value.cast<long long>();
  if (n < minimum) throw Error(name + ": expected a whole number >= " + std::to_string(minimum) + ", got " + std::to_string(n));
  return n;
}

optim::TaskOptimizationOptions options_from(const py::object& optimizer, const py::object& preset, const py::object& max_trials,
                                            const py::object& seed, const py::object& parallel, const std::string& out,
                                            bool resume) {
  optim::TaskOptimizationOptions options;
  options.out_dir = out;
  if (!optimizer.is_none()) options.optimizer = checked_choice(optimizer, "optimizer", optimizers::optimizer_names());
  if (!preset.is_none()) options.preset = checked_choice(preset, "preset", optimizers::preset_names());
  if (!max_trials.is_none()) options.max_trials = static_cast<int>(checked_int(max_trials, "max_trials", 1));
  if (!seed.is_none()) options.seed = static_cast<std::uint64_t>(checked_int(seed, "seed", 0));
  options.parallel = static_cast<int>(checked_int(parallel, "parallel", 1));
  options.resume = resume;
  return options;
}

// The movie and the report, as `wbtune optimize` makes them: a failure is a warning.
std::vector<std::string> write_movie_and_report(const std::string& out, bool movie, bool report) {
  std::vector<std::string> warnings;
  if (movie) {
    try {
      report::write_movie(out, std::filesystem::path(out) / report::kNominalVsOptimisedMovie);
    } catch (const Error& e) {
      warnings.push_back("the movie could not be written: " + std::string(e.what()));
    }
  }
  if (report) {
    try {
      for (const std::string& w : report::write_report(out).warnings) warnings.push_back("report warning: " + w);
    } catch (const Error& e) {
      warnings.push_back("the report could not be written: " + std::string(e.what()));
    }
  }
  return warnings;
}

py::object optimize(const PyScenario& scenario, const py::object& out_value, const py::object& optimizer, const py::object& preset,
                    const py::object& max_trials, const py::object& seed, const py::object& parallel, const py::object& on_trial,
                    bool report, bool movie, bool progress, bool resume, const py::object& run_trial, const py::object& trial_attempts,
                    const py::object& experience, bool experience_read_only) {
  const std::string out = to_path(out_value, "out");
  if (!on_trial.is_none() && !PyCallable_Check(on_trial.ptr()))
    throw py::type_error("on_trial: expected a callable taking one dict, got " + std::string(py::str(on_trial.get_type().attr("__name__"))));
  optim::TaskOptimizationOptions options = options_from(optimizer, preset, max_trials, seed, parallel, out, resume);
  if (progress) options.progress = &std::cout;
  if (!experience.is_none()) options.experience = optim::ExperienceOptions{to_path(experience, "experience"), !experience_read_only, {}};
  std::exception_ptr raised;
  std::unique_ptr<execution::FunctionExecutor> executor;
  if (!run_trial.is_none()) {
    executor = python_trial_executor(run_trial, static_cast<int>(checked_int(trial_attempts, "trial_attempts", 1)), raised);
    options.executor = executor.get();
  }
  options.on_trial = [&](const record::TrialRecord& trial) {
    py::gil_scoped_acquire acquire;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C: KeyboardInterrupt
      if (!on_trial.is_none()) on_trial(to_python(record::to_json(trial)));  // the trials.jsonl line as a dict
    } catch (py::error_already_set&) {
      raised = std::current_exception();
      throw PythonRaised{};
    }
  };
  record::RunSummary summary;
  std::vector<std::string> warnings;
  try {
    py::gil_scoped_release release;
    summary = optim::optimize_task(*scenario.runner, options);
  } catch (const PythonRaised&) {
    std::rethrow_exception(raised);
  }
  {
    py::gil_scoped_release release;
    warnings = write_movie_and_report(out, movie, report);
  }
  for (const std::string& w : warnings) warn(w);
  return to_python(record::to_json(summary));  // summary.json's keys (record/run_summary.hpp)
}

py::object movie(const py::object& dir_value, const py::object& out_value, const py::object& trials, const py::object& speed) {
  report::MovieOptions options;
  const std::string dir = to_path(dir_value, "dir");
  const std::string out = to_path(out_value, "out");
  if (!trials.is_none()) {
    if (!py::isinstance<py::sequence>(trials) || py::isinstance<py::str>(trials))
      throw py::type_error("trials: expected a sequence of trial numbers");
    for (const py::handle t : trials) options.trials.push_back(static_cast<int>(checked_int(py::reinterpret_borrow<py::object>(t), "trials", 0)));
  }
  if (!speed.is_none()) options.speed = to_number(speed, "speed");
  report::MovieResult result;
  {
    py::gil_scoped_release release;
    result = report::write_movie(dir, out, options);
  }
  py::dict d;
  d["file"] = result.file.string();
  d["trials"] = result.trials;
  d["width"] = result.width;
  d["height"] = result.height;
  d["frames"] = result.frames;
  d["duration_s"] = result.duration_s;
  d["sim_s"] = result.sim_s;
  d["wall_s"] = result.wall_s;
  return d;
}

// recommend(scenario, experience): what the store says to try first, as `wbtune recommend`.
py::object recommend(const PyScenario& scenario, const py::object& experience_value) {
  const std::string store_path = to_path(experience_value, "experience");
  optim::StoreAdvice advice;
  {
    py::gil_scoped_release release;
    advice = optim::store_advice(*scenario.runner, store_path);
  }
  const experience::Recommendation& r = advice.recommendation;
  py::dict d;
  d["omega"] = to_numpy(r.omega);
  d["omega_names"] = scenario.runner->variable_names();
  d["success_probability"] = r.success_probability;
  d["predicted_goal_error_m"] = r.goal_error_m;
  d["trials"] = advice.trials;
  return d;
}

}  // namespace

void bind_optimize(py::module_& m) {
  m.def("optimize", &optimize, py::arg("scenario"), py::kw_only(), py::arg("out"), py::arg("optimizer") = py::none(),
        py::arg("preset") = py::none(), py::arg("max_trials") = py::none(), py::arg("seed") = py::none(),
        py::arg("parallel") = 1, py::arg("on_trial") = py::none(), py::arg("report") = true, py::arg("movie") = true, py::arg("progress") = false,
        py::arg("resume") = false, py::arg("run_trial") = py::none(), py::arg("trial_attempts") = 3,
        py::arg("experience") = py::none(), py::arg("experience_read_only") = false,
        "Optimises the scenario's waypoints (paper Algorithm 1) like `wbtune optimize`, writing the same files into\n"
        "`out` (trials.jsonl, trial_NNNN*.csv, run.json, summary.json, surrogate.json, nominal_vs_optimised.mp4 unless\n"
        "movie=False, report.html unless report=False). optimizer, preset, max_trials, seed override the scenario's;\n"
        "parallel=N runs N trials at a time in worker processes (the optimiser proposes batches, as --parallel N).\n"
        "on_trial(record) is called after each trial with its trials.jsonl record (a dict); an exception it raises\n"
        "stops the run and propagates. Returns summary.json as a dict. A movie or report that cannot be made is a\n"
        "RuntimeWarning, as on the command line.\n"
        "run_trial(reference) runs each trial instead of wbtune's own rollout (a robot, another simulator): it gets\n"
        "the trial's reference (a dict: omega, the tasks' waypoints, \"samples\" with the references at every\n"
        "control time as arrays, the log's required columns) and returns the executed log as a dict of 1-D arrays\n"
        "(t, act_x, act_y, act_z, tau_<joint>..., optionally fell, stopped, degraded, and \"qpos\": a dict for the\n"
        "report's frames). A log that is refused is asked for again, up to trial_attempts times in all\n"
        "(docs/external-trials.md).\n"
        "experience=FILE warm-starts the run from an experience store of this scenario and adds its trials to it\n"
        "(unless experience_read_only=True; docs/experience.md).");
  m.def("recommend", &recommend, py::arg("scenario"), py::kw_only(), py::arg("experience"),
        "The omega an experience store finds most likely to succeed in the scenario's context (scenario.with_context\n"
        "picks another), without running anything: a dict with omega, omega_names, success_probability,\n"
        "predicted_goal_error_m and trials (the store's).");
  m.def("movie", &movie, py::arg("dir"), py::arg("out"), py::arg("trials") = py::none(), py::arg("speed") = py::none(),
        "Renders trials of a results directory side by side into an MP4 like `wbtune movie` (needs ffmpeg on PATH);\n"
        "trials default to the nominal and the optimised one. Returns what was written (frames, size, timings).");
}

}  // namespace wbtune::python
