// wbtune.BayesianOptimizer: the BO engine (bo/bayesian_optimizer.hpp) on its own, ask/tell over
// NumPy arrays for any Python function, with its full state saved and restored as JSON.
#include "bindings.hpp"
#include "conversions.hpp"

#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/record/bo_settings_json.hpp"
#include "wbtune/record/bo_state_json.hpp"

#include <algorithm>

#include <fstream>
#include <sstream>

namespace wbtune::python {

namespace {

bo::BayesianOptimizer make_bo(const py::object& lower_value, const py::object& upper_value, const py::object& preset,
                              const py::object& settings, const py::object& default_point, const py::object& seed) {
  const Eigen::VectorXd lower = to_vector(lower_value, "lower");
  const Eigen::VectorXd upper = to_vector(upper_value, "upper", lower.size());
  const std::vector<std::string> presets = bo::preset_names();
  if (!py::isinstance<py::str>(preset)) throw py::type_error("preset: expected one of " + joined(presets));
  const std::string preset_name = preset.cast<std::string>();
  if (std::find(presets.begin(), presets.end(), preset_name) == presets.end())
    throw Error("preset: '" + preset_name + "' is not one of " + joined(presets));
  bo::Settings s = bo::preset_settings(preset_name);
  if (!settings.is_none()) {
    if (!py::isinstance<py::dict>(settings)) throw py::type_error("settings: expected a dict of bo settings (partial)");
    try {
      s = record::bo_settings_from_json(to_json(settings, "settings"), s);
    } catch (const Error& e) {
      throw Error(std::string("settings: ") + e.what());
    }
  }
  if (!seed.is_none()) {
    if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed) || seed.cast<long long>() < 0)
      throw py::type_error("seed: expected an int >= 0");
    s.seed = seed.cast<std::uint64_t>();
  }
  std::optional<Eigen::VectorXd> point;
  if (!default_point.is_none()) point = to_vector(default_point, "default_point", lower.size());
  try {
    return bo::BayesianOptimizer(bo::SearchSpace(lower, upper), s, point);
  } catch (const Error& e) {
    throw Error(std::string("BayesianOptimizer: ") + e.what());
  }
}

