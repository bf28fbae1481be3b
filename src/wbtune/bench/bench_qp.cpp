// `wbtune bench qp`: the dense active-set QP solver on random problems of a shape the
// whole-body controller builds today (controller_qp_shapes() in qp/random_qp.hpp, whose
// dimensions test_qp_shapes checks against the controller). By default `floating_icub`, the
// heavy-weight scenario's QP: floating-base iCub standing, both legs eliminated, 50 variables,
// 6 equalities, 84 rows (44 two-sided), 20 bounded variables, 1 side active (the trial's
// median); `--shape` picks another. Solved cold, then warm-started along a sequence whose g
// drifts by up to 30 % (harsher than the controller's steps: `bench control` reports its real
// QPs, nearly all of them solved by the direct warm start), against one Eigen LDLT solve of
// the KKT system of the same size (the cost floor of any active-set step). Then the same on
// make_controller_structured_qp: an older, larger formulation (70 variables, torques among
// them) that the controller no longer builds, kept for its badly scaled H.
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/qp/active_set_solver.hpp"
#include "wbtune/qp/random_qp.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace wbtune::qp;
using Clock = std::chrono::steady_clock;

double microseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

struct Options {
  bool json = false;
  int problems = 40;
  int steps = 300;
  unsigned seed = 2016;
  std::string shape = "floating_icub";
};

struct SolveTimes {
  std::vector<double> us, iterations;
  int direct = 0;          // warm solves that kept the previous active set (one factorisation, no iteration)
  double active_mean = 0;  // cold: mean number of inequality sides active with a nonzero multiplier
};

// Independent problems, each solved cold; throws on a failed solve.
SolveTimes time_cold(const std::vector<QpProblem>& problems) {
  ActiveSetSettings settings;
  settings.warm_start = false;
  ActiveSetSolver cold(settings);
  SolveTimes t;
  int active_total = 0;
  for (const QpProblem& p : problems) {
    const auto start = Clock::now();
    const QpResult r = cold.solve(p);
    t.us.push_back(microseconds_since(start));
    if (r.status != QpStatus::Optimal) throw wbtune::Error("bench qp: cold solve failed: " + r.message);
    t.iterations.push_back(r.iterations);
    for (Eigen::Index i = 0; i < r.y_in.size(); ++i) active_total += r.y_in[i] != 0.0;
    for (Eigen::Index i = 0; i < r.y_x.size(); ++i) active_total += r.y_x[i] != 0.0;
  }
  t.active_mean = static_cast<double>(active_total) / static_cast<double>(problems.size());
  return t;
}

// A sequence solved in order by one warm-started solver; its first solve (a cold one) is not
// counted. A failed solve throws, or with `skip_failures` is left out.
SolveTimes time_warm_sequence(const std::vector<QpProblem>& sequence, bool skip_failures) {
  ActiveSetSolver warm;
  SolveTimes t;
  for (std::size_t k = 0; k < sequence.size(); ++k) {
    const auto start = Clock::now();
    const QpResult r = warm.solve(sequence[k]);
    const double us = microseconds_since(start);
    if (r.status != QpStatus::Optimal && !skip_failures)
      throw wbtune::Error("bench qp: warm solve failed: " + r.message);
    if (r.status != QpStatus::Optimal || k == 0) continue;
    t.us.push_back(us);
    t.iterations.push_back(r.iterations);
    t.direct += r.direct_warm_start;
  }
  return t;
}

struct KktFloor {
  int size = 0;
  std::vector<double> us;
  double residual = 0.0;
};

