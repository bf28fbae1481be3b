#pragma once
// The parts of the Python module wbtune, each in its own file, and the Scenario handle they
// share. module.cpp assembles them and maps wbtune::Error to the Python exception wbtune.Error.
#include "wbtune/scenario/trial_runner.hpp"

#include <pybind11/pybind11.h>

#include <memory>

namespace wbtune::python {

namespace py = pybind11;

// A loaded scenario; immutable, so trials may run without the GIL.
struct PyScenario {
  std::shared_ptr<const scenario::TrialRunner> runner;

  // omega from Python: finite numbers, one per variable, inside the bounds; wbtune.Error otherwise.
  Eigen::VectorXd checked_omega(const py::handle& value) const;
  py::object rollout(const py::object& omega, const py::object& out) const;
};

void bind_scenario(py::module_& m);  // Scenario, Scenario.load, Scenario.rollout
void bind_optimize(py::module_& m);  // optimize(), movie()
void bind_bo(py::module_& m);        // BayesianOptimizer (ask/tell)

}  // namespace wbtune::python
