// The Python module wbtune: Scenario (load, rollout), optimize, movie, BayesianOptimizer.
// Every wbtune::Error becomes wbtune.Error (a ValueError) with the command line's message.
#include "bindings.hpp"

#include "wbtune/common/error.hpp"

#include <mujoco/mujoco.h>

#include <iostream>

PYBIND11_MODULE(wbtune, m) {
  m.doc() = "wbtune: whole-body-control trials in MuJoCo and Bayesian optimisation of their waypoints";
  m.attr("__version__") = "0.1.0";
  static pybind11::exception<wbtune::Error> error(m, "Error", PyExc_ValueError);
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const wbtune::Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });
  // As the command line: MuJoCo warnings go to stderr, not to MUJOCO_LOG.TXT in the working folder.
  mju_user_warning = [](const char* message) { std::cerr << "mujoco: warning: " << message << "\n"; };
  wbtune::python::bind_scenario(m);
  wbtune::python::bind_optimize(m);
  wbtune::python::bind_bo(m);
}