// LDLT solves of the KKT system of an equality-constrained QP with p's equalities and its
// first `active` rows of C: what one step of any active-set method at this size costs at least.
KktFloor time_kkt_floor(const QpProblem& p, int active) {
  const int n = p.variables(), m = static_cast<int>(p.A_eq.rows()) + active;
  Eigen::MatrixXd N(m, n);
  N << p.A_eq, p.C.topRows(active);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = p.H;
  K.topRightCorner(n, m) = N.transpose();
  K.bottomLeftCorner(m, n) = N;
  Eigen::VectorXd rhs(n + m);
  rhs << -p.g, N * Eigen::VectorXd::Ones(n);
  KktFloor floor;
  floor.size = n + m;
  for (int k = 0; k < 200; ++k) {
    const auto start = Clock::now();
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(K);
    const Eigen::VectorXd solution = ldlt.solve(rhs);
    floor.us.push_back(microseconds_since(start));
    floor.residual = (K * solution - rhs).norm() / (1.0 + rhs.norm());
  }
  return floor;
}

// make_controller_structured_qp problems solved cold (the infeasible ones left out: random
// dynamics can make the torque bounds infeasible), then a sequence drifting from the first
// feasible one, warm-started. Drawn from a generator of their own, so that they are the same
// problems whichever shape the first part times.
void time_structured(const Options& o, SolveTimes& cold_times, SolveTimes& warm_times) {
  std::mt19937_64 rng(o.seed + 1);
  std::vector<QpProblem> structured;
  for (int k = 0; k < o.problems; ++k) structured.push_back(make_controller_structured_qp(rng));
  ActiveSetSettings settings;
  settings.warm_start = false;
  ActiveSetSolver cold(settings);
  std::size_t first_feasible = structured.size();
  for (std::size_t k = 0; k < structured.size(); ++k) {
    const auto start = Clock::now();
    const QpResult r = cold.solve(structured[k]);
    const double us = microseconds_since(start);
    if (r.status != QpStatus::Optimal) continue;
    first_feasible = std::min(first_feasible, k);
    cold_times.us.push_back(us);
    cold_times.iterations.push_back(r.iterations);
  }
  if (cold_times.us.empty()) throw wbtune::Error("bench qp: no feasible controller-structured problem");
  const std::vector<QpProblem> drift =
      make_slowly_varying_sequence(structured[first_feasible], o.steps, 0.3, 0.02, 0.05, rng);
  warm_times = time_warm_sequence(drift, true);
  if (warm_times.us.empty()) throw wbtune::Error("bench qp: the controller-structured sequence is infeasible");
}

double fraction(int count, std::size_t of) { return static_cast<double>(count) / static_cast<double>(of); }

// The figures of the timed shape: which controller QP it stands for, and the dimensions of
// the first problem drawn (its two-sided rows are drawn with the shape's fraction).
void add_shape_figures(wbtune::record::BenchFigures& figures, const ControllerQpShape& shape, const QpProblem& p) {
  int two_sided = 0;
  for (Eigen::Index i = 0; i < p.C.rows(); ++i) two_sided += std::isfinite(p.c_lower[i]) && std::isfinite(p.c_upper[i]);
  figures.set("qp_shape", shape.key);
  figures.set("qp_shape_description", shape.description);
  figures.set("qp_shape_scenario", shape.scenario);
  figures.set("qp_variables", p.variables());
  figures.set("qp_equalities", p.A_eq.rows());
  figures.set("qp_inequality_rows", p.C.rows());
  figures.set("qp_two_sided_rows", two_sided);
  figures.set("qp_bounded_variables", shape.spec.bounded_variables);
  figures.set("qp_active_spec", shape.spec.active);
  figures.set("qp_condition", shape.spec.condition);
  figures.set("qp_condition_controller", shape.measured_condition);
}

