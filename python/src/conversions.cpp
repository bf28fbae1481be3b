#include "conversions.hpp"

#include "wbtune/common/error.hpp"

#include <cmath>

namespace wbtune::python {

namespace {

std::string type_name(const py::handle& value) { return py::str(py::type::handle_of(value).attr("__name__")); }

void check_finite(const double* values, Eigen::Index size, const std::string& name) {
  for (Eigen::Index i = 0; i < size; ++i)
    if (!std::isfinite(values[i]))
      throw Error(name + ": value " + std::to_string(i + 1) + " is " + (std::isnan(values[i]) ? "NaN" : "infinite") +
                  "; expected finite numbers");
}

// Any array-like of numbers as a C-contiguous float64 array; TypeError naming `name` otherwise.
py::array_t<double, py::array::c_style> as_float_array(const py::handle& value, const std::string& name) {
  if (value.is_none() || py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) || py::isinstance<py::dict>(value))
    throw py::type_error(name + ": expected a sequence of numbers, got " + type_name(value));
  py::array array;
  try {
    array = py::module_::import("numpy").attr("asarray")(value);
  } catch (const py::error_already_set&) {
    throw py::type_error(name + ": expected a sequence of numbers, got " + type_name(value));
  }
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(name + ": expected a sequence of numbers, got " + type_name(value) + " of dtype " +
                         std::string(py::str(array.dtype())));
  return py::array_t<double, py::array::c_style>::ensure(array);
}

}  // namespace

Eigen::VectorXd to_vector(const py::handle& value, const std::string& name, Eigen::Index expected_size) {
  const auto array = as_float_array(value, name);
  if (array.ndim() != 1)
    throw py::type_error(name + ": expected a 1-D sequence of numbers, got an array of " + std::to_string(array.ndim()) +
                         " dimensions");
  const auto size = static_cast<Eigen::Index>(array.shape(0));
  if (expected_size >= 0 && size != expected_size)
    throw Error(name + ": " + std::to_string(size) + " values, expected " + std::to_string(expected_size));
  if (size == 0) throw Error(name + ": empty; expected at least one number");
  check_finite(array.data(), size, name);
  return Eigen::Map<const Eigen::VectorXd>(array.data(), size);
}

Eigen::MatrixXd to_matrix(const py::handle& value, const std::string& name, Eigen::Index columns) {
  const auto array = as_float_array(value, name);
  if (array.ndim() == 1) return to_vector(value, name, columns).transpose();
  if (array.ndim() != 2)
    throw py::type_error(name + ": expected a 2-D array of numbers, got " + std::to_string(array.ndim()) + " dimensions");
  const auto rows = static_cast<Eigen::Index>(array.shape(0));
  if (static_cast<Eigen::Index>(array.shape(1)) != columns)
    throw Error(name + ": rows of " + std::to_string(array.shape(1)) + " values, expected " + std::to_string(columns));
  check_finite(array.data(), rows * columns, name);
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(array.data(), rows, columns);
}

double to_number(const py::handle& value, const std::string& name) {
  const bool number = py::isinstance<py::int_>(value) || py::hasattr(value, "__float__");  // float, NumPy scalars
  if (!number || py::isinstance<py::bool_>(value) || py::isinstance<py::str>(value))
    throw py::type_error(name + ": expected a number, got " + type_name(value));
  const double x = value.cast<double>();
  if (!std::isfinite(x)) throw Error(name + ": " + std::string(std::isnan(x) ? "NaN" : "infinite") + "; expected a finite number");
  return x;
}

std::string to_path(const py::handle& value, const std::string& name) {
  if (!py::isinstance<py::str>(value) && !py::hasattr(value, "__fspath__"))
    throw py::type_error(name + ": expected a path (str or os.PathLike), got " + type_name(value));
  const py::object path = py::module_::import("os").attr("fspath")(value);
  if (!py::isinstance<py::str>(path)) throw py::type_error(name + ": expected a str path, got " + type_name(path));
  return path.cast<std::string>();
}

py::array_t<double> to_numpy(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> to_numpy(const Eigen::MatrixXd& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) view(r, c) = m(r, c);
  return out;
}

py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

nlohmann::json to_json(const py::handle& value, const std::string& name) {
  std::string text;
  try {
    text = py::module_::import("json").attr("dumps")(value, py::arg("allow_nan") = false).cast<std::string>();
  } catch (const py::error_already_set& e) {
    throw py::type_error(name + ": not representable as JSON (" + std::string(e.what()) + ")");
  }
  return nlohmann::json::parse(text);
}

}  // namespace wbtune::python