bo::BayesianOptimizer restore(const py::object& state) {
  nlohmann::json j;
  if (py::isinstance<py::str>(state)) {
    try {
      j = nlohmann::json::parse(state.cast<std::string>());
    } catch (const nlohmann::json::exception& e) {
      throw Error(std::string("state: not JSON (") + e.what() + ")");
    }
  } else if (py::isinstance<py::dict>(state)) {
    j = to_json(state, "state");
  } else {
    throw py::type_error("state: expected a JSON str or a dict (from to_json)");
  }
  try {
    return bo::BayesianOptimizer::from_state(record::bo_state_from_json(j));
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("state: not a BayesianOptimizer state (") + e.what() + ")");
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read the optimiser state");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

using BoClass = py::class_<bo::BayesianOptimizer>;

// The constructor, the search space and the settings.
void bind_construction(BoClass& c) {
  c.def(py::init(&make_bo), py::arg("lower"), py::arg("upper"), py::arg("preset") = "default",
        py::arg("settings") = py::none(), py::arg("default_point") = py::none(), py::arg("seed") = py::none(),
        "lower, upper: bounds (real units). preset: 'paper' or 'default'. settings: a partial dict of bo settings\n"
        "on top of the preset (the keys of .settings). default_point: evaluated first when given.")
      .def_property_readonly("dimension", &bo::BayesianOptimizer::dimension)
      .def_property_readonly("lower", [](const bo::BayesianOptimizer& b) { return to_numpy(b.space().lower()); })
      .def_property_readonly("upper", [](const bo::BayesianOptimizer& b) { return to_numpy(b.space().upper()); })
      .def_property_readonly("settings", [](const bo::BayesianOptimizer& b) { return to_python(record::to_json(b.settings())); });
}

// The ask/tell loop and when to stop it.
void bind_ask_tell(BoClass& c) {
  c.def("ask", [](bo::BayesianOptimizer& b) {
          Eigen::VectorXd x;
          {
            py::gil_scoped_release release;
            x = b.suggest();
          }
          return to_numpy(x);
        },
        "The next point to evaluate (the same until the next tell).")
      .def("tell", [](bo::BayesianOptimizer& b, const py::object& x, const py::object& y, bool failed) {
             const Eigen::VectorXd point = to_vector(x, "x", b.dimension());
             const double value = to_number(y, "y");
             try {
               b.space().check_point(point, "x");
             } catch (const Error& e) {
               throw Error(e.what());
             }
             py::gil_scoped_release release;
             b.observe(point, value, failed);
           },
           py::arg("x"), py::arg("y"), py::arg("failed") = false,
           "Adds the cost y observed at x; failed=True for a trial that ended abnormally (a fall), "
           "whose y is a penalty (settings failures) and which the failure classifier learns from.")
      .def_property_readonly("evaluation_count", [](const bo::BayesianOptimizer& b) { return b.evaluation_count(); })
      .def_property_readonly("should_stop", &bo::BayesianOptimizer::should_stop)
      .def_property_readonly("stop_reason", &bo::BayesianOptimizer::stop_reason)
      .def_property_readonly("stop_before_running", &bo::BayesianOptimizer::stop_before_running,
                             "After ask(): why the point just asked for is not worth evaluating (the "
                             "acquisition's optimum repeats an observation; settings stopping.stop_at_repeat); "
                             "empty otherwise.")
      .def_property_readonly("confidence", &bo::BayesianOptimizer::confidence, "Of the last BO suggestion, percent.")
      .def_property_readonly("predicted_failure_probability",
                             [](const bo::BayesianOptimizer& b) -> py::object {
                               if (!b.last_safety()) return py::none();
                               return py::float_(b.last_safety()->failure_probability);
                             },
                             "After ask(): the failure classifier's prediction for the point (settings safety, "
                             "with floating_base_only false), None without a classifier.")
      .def_property_readonly("safety_bound_met",
                             [](const bo::BayesianOptimizer& b) -> py::object {
                               if (!b.last_safety()) return py::none();
                               return py::bool_(b.last_safety()->meets_bound);
                             },
                             "After ask(): False when no candidate met safety.max_failure_probability and the "
                             "least risky point was asked for; None without a classifier.");
}

// What the optimiser has learnt: the best point, the recommendation, the data, the surrogate.
void bind_results(BoClass& c) {
  c.def("best", [](const bo::BayesianOptimizer& b) {
          const bo::Observation o = b.best();
          return py::make_tuple(to_numpy(o.x), o.y);
        },
        "(x, y) of the lowest observed cost.")
      .def("recommendation", [](const bo::BayesianOptimizer& b) { return to_numpy(b.recommendation()); })
      .def("observations", [](const bo::BayesianOptimizer& b) {
             Eigen::MatrixXd xs(static_cast<Eigen::Index>(b.observations().size()), b.dimension());
             Eigen::VectorXd ys(xs.rows());
             for (Eigen::Index i = 0; i < xs.rows(); ++i) {
               xs.row(i) = b.observations()[static_cast<std::size_t>(i)].x.transpose();
               ys(i) = b.observations()[static_cast<std::size_t>(i)].y;
             }
             return py::make_tuple(to_numpy(xs), to_numpy(ys));
           },
           "(X, y): the observed points (rows) and costs.")
      .def("predict", [](const bo::BayesianOptimizer& b, const py::object& points) {
             const Eigen::MatrixXd p = to_matrix(points, "points", b.dimension());
             Eigen::VectorXd mean, variance;
             {
               py::gil_scoped_release release;
               b.predict(p, mean, variance);
             }
             return py::make_tuple(to_numpy(mean), to_numpy(variance));
           },
           py::arg("points"), "(mean, variance) of the surrogate at points (rows, real units).");
}

// The full state as JSON, in memory or in a file.
void bind_state(BoClass& c) {
  c.def("to_json", [](const bo::BayesianOptimizer& b) { return record::to_json(b.state()).dump(); },
        "The full state as a JSON string; from_json restores an optimiser that asks exactly the same.")
      .def_static("from_json", &restore, py::arg("state"))
      .def("save", [](const bo::BayesianOptimizer& b, const py::object& path) {
             const std::string file = to_path(path, "path");
             std::ofstream out(file);
             if (!out) throw Error(file + ": cannot write the optimiser state");
             out << record::to_json(b.state()).dump(1) << "\n";
             if (!out) throw Error(file + ": write failed");
           },
           py::arg("path"))
      .def_static("load", [](const py::object& path) { return restore(py::str(read_text(to_path(path, "path")))); },
                  py::arg("path"));
}

}  // namespace

void bind_bo(py::module_& m) {
  BoClass c(m, "BayesianOptimizer",
            "Ask/tell Bayesian optimisation (minimisation) of any function over a box:\n"
            "  bo = wbtune.BayesianOptimizer(lower, upper, preset='default', seed=1)\n"
            "  while not bo.should_stop and bo.evaluation_count < 30:\n"
            "      x = bo.ask(); bo.tell(x, f(x))\n"
            "  bo.recommendation()");
  bind_construction(c);
  bind_ask_tell(c);
  bind_results(c);
  bind_state(c);
}

}  // namespace wbtune::python