wbtune::record::BenchFigures figures_of(const ControllerQpShape& shape, const QpProblem& p, const SolveTimes& cold,
                          const SolveTimes& warm, const KktFloor& kkt, const SolveTimes& structured_cold,
                          const SolveTimes& structured_warm) {
  using wbtune::cli::quantile;
  wbtune::record::BenchFigures figures;
  add_shape_figures(figures, shape, p);
  figures.set("qp_active_mean", cold.active_mean);
  figures.set("qp_cold_us_median", quantile(cold.us, 0.5));
  figures.set("qp_cold_us_p90", quantile(cold.us, 0.9));
  figures.set("qp_cold_iterations_median", quantile(cold.iterations, 0.5));
  figures.set("qp_cold_iterations_p90", quantile(cold.iterations, 0.9));
  figures.set("qp_warm_us_median", quantile(warm.us, 0.5));
  figures.set("qp_warm_us_p90", quantile(warm.us, 0.9));
  figures.set("qp_warm_iterations_median", quantile(warm.iterations, 0.5));
  figures.set("qp_warm_iterations_p90", quantile(warm.iterations, 0.9));
  figures.set("qp_warm_direct_fraction", fraction(warm.direct, warm.us.size()));
  figures.set("structured_shape", structured_qp_description());
  figures.set("structured_feasible", structured_cold.us.size());
  figures.set("structured_cold_us_median", quantile(structured_cold.us, 0.5));
  figures.set("structured_cold_iterations_median", quantile(structured_cold.iterations, 0.5));
  figures.set("structured_warm_us_median", quantile(structured_warm.us, 0.5));
  figures.set("structured_warm_iterations_median", quantile(structured_warm.iterations, 0.5));
  figures.set("structured_warm_direct_fraction", fraction(structured_warm.direct, structured_warm.us.size()));
  figures.set("kkt_size", kkt.size);
  figures.set("kkt_solve_us_median", quantile(kkt.us, 0.5));
  figures.set("kkt_relative_residual", kkt.residual);
  figures.set("cold_over_kkt", quantile(cold.us, 0.5) / quantile(kkt.us, 0.5));
  figures.set("warm_over_kkt", quantile(warm.us, 0.5) / quantile(kkt.us, 0.5));
  return figures;
}

void run(const Options& o) {
  if (o.problems < 1 || o.steps < 2) throw wbtune::Error("bench qp: --problems must be >= 1 and --steps >= 2");
  const ControllerQpShape& shape = controller_qp_shape(o.shape);
  std::mt19937_64 rng(o.seed);
  std::vector<QpProblem> problems;
  for (int k = 0; k < o.problems; ++k) problems.push_back(make_known_optimum_qp(shape.spec, rng).problem);
  const SolveTimes cold = time_cold(problems);
  // Warm: a slowly varying sequence (g drifts by up to 30% of its size over ~125 steps).
  const std::vector<QpProblem> sequence =
      make_slowly_varying_sequence(problems.front(), o.steps, 0.3, 0.02, 0.05, rng);
  const SolveTimes warm = time_warm_sequence(sequence, false);
  const KktFloor kkt = time_kkt_floor(problems.front(), std::min(shape.spec.active, shape.spec.inequality_rows));
  SolveTimes structured_cold, structured_warm;
  time_structured(o, structured_cold, structured_warm);
  if (!o.json)
    std::cout << "QP solver on " << problems.size() << " cold problems and a warm sequence of " << sequence.size()
              << " steps, shape '" << shape.key << "': " << shape.description << "\n";
  wbtune::cli::print_bench_result(
      figures_of(shape, problems.front(), cold, warm, kkt, structured_cold, structured_warm), o.json);
}

const wbtune::cli::RegisterCommand registration{
    {"bench", "qp", "Dense active-set QP: cold and warm solve times vs an Eigen KKT solve (controller QP shapes)",
     [](CLI::App& app) {
       static Options options;
       app.add_flag("--json", options.json, "print the figures as one JSON object on the last line");
       app.add_option("--problems", options.problems, "number of random problems solved cold")->capture_default_str();
       app.add_option("--steps", options.steps, "length of the slowly varying warm-start sequence")->capture_default_str();
       app.add_option("--seed", options.seed, "random seed")->capture_default_str();
       std::vector<std::string> shapes;
       for (const ControllerQpShape& s : controller_qp_shapes()) shapes.push_back(s.key);
       app.add_option("--shape", options.shape, "controller QP shape to time (qp/random_qp.cpp describes them)")
           ->check(CLI::IsMember(shapes))
           ->capture_default_str();
       app.callback([] { run(options); });
     }}};

}  // namespace
