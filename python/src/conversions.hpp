#pragma once
// Checked conversions between Python values and the C++ types of the bindings. A bad value
// raises a Python exception whose message starts with the argument's name: TypeError for the
// wrong kind of object, wbtune.Error (a ValueError) for a wrong length or a non-finite number.
// JSON values (summaries, trial records, BO state) cross as Python dicts via the json module.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

namespace wbtune::python {

namespace py = pybind11;

// A 1-D sequence of finite numbers (list, tuple, NumPy array). `expected_size` < 0: any size >= 1.
Eigen::VectorXd to_vector(const py::handle& value, const std::string& name, Eigen::Index expected_size = -1);
// A 2-D array of finite numbers with `columns` columns (a 1-D one of that length is one row).
Eigen::MatrixXd to_matrix(const py::handle& value, const std::string& name, Eigen::Index columns);
// A finite float (int or float, not bool).
double to_number(const py::handle& value, const std::string& name);
// A str or os.PathLike.
std::string to_path(const py::handle& value, const std::string& name);

py::array_t<double> to_numpy(const Eigen::VectorXd& v);
py::array_t<double> to_numpy(const Eigen::MatrixXd& m);

py::object to_python(const nlohmann::json& j);
nlohmann::json to_json(const py::handle& value, const std::string& name);

}  // namespace wbtune::python
