#include "wbtune/optimizers/cmaes.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace wbtune::optimizers {

namespace {

void check_box(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  if (lower.size() == 0 || lower.size() != upper.size())
    throw Error("cmaes: bounds must be non-empty and of one size, got " + std::to_string(lower.size()) + " lower and " +
                std::to_string(upper.size()) + " upper values");
  for (Eigen::Index i = 0; i < lower.size(); ++i)
    if (!std::isfinite(lower(i)) || !std::isfinite(upper(i)) || !(lower(i) < upper(i))) {
      std::ostringstream msg;
      msg << "cmaes: bounds of variable " << i << " are [" << lower(i) << ", " << upper(i)
          << "]; expected finite values with lower < upper";
      throw Error(msg.str());
    }
}

bool inside_unit_cube(const Eigen::VectorXd& x) { return (x.array() >= 0.0).all() && (x.array() <= 1.0).all(); }

}  // namespace

CmaEs::CmaEs(Eigen::VectorXd lower, Eigen::VectorXd upper, std::optional<Eigen::VectorXd> start, std::uint64_t seed,
             CmaesSettings settings)
    : lower_(std::move(lower)), upper_(std::move(upper)), settings_(settings), random_(seed) {
  check_box(lower_, upper_);
  const int n = static_cast<int>(lower_.size());
  if (!std::isfinite(settings_.initial_sigma) || !(settings_.initial_sigma > 0.0))
    throw Error("cmaes: initial_sigma is " + number_text(settings_.initial_sigma) + "; expected a finite value > 0");
  if (settings_.population != 0 && settings_.population < 2)
    throw Error("cmaes: population is " + std::to_string(settings_.population) + "; expected 0 (default) or >= 2");
  if (settings_.max_resamples < 1)
    throw Error("cmaes: max_resamples is " + std::to_string(settings_.max_resamples) + "; expected >= 1");

  // Tutorial Table 1 (positive recombination weights only: the classic (mu/mu_w, lambda)).
  lambda_ = settings_.population ? settings_.population : 4 + static_cast<int>(std::floor(3.0 * std::log(n)));
  mu_ = lambda_ / 2;
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) weights_(i) = std::log((lambda_ + 1) / 2.0) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mu_eff_ = 1.0 / weights_.squaredNorm();
  const double nd = n;
  c_sigma_ = (mu_eff_ + 2.0) / (nd + mu_eff_ + 5.0);
  d_sigma_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((mu_eff_ - 1.0) / (nd + 1.0)) - 1.0) + c_sigma_;
  c_c_ = (4.0 + mu_eff_ / nd) / (nd + 4.0 + 2.0 * mu_eff_ / nd);
  constexpr double alpha_cov = 2.0;
  c_1_ = alpha_cov / ((nd + 1.3) * (nd + 1.3) + mu_eff_);
  c_mu_ = std::min(1.0 - c_1_, alpha_cov * (mu_eff_ - 2.0 + 1.0 / mu_eff_) / ((nd + 2.0) * (nd + 2.0) + alpha_cov * mu_eff_ / 2.0));
  chi_n_ = std::sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));  // E||N(0, I)||

  if (start) {
    if (start->size() != n) throw Error("cmaes: start point has " + std::to_string(start->size()) + " values, expected " + std::to_string(n));
    mean_ = ((*start - lower_).array() / (upper_ - lower_).array()).matrix();
    if (!mean_.allFinite() || !inside_unit_cube(mean_)) throw Error("cmaes: the start point lies outside the bounds");
  } else {
    mean_ = Eigen::VectorXd::Constant(n, 0.5);
  }
  sigma_ = settings_.initial_sigma;
  covariance_ = Eigen::MatrixXd::Identity(n, n);
  basis_ = Eigen::MatrixXd::Identity(n, n);
  scales_ = Eigen::VectorXd::Ones(n);
  path_sigma_ = Eigen::VectorXd::Zero(n);
  path_c_ = Eigen::VectorXd::Zero(n);
}

Eigen::VectorXd CmaEs::to_real(const Eigen::VectorXd& unit) const {
  return (lower_.array() + unit.array() * (upper_ - lower_).array()).min(upper_.array()).max(lower_.array()).matrix();
}

Eigen::VectorXd CmaEs::mean() const { return to_real(mean_); }

void CmaEs::sample_generation() {
  const Eigen::Index n = mean_.size();
  candidates_.assign(static_cast<std::size_t>(lambda_), Eigen::VectorXd());
  steps_.assign(static_cast<std::size_t>(lambda_), Eigen::VectorXd());
  costs_.assign(static_cast<std::size_t>(lambda_), 0.0);
  const Eigen::MatrixXd transform = basis_ * scales_.asDiagonal();  // y = B D z ~ N(0, C)
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    Eigen::VectorXd y(n), x(n);
    for (int draw = 0;; ++draw) {
      Eigen::VectorXd z(n);
      for (Eigen::Index i = 0; i < n; ++i) z(i) = random_.normal();
      y = transform * z;
      x = mean_ + sigma_ * y;
      if (inside_unit_cube(x)) break;
      if (draw + 1 >= settings_.max_resamples) {
        x = x.cwiseMax(0.0).cwiseMin(1.0);
        y = (x - mean_) / sigma_;
        ++projected_;
        break;
      }
    }
    candidates_[k] = x;
    steps_[k] = y;
  }
  observed_ = 0;
  handed_out_ = 0;
}

