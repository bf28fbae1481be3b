// `wbtune bench qp`: the dense active-set QP solver on problems of the controller's size
// (70 variables, 38 equalities, 100 two-/one-sided rows, 26 bounded variables, ~30 active),
// cold and warm-started on a slowly varying sequence, against one Eigen LDLT solve of the
// KKT system of the same size (the cost floor of any active-set step).
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/qp/active_set_solver.hpp"
#include "wbtune/qp/random_qp.hpp"

#include <Eigen/Cholesky>

#include <chrono>
#include <iostream>
#include <random>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double microseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

struct Options {
  bool json = false;
  int problems = 40;
  int steps = 300;
  unsigned seed = 2016;
};

void run(const Options& o) {
  using namespace wbtune::qp;
  if (o.problems < 1 || o.steps < 2) throw wbtune::Error("bench qp: --problems must be >= 1 and --steps >= 2");
  std::mt19937_64 rng(o.seed);
  const RandomQpSpec spec = controller_sized_spec();

  // Cold: independent problems, no warm start.
  ActiveSetSettings cold_settings;
  cold_settings.warm_start = false;
  ActiveSetSolver cold(cold_settings);
  std::vector<double> cold_us, cold_iterations;
  int active_total = 0;
  std::vector<QpProblem> problems;
  for (int k = 0; k < o.problems; ++k) problems.push_back(make_known_optimum_qp(spec, rng).problem);
  for (const QpProblem& p : problems) {
    const auto start = Clock::now();
    const QpResult r = cold.solve(p);
    cold_us.push_back(microseconds_since(start));
    if (r.status != QpStatus::Optimal) throw wbtune::Error("bench qp: cold solve failed: " + r.message);
    cold_iterations.push_back(r.iterations);
    for (Eigen::Index i = 0; i < r.y_in.size(); ++i) active_total += r.y_in[i] != 0.0;
    for (Eigen::Index i = 0; i < r.y_x.size(); ++i) active_total += r.y_x[i] != 0.0;
  }

  // Warm: a slowly varying sequence (g drifts by up to 30% of its size over ~125 steps).
  const std::vector<QpProblem> sequence =
      make_slowly_varying_sequence(problems.front(), o.steps, 0.3, 0.02, 0.05, rng);
  ActiveSetSolver warm;
  std::vector<double> warm_us, warm_iterations;
  int warm_direct = 0;  // warm solves that kept the previous active set (one factorisation, no iteration)
  for (std::size_t k = 0; k < sequence.size(); ++k) {
    const auto start = Clock::now();
    const QpResult r = warm.solve(sequence[k]);
    const double us = microseconds_since(start);
    if (r.status != QpStatus::Optimal) throw wbtune::Error("bench qp: warm solve failed: " + r.message);
    if (k == 0) continue;  // the first one is a cold solve
    warm_us.push_back(us);
    warm_iterations.push_back(r.iterations);
    warm_direct += r.direct_warm_start;
  }

  // KKT system of an equality-constrained QP with the equalities and 30 active rows.
  const QpProblem& p = problems.front();
  const int n = p.variables(), m = static_cast<int>(p.A_eq.rows()) + spec.active;
  Eigen::MatrixXd N(m, n);
  N << p.A_eq, p.C.topRows(spec.active);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = p.H;
  K.topRightCorner(n, m) = N.transpose();
  K.bottomLeftCorner(m, n) = N;
  Eigen::VectorXd rhs(n + m);
  rhs << -p.g, N * Eigen::VectorXd::Ones(n);
  std::vector<double> kkt_us;
  double kkt_residual = 0.0;
  for (int k = 0; k < 200; ++k) {
    const auto start = Clock::now();
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(K);
    const Eigen::VectorXd solution = ldlt.solve(rhs);
    kkt_us.push_back(microseconds_since(start));
    kkt_residual = (K * solution - rhs).norm() / (1.0 + rhs.norm());
  }

  // The same on QPs with the controller's structure and weights (H spans ~10 decades).
  std::vector<double> structured_cold_us, structured_cold_iterations, structured_warm_us, structured_warm_iterations;
  int structured_warm_direct = 0;
  std::vector<QpProblem> structured;
  for (int k = 0; k < o.problems; ++k) structured.push_back(make_controller_structured_qp(rng));
  for (const QpProblem& q : structured) {
    const auto start = Clock::now();
    const QpResult r = cold.solve(q);
    const double us = microseconds_since(start);
    if (r.status != QpStatus::Optimal) continue;  // random dynamics can make the torque bounds infeasible
    structured_cold_us.push_back(us);
    structured_cold_iterations.push_back(r.iterations);
  }
  if (structured_cold_us.empty()) throw wbtune::Error("bench qp: no feasible controller-structured problem");
  {
    std::size_t first_feasible = 0;
    while (cold.solve(structured[first_feasible]).status != QpStatus::Optimal) ++first_feasible;
    const std::vector<QpProblem> drift =
        make_slowly_varying_sequence(structured[first_feasible], o.steps, 0.3, 0.02, 0.05, rng);
    ActiveSetSolver structured_warm;
    for (std::size_t k = 0; k < drift.size(); ++k) {
      const auto start = Clock::now();
      const QpResult r = structured_warm.solve(drift[k]);
      const double us = microseconds_since(start);
      if (r.status != QpStatus::Optimal || k == 0) continue;
      structured_warm_us.push_back(us);
      structured_warm_iterations.push_back(r.iterations);
      structured_warm_direct += r.direct_warm_start;
    }
    if (structured_warm_us.empty()) throw wbtune::Error("bench qp: the controller-structured sequence is infeasible");
  }

  using wbtune::cli::quantile;
  nlohmann::json figures;
  figures["qp_variables"] = n;
  figures["qp_equalities"] = p.A_eq.rows();
  figures["qp_inequality_rows"] = p.C.rows();
  figures["qp_active_mean"] = static_cast<double>(active_total) / static_cast<double>(problems.size());
  figures["qp_cold_us_median"] = quantile(cold_us, 0.5);
  figures["qp_cold_us_p90"] = quantile(cold_us, 0.9);
  figures["qp_cold_iterations_median"] = quantile(cold_iterations, 0.5);
  figures["qp_cold_iterations_p90"] = quantile(cold_iterations, 0.9);
  figures["qp_warm_us_median"] = quantile(warm_us, 0.5);
  figures["qp_warm_us_p90"] = quantile(warm_us, 0.9);
  figures["qp_warm_iterations_median"] = quantile(warm_iterations, 0.5);
  figures["qp_warm_iterations_p90"] = quantile(warm_iterations, 0.9);
  figures["qp_warm_direct_fraction"] = static_cast<double>(warm_direct) / static_cast<double>(warm_us.size());
  figures["structured_feasible"] = structured_cold_us.size();
  figures["structured_cold_us_median"] = quantile(structured_cold_us, 0.5);
  figures["structured_cold_iterations_median"] = quantile(structured_cold_iterations, 0.5);
  figures["structured_warm_us_median"] = quantile(structured_warm_us, 0.5);
  figures["structured_warm_iterations_median"] = quantile(structured_warm_iterations, 0.5);
  figures["structured_warm_direct_fraction"] =
      static_cast<double>(structured_warm_direct) / static_cast<double>(structured_warm_us.size());
  figures["kkt_size"] = n + m;
  figures["kkt_solve_us_median"] = quantile(kkt_us, 0.5);
  figures["kkt_relative_residual"] = kkt_residual;
  figures["cold_over_kkt"] = quantile(cold_us, 0.5) / quantile(kkt_us, 0.5);
  figures["warm_over_kkt"] = quantile(warm_us, 0.5) / quantile(kkt_us, 0.5);
  if (!o.json)
    std::cout << "QP solver on " << problems.size() << " cold problems and a warm sequence of " << sequence.size()
              << " steps:\n";
  wbtune::cli::print_bench_result(figures, o.json);
}

const wbtune::cli::RegisterCommand registration{
    {"bench", "qp", "Dense active-set QP: cold and warm solve times vs an Eigen KKT solve (controller size)",
     [](CLI::App& app) {
       static Options options;
       app.add_flag("--json", options.json, "print the figures as one JSON object on the last line");
       app.add_option("--problems", options.problems, "number of random problems solved cold")->capture_default_str();
       app.add_option("--steps", options.steps, "length of the slowly varying warm-start sequence")->capture_default_str();
       app.add_option("--seed", options.seed, "random seed")->capture_default_str();
       app.callback([] { run(options); });
     }}};

}  // namespace
