#pragma once
// Finding the acquisition minimum in the unit cube:
//  on a grid   - exhaustive argmin over every grid point (the paper), walked in blocks by
//                GridPosterior (per-axis kernel tables for the squared exponential);
//  continuous  - no grid: score many random candidates (plus perturbations of the best
//                samples, where the optimum usually is, at log-uniform scales from 1e-4 to
//                0.1 of the unit cube) in one vectorised batch, then polish
//                the best few with bounded L-BFGS on the analytic acquisition gradient, or run
//                DIRECT-L (derivative free, global) followed by the same polish.
#include "wbtune/bo/acquisition.hpp"
#include "wbtune/bo/gaussian_process.hpp"
#include "wbtune/bo/grid.hpp"
#include "wbtune/bo/random.hpp"
#include "wbtune/bo/trust_region.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace wbtune::bo {

struct AcquisitionMinimum {
  Eigen::VectorXd unit_point;
  double value = 0.0;
  double mean = 0.0;      // GP posterior at the point
  double variance = 0.0;
  std::int64_t grid_index = -1;  // -1 for a continuous search
};

AcquisitionMinimum minimize_on_grid(const GaussianProcess& gp, const Acquisition& acquisition, const Grid& grid);

enum class ContinuousMethod { lbfgs, direct_l };
std::string to_string(ContinuousMethod method);
ContinuousMethod continuous_method_from_string(const std::string& name);

struct ContinuousSearchSettings {
  ContinuousMethod method = ContinuousMethod::lbfgs;
  int candidates = 2000;      // uniform random candidates scored in one batch
  int local_candidates = 20;  // Gaussian perturbations around each of the five best samples
  int local_starts = 4;       // best candidates polished by L-BFGS
  int max_evaluations = 150;  // per local search (and for DIRECT-L)
};

void check_settings(const ContinuousSearchSettings& settings);

// Searches `region` (a trust region, trust_region.hpp) instead of the whole unit cube when
// given; throws wbtune::Error for a region that is not a box within the unit cube.
AcquisitionMinimum minimize_continuous(const GaussianProcess& gp, const Acquisition& acquisition,
                                       const ContinuousSearchSettings& settings, Random& random,
                                       const UnitBox* region = nullptr);

}  // namespace wbtune::bo
