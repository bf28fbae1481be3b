#pragma once
// Acquisition functions, all written as quantities to MINIMISE over the posterior mean mu and
// latent variance var at a point:
//   lcb_variance   mu - sqrt(kappa) var      (the paper's eq. 13, variance as printed and coded)
//   lcb_std        mu - sqrt(kappa) sigma    (textbook GP-LCB / GP-UCB for minimisation)
//   expected_improvement        -E[max(best - xi - f, 0)]
//   probability_of_improvement  -P[f < best - xi]
// kappa follows a schedule in the iteration i (i = 1 for the first BO suggestion):
//   paper_text     2 log(0.3 i^2.5 pi^2)           (the paper)
//   authors_code   2 ln(i^2.5 + pi^2 / 3)          (what the authors' code computes)
//   srinivas       2 log(i^(d/2 + 2) pi^2 / (3 delta))  (GP-UCB theory, Srinivas et al.)
//   constant       kappa as given
#include <string>

namespace wbtune::bo {

enum class AcquisitionType { lcb_variance, lcb_std, expected_improvement, probability_of_improvement };
enum class KappaSchedule { paper_text, authors_code, srinivas, constant };

std::string to_string(AcquisitionType type);
AcquisitionType acquisition_type_from_string(const std::string& name);
std::string to_string(KappaSchedule schedule);
KappaSchedule kappa_schedule_from_string(const std::string& name);

struct AcquisitionSettings {
  AcquisitionType type = AcquisitionType::expected_improvement;
  KappaSchedule kappa_schedule = KappaSchedule::paper_text;
  double kappa = 4.0;    // for KappaSchedule::constant
  double delta = 0.1;    // for KappaSchedule::srinivas
  double xi = 0.0;       // improvement margin for EI and PI (GP output units)
};

void check_settings(const AcquisitionSettings& settings);

// kappa(i) for the schedule; throws wbtune::Error for i < 1.
double kappa(const AcquisitionSettings& settings, int iteration, int dimension);

// One acquisition function with its iteration-dependent constants fixed.
class Acquisition {
 public:
  // `incumbent` = best (lowest) value so far in GP output units; used by EI and PI.
  Acquisition(const AcquisitionSettings& settings, int iteration, int dimension, double incumbent);

  double kappa() const { return kappa_; }
  double value(double mean, double variance) const;
  // value and its partial derivatives with respect to mean and variance.
  double value(double mean, double variance, double& d_mean, double& d_variance) const;

 private:
  AcquisitionSettings settings_;
  double kappa_;
  double sqrt_kappa_;
  double incumbent_;
};

}  // namespace wbtune::bo