Eigen::VectorXd CmaEs::suggest() {
  if (!stop_reason_.empty()) throw Error("cmaes: suggest() after the run stopped (" + stop_reason_ + ")");
  if (candidates_.empty()) sample_generation();
  handed_out_ = std::max<std::size_t>(handed_out_, 1);
  return to_real(candidates_[observed_]);
}

std::vector<Suggestion> CmaEs::suggest_batch(int n) {
  if (n < 1) throw Error("cmaes: a batch needs at least 1 point, got " + std::to_string(n));
  suggest();
  // The rest of this generation at most: the next one is sampled from these candidates' costs.
  handed_out_ = std::max(handed_out_, std::min(static_cast<std::size_t>(n), candidates_.size() - observed_));
  std::vector<Suggestion> batch;
  for (std::size_t k = 0; k < handed_out_; ++k) batch.push_back({to_real(candidates_[observed_ + k]), std::nullopt});
  return batch;
}

void CmaEs::observe(const Eigen::VectorXd& omega, double cost) {
  if (omega.size() != mean_.size())
    throw Error("cmaes: observed point has " + std::to_string(omega.size()) + " values, expected " + std::to_string(mean_.size()));
  if (!std::isfinite(cost)) throw Error("cmaes: observed cost is not finite");
  if (handed_out_ > 0) {
    const Eigen::VectorXd expected = to_real(candidates_[observed_]);
    if ((omega - expected).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff()))
      throw Error("cmaes: observed a point other than the one suggested");
  }
  if (cost < best_cost_) {
    best_cost_ = cost;
    best_ = omega;
  }
  if (handed_out_ == 0) return;  // not one of ours (e.g. the nominal trial): it only counts for the best
  costs_[observed_] = cost;
  ++observed_;
  --handed_out_;
  if (observed_ == candidates_.size()) {
    update_distribution();
    candidates_.clear();
  }
}

void CmaEs::update_distribution() {
  const Eigen::Index n = mean_.size();
  std::vector<std::size_t> order(candidates_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs_[a] < costs_[b]; });

  // Recombination: m <- m + sigma <y>_w (c_m = 1).
  Eigen::VectorXd y_w = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < mu_; ++i) y_w += weights_(i) * steps_[order[static_cast<std::size_t>(i)]];
  mean_ += sigma_ * y_w;
  mean_ = mean_.cwiseMax(0.0).cwiseMin(1.0);  // only rounding can push it out

  // Cumulation for the step size, with C^(-1/2) = B D^-1 B^T.
  const Eigen::MatrixXd inv_sqrt_c = basis_ * scales_.cwiseInverse().asDiagonal() * basis_.transpose();
  path_sigma_ = (1.0 - c_sigma_) * path_sigma_ + std::sqrt(c_sigma_ * (2.0 - c_sigma_) * mu_eff_) * (inv_sqrt_c * y_w);
  const double stall = 1.0 - std::pow(1.0 - c_sigma_, 2.0 * (generation_ + 1));
  const bool h_sigma = path_sigma_.norm() / std::sqrt(stall) < (1.4 + 2.0 / (static_cast<double>(n) + 1.0)) * chi_n_;

  // Cumulation for the rank-one update (stalled while the step size grows fast).
  path_c_ = (1.0 - c_c_) * path_c_ + (h_sigma ? std::sqrt(c_c_ * (2.0 - c_c_) * mu_eff_) : 0.0) * y_w;

  // Covariance: rank-one plus rank-mu.
  Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < mu_; ++i) {
    const Eigen::VectorXd& y = steps_[order[static_cast<std::size_t>(i)]];
    rank_mu.noalias() += weights_(i) * y * y.transpose();
  }
  const double delta_h = h_sigma ? 0.0 : c_c_ * (2.0 - c_c_);
  covariance_ = (1.0 + c_1_ * delta_h - c_1_ - c_mu_) * covariance_ + c_1_ * path_c_ * path_c_.transpose() + c_mu_ * rank_mu;
  covariance_ = 0.5 * (covariance_ + covariance_.transpose());

  // Cumulative step-size adaptation.
  sigma_ *= std::exp((c_sigma_ / d_sigma_) * (path_sigma_.norm() / chi_n_ - 1.0));
  ++generation_;
  decompose_covariance();

  const double step = sigma_ * std::sqrt(covariance_.diagonal().maxCoeff());
  const double condition = (scales_.maxCoeff() / scales_.minCoeff()) * (scales_.maxCoeff() / scales_.minCoeff());
  std::ostringstream reason;
  if (!std::isfinite(sigma_) || !covariance_.allFinite()) {
    reason << "cmaes: the search distribution degenerated (non-finite step size or covariance) at generation " << generation_;
  } else if (step < settings_.min_step) {
    reason << "cmaes: converged, step size " << step << " below " << settings_.min_step << " at generation " << generation_;
  } else if (!(condition <= settings_.max_condition)) {
    reason << "cmaes: covariance condition number " << condition << " above " << settings_.max_condition << " at generation "
           << generation_;
  }
  stop_reason_ = reason.str();
}

void CmaEs::decompose_covariance() {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(covariance_);
  basis_ = eigen.eigenvectors();
  // Eigenvalues of a covariance that rounding made slightly indefinite are clipped to a tiny
  // positive value, so C^(-1/2) stays finite; the condition-number stop catches real collapse.
  const double floor = 1e-300 + 1e-20 * std::max(0.0, eigen.eigenvalues().maxCoeff());
  scales_ = eigen.eigenvalues().cwiseMax(floor).cwiseSqrt();
}

Eigen::VectorXd CmaEs::recommendation() const {
  if (best_.size() == 0) throw Error("cmaes: nothing observed yet");
  return best_;
}

}  // namespace wbtune::optimizers
