#include "wbtune/qp/qp_io.hpp"

#include "wbtune/common/error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace wbtune::qp {

namespace {

constexpr const char* kFormat = "wbtune-qp-1";

nlohmann::json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

nlohmann::json vector_json(const Eigen::VectorXd& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(number(v[i]));
  return out;
}

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) out.push_back(vector_json(m.row(i).transpose()));
  return out;
}

class Reader {
 public:
  Reader(const nlohmann::json& root, const std::string& source) : root_(root), source_(source) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Error(source_ + ": field \"" + field + "\": " + what);
  }

  double value(const nlohmann::json& j, const std::string& where) const {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
      const std::string s = j.get<std::string>();
      if (s == "inf" || s == "+inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
      if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    }
    fail(where, "expected a number or one of \"inf\", \"-inf\", \"nan\", got " + j.dump());
  }

  const nlohmann::json& field(const std::string& name) const {
    if (!root_.contains(name)) fail(name, "missing");
    return root_.at(name);
  }

  Eigen::VectorXd vector(const std::string& name, bool optional = false) const {
    if (optional && !root_.contains(name)) return {};
    const nlohmann::json& j = field(name);
    if (!j.is_array()) fail(name, "expected a list of numbers");
    Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
    for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = value(j[i], name + "[" + std::to_string(i) + "]");
    return v;
  }

  // `cols` is the expected row length; an empty list is a 0 x cols matrix.
  Eigen::MatrixXd matrix(const std::string& name, Eigen::Index cols) const {
    const nlohmann::json& j = field(name);
    if (!j.is_array()) fail(name, "expected a list of rows");
    Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), cols);
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string where = name + "[" + std::to_string(i) + "]";
      if (!j[i].is_array() || static_cast<Eigen::Index>(j[i].size()) != cols)
        fail(where, "expected a row of " + std::to_string(cols) + " numbers (the number of variables)");
      for (std::size_t k = 0; k < j[i].size(); ++k)
        m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = value(j[i][k], where + "[" + std::to_string(k) + "]");
    }
    return m;
  }

 private:
  const nlohmann::json& root_;
  std::string source_;
};

std::optional<QpStatus> status_from_string(const std::string& s) {
  for (QpStatus status : {QpStatus::Optimal, QpStatus::Infeasible, QpStatus::MaxIterations, QpStatus::NotConvex,
                          QpStatus::InvalidInput})
    if (to_string(status) == s) return status;
  return std::nullopt;
}

}  // namespace

std::string qp_to_json_string(const RecordedQp& recorded) {
  const QpProblem& p = recorded.problem;
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["note"] = recorded.note;
  if (recorded.expected_status) j["expected_status"] = to_string(*recorded.expected_status);
  j["H"] = matrix_json(p.H);
  j["g"] = vector_json(p.g);
  j["A_eq"] = matrix_json(p.A_eq);
  j["b_eq"] = vector_json(p.b_eq);
  j["C"] = matrix_json(p.C);
  j["c_lower"] = vector_json(p.c_lower);
  j["c_upper"] = vector_json(p.c_upper);
  if (p.x_lower.size()) j["x_lower"] = vector_json(p.x_lower);
  if (p.x_upper.size()) j["x_upper"] = vector_json(p.x_upper);
  return j.dump(1) + "\n";
}

RecordedQp qp_from_json_string(const std::string& text, const std::string& source) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(source + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) throw Error(source + ": expected a JSON object with the fields of a QP");
  const Reader read(root, source);
  const nlohmann::json& format = read.field("format");
  if (!format.is_string() || format.get<std::string>() != kFormat)
    read.fail("format", std::string("expected \"") + kFormat + "\", got " + format.dump());
  RecordedQp out;
  if (root.contains("note")) {
    if (!root["note"].is_string()) read.fail("note", "expected a string");
    out.note = root["note"].get<std::string>();
  }
  if (root.contains("expected_status")) {
    const nlohmann::json& s = root["expected_status"];
    out.expected_status = s.is_string() ? status_from_string(s.get<std::string>()) : std::nullopt;
    if (!out.expected_status)
      read.fail("expected_status", "expected one of Optimal, Infeasible, MaxIterations, NotConvex, InvalidInput, got " +
                                       s.dump());
  }
  QpProblem& p = out.problem;
  const nlohmann::json& H = read.field("H");
  if (!H.is_array()) read.fail("H", "expected a list of rows");
  const auto n = static_cast<Eigen::Index>(H.size());
  p.H = read.matrix("H", n);
  p.g = read.vector("g");
  p.A_eq = read.matrix("A_eq", n);
  p.b_eq = read.vector("b_eq");
  p.C = read.matrix("C", n);
  p.c_lower = read.vector("c_lower");
  p.c_upper = read.vector("c_upper");
  p.x_lower = read.vector("x_lower", true);
  p.x_upper = read.vector("x_upper", true);
  return out;
}

void save_qp(const std::string& path, const QpProblem& problem, const std::string& note,
             std::optional<QpStatus> expected_status) {
  std::ofstream file(path);
  if (!file) throw Error(path + ": cannot open for writing");
  file << qp_to_json_string({problem, note, expected_status});
  if (!file) throw Error(path + ": write failed");
}

RecordedQp load_qp(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw Error(path + ": cannot open for reading");
  std::ostringstream text;
  text << file.rdbuf();
  return qp_from_json_string(text.str(), path);
}

}  // namespace wbtune::qp
