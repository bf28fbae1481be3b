#pragma once
// The Python side of trials run outside wbtune: `optimize(..., run_trial=f)` hands each trial's
// reference to f and takes its log back as NumPy arrays (execution/function_executor.hpp), and
// `Scenario.play_trial(reference)` plays the robot with wbtune's own rollout, answering as f would.
#include "bindings.hpp"

#include "wbtune/execution/function_executor.hpp"

#include <exception>
#include <memory>

namespace wbtune::python {

// Thrown through the C++ loop to end it when Python raised; the Python exception is kept in
// `raised` and re-raised once the GIL is held again.
struct PythonRaised {};

// The executor that calls run_trial(reference) with the GIL held. The reference is the trial's
// reference JSON as a dict with "samples": {"t": array, "TASK_x": array, ..., "TASK_ax": ...}
// (the sampled references of the CSV); run_trial returns a dict of the log's columns, each a
// 1-D array of one length (optionally "qpos": a dict of the qpos log's columns). A return value
// that is not such a dict is a TypeError, which ends the run.
std::unique_ptr<execution::FunctionExecutor> python_trial_executor(const py::object& run_trial, int attempts, std::exception_ptr& raised);

// Scenario.play_trial(reference): wbtune's own rollout of the reference's omega, as a dict of
// the executed log's columns (arrays) with "qpos".
py::dict play_trial(const PyScenario& scenario, const py::dict& reference);

}  // namespace wbtune::python
