#pragma once
// A trust region for the acquisition search in the style of TuRBO-1 (Eriksson, Pearce,
// Gardner, Turner & Poloczek, "Scalable Global Optimization via Local Bayesian Optimization",
// NeurIPS 2019): in many dimensions a global GP is too uncertain everywhere for EI to prefer
// anything but the box's far corners, so the search is kept to a box around the best sample,
// stretched along the dimensions with long length scales. Its edge length L (unit cube) grows
// x2 after success_tolerance improving samples in a row and halves after failure_tolerance
// non-improving ones; below min_length it starts again at initial_length (TuRBO restarts
// from a new design; here the samples are kept, the region only widens again).
// The state is a pure function of the costs observed after the initial design, so it is
// replayed from them and never saved.
#include <Eigen/Core>

#include <vector>

namespace wbtune::bo {

struct TrustRegionSettings {
  bool enabled = false;
  double initial_length = 0.8;       // TuRBO's values
  double min_length = 0.0078125;     // 2^-7
  double max_length = 1.6;
  int success_tolerance = 3;
  int failure_tolerance = 0;         // 0: max(4, dimension), as TuRBO
  double improvement = 1e-3;         // relative: y < best - improvement |best| counts as better
};

// Throws wbtune::Error naming the field for an inconsistent value.
void check_settings(const TrustRegionSettings& settings);

struct TrustRegionState {
  double length = 0.8;
  int successes = 0, failures = 0;
  int restarts = 0;
};

// The region after the samples `costs` (in order; `failed` trials never improve), of which the
// first `design_count` are the initial design (they set the best value, not the counters).
TrustRegionState replay_trust_region(const TrustRegionSettings& settings, const std::vector<double>& costs,
                                     const std::vector<bool>& failed, int design_count, int dimension);

struct UnitBox {
  Eigen::VectorXd lower, upper;  // within [0, 1]
};

// The box of edge `length` centred on `centre` (unit cube), its edges in proportion to the
// length scales with the same volume as the cube of edge `length` (TuRBO's weighting), cut to
// the unit cube.
UnitBox trust_region_box(const Eigen::VectorXd& centre, const Eigen::VectorXd& length_scales, double length);

}  // namespace wbtune::bo
