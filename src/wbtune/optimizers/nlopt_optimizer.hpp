#pragma once
// NLopt's derivative-free algorithms behind the ask-tell Optimizer interface. NLopt drives
// the objective through a callback, so nlopt_optimize() runs in a worker thread whose
// callback hands the point to suggest() and blocks until observe() answers; the two threads
// only ever take turns, so a run is as deterministic as NLopt itself (CRS2's random numbers
// come from NLopt's thread-local generator, seeded with nlopt_srand in the worker thread).
// Destroying the optimiser wakes a waiting callback, which calls nlopt_force_stop, and joins
// the thread.
//
// The search runs in the unit cube mapped affinely onto the box. Local algorithms start from
// the caller's default point (if given, else the centre). Points already observed (the
// nominal trial, or a point NLopt asks for twice; equal within 1e-12 in the unit cube) are
// answered from a cache without handing them out, since a trial is deterministic in omega. When NLopt ends on its own (tolerance
// reached) before the caller is done, it is restarted from a uniformly random start point
// (and, for CRS2, a new seed); if several restarts in a row propose nothing new, the
// optimiser reports a stop reason (and suggest() throws).
#include "wbtune/optimizers/optimizer.hpp"

#include <Eigen/Core>

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace wbtune::optimizers {

enum class NloptAlgorithm { bobyqa, sbplx, nelder_mead, crs2, direct_l };

// "bobyqa" | "sbplx" | "neldermead" | "crs2" | "direct-l"; nullopt for any other name.
std::optional<NloptAlgorithm> nlopt_algorithm_from_name(const std::string& name);
std::string nlopt_algorithm_name(NloptAlgorithm algorithm);

struct NloptSettings {
  double initial_step = 0.25;  // unit-cube units, for the local algorithms' first simplex/trust region
  double xtol_rel = 1e-8;      // NLopt's own convergence test; a converged run is restarted
  int max_idle_restarts = 3;   // restarts in a row without a new point before giving up
};

class NloptOptimizer final : public Optimizer {
 public:
  // Bounds in real units; start (real units, inside the box) is the local algorithms' x0.
  // Throws wbtune::Error for bad input.
  NloptOptimizer(NloptAlgorithm algorithm, Eigen::VectorXd lower, Eigen::VectorXd upper,
                 std::optional<Eigen::VectorXd> start, std::uint64_t seed, NloptSettings settings = {});
  ~NloptOptimizer() override;
  NloptOptimizer(const NloptOptimizer&) = delete;
  NloptOptimizer& operator=(const NloptOptimizer&) = delete;

  std::string name() const override { return nlopt_algorithm_name(algorithm_); }
  Eigen::VectorXd suggest() override;
  void observe(const Eigen::VectorXd& omega, double cost) override;
  std::string stop_reason() const override;
  Eigen::VectorXd recommendation() const override;  // the best observed point

  // Times NLopt ended on its own and was started again.
  int restarts() const;
  // Evaluations NLopt asked for that were answered from the cache.
  int cache_hits() const;

 private:
  enum class Phase { idle, running, waiting_for_cost, finished };

  void start_worker();  // with mutex_ held
  void join_worker();
  void advance(std::unique_lock<std::mutex>& lock);
  void worker(Eigen::VectorXd x0, unsigned long seed);
  static double nlopt_callback(unsigned n, const double* x, double* gradient, void* self);
  // The objective, in the worker thread: the cached cost, or hands x out and waits for it.
  // stop is set when the owner is being destroyed.
  double evaluate(const double* x, bool& stop);
  std::optional<double> cached(const Eigen::VectorXd& unit) const;
  Eigen::VectorXd to_real(const Eigen::VectorXd& unit) const;
  Eigen::VectorXd to_unit(const Eigen::VectorXd& real) const;

  const NloptAlgorithm algorithm_;
  const Eigen::VectorXd lower_, upper_;
  const NloptSettings settings_;
  Eigen::VectorXd start_;  // unit cube
  std::uint64_t seed_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::thread thread_;
  void* current_opt_ = nullptr;  // the worker's nlopt_opt (only the worker touches it)
  Phase phase_ = Phase::idle;
  bool shutdown_ = false;
  Eigen::VectorXd request_;  // unit cube, valid in waiting_for_cost
  bool handed_out_ = false;
  std::optional<double> answer_;
  std::string finish_message_;  // why the last NLopt run ended
  bool failed_ = false;         // NLopt reported an error (not a normal end)
  int runs_ = 0, restarts_ = 0, idle_restarts_ = 0, new_points_in_run_ = 0, cache_hits_ = 0;
  std::string stop_reason_;

  std::vector<std::pair<Eigen::VectorXd, double>> observed_;  // unit cube, cost
  Eigen::VectorXd best_;
  double best_cost_ = 0.0;
};

}  // namespace wbtune::optimizers
