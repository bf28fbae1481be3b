#include "wbtune/bo/acquisition.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace wbtune::bo {

namespace {
const EnumNames<AcquisitionType>& acquisition_type_names() {
  static const EnumNames<AcquisitionType> names{{AcquisitionType::lcb_variance, "lcb_variance"},
                                                {AcquisitionType::lcb_std, "lcb_std"},
                                                {AcquisitionType::expected_improvement, "expected_improvement"},
                                                {AcquisitionType::probability_of_improvement, "probability_of_improvement"}};
  return names;
}
}  // namespace

std::string to_string(AcquisitionType value) { return acquisition_type_names().name(value); }

AcquisitionType acquisition_type_from_string(const std::string& name) {
  return acquisition_type_names().parse(name, "bo: acquisition");
}

namespace {
const EnumNames<KappaSchedule>& kappa_schedule_names() {
  static const EnumNames<KappaSchedule> names{{KappaSchedule::paper_text, "paper_text"},
                                              {KappaSchedule::authors_code, "authors_code"},
                                              {KappaSchedule::srinivas, "srinivas"},
                                              {KappaSchedule::constant, "constant"}};
  return names;
}
}  // namespace

std::string to_string(KappaSchedule value) { return kappa_schedule_names().name(value); }

KappaSchedule kappa_schedule_from_string(const std::string& name) {
  return kappa_schedule_names().parse(name, "bo: kappa schedule");
}

void check_settings(const AcquisitionSettings& settings) {
  if (!std::isfinite(settings.kappa) || settings.kappa < 0.0) {
    std::ostringstream msg;
    msg << "bo: acquisition kappa is " << settings.kappa << "; expected a finite value >= 0";
    throw Error(msg.str());
  }
  if (!std::isfinite(settings.delta) || !(settings.delta > 0.0 && settings.delta < 1.0)) {
    std::ostringstream msg;
    msg << "bo: acquisition delta is " << settings.delta << "; expected a value in (0, 1)";
    throw Error(msg.str());
  }
  if (!std::isfinite(settings.xi) || settings.xi < 0.0) throw Error("bo: acquisition xi must be finite and >= 0");
}

double kappa(const AcquisitionSettings& settings, int iteration, int dimension) {
  if (iteration < 1) throw Error("bo: acquisition iteration must be >= 1");
  const double i = iteration;
  constexpr double pi2 = std::numbers::pi * std::numbers::pi;
  switch (settings.kappa_schedule) {
    case KappaSchedule::paper_text: return 2.0 * std::log(0.3 * std::pow(i, 2.5) * pi2);
    case KappaSchedule::authors_code: return 2.0 * std::log(std::pow(i, 2.5) + pi2 / 3.0);
    case KappaSchedule::srinivas:
      return 2.0 * std::log(std::pow(i, dimension / 2.0 + 2.0) * pi2 / (3.0 * settings.delta));
    case KappaSchedule::constant: return settings.kappa;
  }
  return settings.kappa;
}

Acquisition::Acquisition(const AcquisitionSettings& settings, int iteration, int dimension, double incumbent)
    : settings_(settings), kappa_(bo::kappa(settings, iteration, dimension)), incumbent_(incumbent) {
  check_settings(settings);
  // All schedules are positive for i >= 1 (the smallest, paper_text at i = 1, is 2.17).
  sqrt_kappa_ = std::sqrt(std::max(kappa_, 0.0));
}

double Acquisition::value(double mean, double variance) const {
  double unused_mean, unused_variance;
  return value(mean, variance, unused_mean, unused_variance);
}

double Acquisition::value(double mean, double variance, double& d_mean, double& d_variance) const {
  switch (settings_.type) {
    case AcquisitionType::lcb_variance:
      d_mean = 1.0;
      d_variance = -sqrt_kappa_;
      return mean - sqrt_kappa_ * variance;
    case AcquisitionType::lcb_std: {
      // sigma is not differentiable at variance 0; a tiny floor keeps gradients finite there.
      const double sigma = std::sqrt(std::max(variance, 1e-24));
      d_mean = 1.0;
      d_variance = -sqrt_kappa_ / (2.0 * sigma);
      return mean - sqrt_kappa_ * sigma;
    }
    case AcquisitionType::expected_improvement:
    case AcquisitionType::probability_of_improvement: {
      const double sigma = std::sqrt(std::max(variance, 1e-24));
      const double gain = incumbent_ - settings_.xi - mean;
      const double z = gain / sigma;
      const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
      const double cdf = 0.5 * std::erfc(-z / std::numbers::sqrt2);
      if (settings_.type == AcquisitionType::expected_improvement) {
        // EI = gain Phi(z) + sigma phi(z); dEI/dmu = -Phi(z), dEI/dsigma = phi(z).
        d_mean = cdf;
        d_variance = -pdf / (2.0 * sigma);
        return -(gain * cdf + sigma * pdf);
      }
      // PI = Phi(z); dPI/dmu = -phi/sigma, dPI/dsigma = -phi z / sigma.
      d_mean = pdf / sigma;
      d_variance = pdf * z / sigma / (2.0 * sigma);
      return -cdf;
    }
  }
  d_mean = d_variance = 0.0;
  return mean;
}

}  // namespace wbtune::bo
