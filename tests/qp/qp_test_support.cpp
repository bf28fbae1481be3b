#include "qp_test_support.hpp"

#include <optimization.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace wbtune::qp::test {

namespace {

double inf_norm(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

// Adds the residuals of rows  lower <= a_i x <= upper  with multipliers y.
void check_rows(const Eigen::MatrixXd& A, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                const Eigen::VectorXd& y, const Eigen::VectorXd& x, double y_scale, KktResiduals& out) {
  const double x_scale = std::max(1.0, inf_norm(x));
  const Eigen::VectorXd Ax = A * x;
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    const double lo = lower[i], hi = upper[i];
    const double scale = 1.0 + A.row(i).cwiseAbs().sum() * x_scale +
                         std::max(std::isfinite(lo) ? std::abs(lo) : 0.0, std::isfinite(hi) ? std::abs(hi) : 0.0);
    out.primal = std::max(out.primal, std::max({0.0, lo - Ax[i], Ax[i] - hi}) / scale);
    if (y[i] > 0.0) {
      if (!std::isfinite(hi)) out.dual = std::max(out.dual, y[i] / y_scale);
      else out.complementarity = std::max(out.complementarity, y[i] * std::abs(hi - Ax[i]) / (y_scale * scale));
    } else if (y[i] < 0.0) {
      if (!std::isfinite(lo)) out.dual = std::max(out.dual, -y[i] / y_scale);
      else out.complementarity = std::max(out.complementarity, -y[i] * std::abs(Ax[i] - lo) / (y_scale * scale));
    }
  }
}

}  // namespace

double KktResiduals::worst() const { return std::max({stationarity, primal, dual, complementarity}); }

KktResiduals kkt_residuals(const QpProblem& p, const QpResult& r) {
  KktResiduals out;
  const Eigen::Index n = p.H.rows();
  const Eigen::VectorXd& x = r.x;
  Eigen::VectorXd y_x = r.y_x.size() ? r.y_x : Eigen::VectorXd::Zero(n);
  // (A_eq or C without rows may also have no columns.)
  const Eigen::VectorXd Hx = p.H * x;
  const Eigen::VectorXd Ay = p.A_eq.rows() ? Eigen::VectorXd(p.A_eq.transpose() * r.y_eq) : Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd Cy = p.C.rows() ? Eigen::VectorXd(p.C.transpose() * r.y_in) : Eigen::VectorXd::Zero(n);
  const double terms = 1.0 + std::max({inf_norm(Hx), inf_norm(p.g), inf_norm(Ay), inf_norm(Cy), inf_norm(y_x)});
  out.stationarity = inf_norm(Hx + p.g + Ay + Cy + y_x) / terms;

  const double y_scale = 1.0 + std::max({inf_norm(r.y_eq), inf_norm(r.y_in), inf_norm(y_x)});
  // Equalities: both sides equal; their multipliers may have either sign.
  const Eigen::VectorXd free_y = Eigen::VectorXd::Zero(p.A_eq.rows());
  if (p.A_eq.rows()) check_rows(p.A_eq, p.b_eq, p.b_eq, free_y, x, y_scale, out);
  if (p.C.rows()) check_rows(p.C, p.c_lower, p.c_upper, r.y_in, x, y_scale, out);
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::VectorXd lo = p.x_lower.size() ? p.x_lower : Eigen::VectorXd::Constant(n, -inf);
  const Eigen::VectorXd hi = p.x_upper.size() ? p.x_upper : Eigen::VectorXd::Constant(n, inf);
  check_rows(Eigen::MatrixXd::Identity(n, n), lo, hi, y_x, x, y_scale, out);
  return out;
}

std::optional<Eigen::VectorXd> alglib_solution(const QpProblem& p) {
  const auto n = static_cast<alglib::ae_int_t>(p.H.rows());
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  alglib::minqpstate state;
  alglib::minqpcreate(n, state);
  const RowMajor H = p.H;
  alglib::real_2d_array a;
  a.setcontent(n, n, H.data());
  alglib::minqpsetquadraticterm(state, a, false);
  alglib::real_1d_array b;
  b.setcontent(n, p.g.data());
  alglib::minqpsetlinearterm(state, b);

  const double inf = std::numeric_limits<double>::infinity();
  auto finite_or = [](double v, double replacement) { return std::isfinite(v) ? v : replacement; };
  alglib::real_1d_array bl, bu;
  bl.setlength(n);
  bu.setlength(n);
  for (alglib::ae_int_t i = 0; i < n; ++i) {
    bl[i] = p.x_lower.size() ? finite_or(p.x_lower[i], alglib::fp_neginf) : alglib::fp_neginf;
    bu[i] = p.x_upper.size() ? finite_or(p.x_upper[i], alglib::fp_posinf) : alglib::fp_posinf;
  }
  alglib::minqpsetbc(state, bl, bu);

  const Eigen::Index m = p.A_eq.rows() + p.C.rows();
  if (m > 0) {
    RowMajor rows(m, p.H.rows());
    rows << p.A_eq, p.C;
    Eigen::VectorXd lower(m), upper(m);
    lower << p.b_eq, p.c_lower;
    upper << p.b_eq, p.c_upper;
    alglib::real_2d_array c;
    c.setcontent(static_cast<alglib::ae_int_t>(m), n, rows.data());
    alglib::real_1d_array al, au;
    al.setlength(static_cast<alglib::ae_int_t>(m));
    au.setlength(static_cast<alglib::ae_int_t>(m));
    for (Eigen::Index i = 0; i < m; ++i) {
      al[static_cast<alglib::ae_int_t>(i)] = lower[i] == -inf ? alglib::fp_neginf : lower[i];
      au[static_cast<alglib::ae_int_t>(i)] = upper[i] == inf ? alglib::fp_posinf : upper[i];
    }
    alglib::minqpsetlc2dense(state, c, al, au);
  }
  alglib::minqpsetscaleautodiag(state);
  alglib::minqpsetalgodenseipm(state, 1e-12);
  alglib::minqpoptimize(state);
  alglib::real_1d_array x;
  alglib::minqpreport report;
  alglib::minqpresults(state, x, report);
  if (report.terminationtype <= 0) return std::nullopt;
  Eigen::VectorXd out(p.H.rows());
  for (alglib::ae_int_t i = 0; i < n; ++i) out[static_cast<Eigen::Index>(i)] = x[i];
  return out;
}

double objective(const QpProblem& p, const Eigen::VectorXd& x) { return 0.5 * x.dot(p.H * x) + p.g.dot(x); }

double relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return inf_norm(a - b) / (1.0 + inf_norm(b));
}

RandomQpSpec many_active_spec() {
  RandomQpSpec spec;
  spec.variables = 70;
  spec.equalities = 38;
  spec.inequality_rows = 100;
  spec.bounded_variables = 26;
  spec.active = 30;
  spec.two_sided_fraction = 0.5;
  spec.condition = 1e6;
  return spec;
}

}  // namespace wbtune::qp::test
