#pragma once
// The standard (mu/mu_w, lambda)-CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial",
// 2016): weighted recombination of the mu best of lambda samples, cumulative step-size
// adaptation (CSA), rank-one and rank-mu covariance updates, and the tutorial's default
// strategy parameters (Table 1). It works in the unit cube [0, 1]^n mapped affinely onto the
// box, so the initial step size is a fraction of each variable's range.
//
// Ask-tell: a generation of lambda candidates is sampled at once and handed out one at a time
// by suggest() (idempotent until observe()); the distribution is updated when the lambda-th
// candidate is observed; suggest_batch() hands out several of one generation at once (never
// more than the generation has left). observe() of a point that was not suggested (e.g. the caller's
// nominal trial before the first suggest()) only counts for the best point.
//
// Bounds: a candidate outside the unit cube is redrawn from the same distribution (rejection
// sampling, so the update sees samples of the truncated normal); after max_resamples draws it
// is projected onto the cube and its step y = (x - m) / sigma is recomputed from the projected
// point, so the update always uses the point that was actually evaluated. The mean, a convex
// combination of in-bounds points, never leaves the box.
#include "wbtune/bo/random.hpp"
#include "wbtune/optimizers/optimizer.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::optimizers {

struct CmaesSettings {
  double initial_sigma = 0.3;   // unit-cube units: 30 % of each range
  int population = 0;           // lambda; 0 = the default 4 + floor(3 ln n)
  int max_resamples = 100;      // draws of one candidate before it is projected
  double min_step = 1e-11;      // stop: sigma * max_i sqrt(C_ii) below this (unit-cube units)
  double max_condition = 1e14;  // stop: condition number of C above this
};

class CmaEs final : public Optimizer {
 public:
  // Bounds in real units (lower < upper componentwise). start (real units, inside the box) is
  // the initial mean; without it the centre of the box. Throws wbtune::Error for bad input.
  CmaEs(Eigen::VectorXd lower, Eigen::VectorXd upper, std::optional<Eigen::VectorXd> start, std::uint64_t seed,
        CmaesSettings settings = {});

  std::string name() const override { return "cmaes"; }
  Eigen::VectorXd suggest() override;
  // The next min(n, candidates left) candidates of this generation, to be observed in order.
  std::vector<Suggestion> suggest_batch(int n) override;
  void observe(const Eigen::VectorXd& omega, double cost) override;
  std::string stop_reason() const override { return stop_reason_; }
  // The best observed point (the nominal one included).
  Eigen::VectorXd recommendation() const override;

  int dimension() const { return static_cast<int>(mean_.size()); }
  int population() const { return lambda_; }
  int parents() const { return mu_; }
  double effective_parents() const { return mu_eff_; }
  int generation() const { return generation_; }
  double sigma() const { return sigma_; }
  // Distribution mean in real units.
  Eigen::VectorXd mean() const;
  // Covariance matrix C in unit-cube coordinates (the search distribution is N(m, sigma^2 C)).
  const Eigen::MatrixXd& covariance() const { return covariance_; }
  // Candidates that had to be projected after max_resamples rejected draws.
  int projected_candidates() const { return projected_; }
  double best_cost() const { return best_cost_; }

 private:
  void sample_generation();
  void update_distribution();
  void decompose_covariance();
  Eigen::VectorXd to_real(const Eigen::VectorXd& unit) const;

  Eigen::VectorXd lower_, upper_;
  CmaesSettings settings_;
  bo::Random random_;

  // Strategy parameters (tutorial Table 1).
  int lambda_ = 0, mu_ = 0;
  Eigen::VectorXd weights_;
  double mu_eff_ = 0.0, c_sigma_ = 0.0, d_sigma_ = 0.0, c_c_ = 0.0, c_1_ = 0.0, c_mu_ = 0.0, chi_n_ = 0.0;

  // State, in unit-cube coordinates.
  Eigen::VectorXd mean_;
  double sigma_ = 0.0;
  Eigen::MatrixXd covariance_, basis_;  // C = B diag(d^2) B^T
  Eigen::VectorXd scales_;              // d: square roots of C's eigenvalues
  Eigen::VectorXd path_sigma_, path_c_;
  int generation_ = 0;

  // The generation under way.
  std::vector<Eigen::VectorXd> candidates_;  // x_k
  std::vector<Eigen::VectorXd> steps_;       // y_k = (x_k - m) / sigma
  std::vector<double> costs_;
  std::size_t observed_ = 0;  // candidates of this generation observed so far
  std::size_t handed_out_ = 0;  // candidates_[observed_ ...] returned by suggest() or suggest_batch(), not yet observed
  int projected_ = 0;

  Eigen::VectorXd best_;
  double best_cost_ = std::numeric_limits<double>::infinity();
  std::string stop_reason_;
};

}  // namespace wbtune::optimizers
