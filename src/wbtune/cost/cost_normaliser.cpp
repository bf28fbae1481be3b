#include "wbtune/cost/cost_normaliser.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace wbtune::cost {
namespace {

void require_weight(double weight, const char* name) {
  if (!std::isfinite(weight) || weight < 0.0) {
    throw Error(std::string("cost: ") + name + " weight is " + number_text(weight) + ", expected a finite value >= 0");
  }
}

}  // namespace

CostNormaliser::CostNormaliser(CostOptions options) : options_(options) {
  require_weight(options_.weights.tracking, "tracking");
  require_weight(options_.weights.goal, "goal");
  require_weight(options_.weights.energy, "energy");
  if (options_.weights.tracking + options_.weights.goal + options_.weights.energy == 0.0) {
    throw Error("cost: tracking, goal and energy weights are all 0; at least one must be > 0");
  }
}

CostScalings CostNormaliser::scalings() const {
  if (!scalings_) throw Error("cost: no scalings yet; score the first trial or restore saved scalings first");
  return *scalings_;
}

void CostNormaliser::restore(const CostScalings& scalings) {
  if (!std::isfinite(scalings.first_trial_max_energy) || !(scalings.first_trial_max_energy > 0.0)) {
    throw Error("cost: restored first-trial maximum energy is " + number_text(scalings.first_trial_max_energy) +
                ", expected a finite value > 0");
  }
  if (!std::isfinite(scalings.first_trial_total) || !(scalings.first_trial_total > 0.0)) {
    throw Error("cost: restored first-trial j_T is " + number_text(scalings.first_trial_total) +
                ", expected a finite value > 0");
  }
  scalings_ = scalings;
}

TrialCost CostNormaliser::score(const CostSums& trial) {
  if (trial.steps < 1 || !(trial.duration > 0.0)) {
    throw Error("cost: trial has " + std::to_string(trial.steps) + " steps over " + number_text(trial.duration) +
                " s; j_T (eq. 11) needs at least one step after t = 0");
  }
  const bool first = !scalings_.has_value();
  const double energy_scale = first ? trial.max_energy : scalings_->first_trial_max_energy;
  if (!(energy_scale > 0.0)) {
    throw Error("cost: the first trial's maximum instantaneous energy ||tau||^2 is " + number_text(energy_scale) +
                "; eq. 10 cannot scale the energy cost by it (were any torques fed?)");
  }

  const bool paper = options_.averaging == TimeAveraging::PaperSum;
  TrialCost cost;
  cost.sums = trial;
  cost.tracking = (paper ? trial.tracking : trial.tracking_dt) / trial.duration;
  cost.goal = (paper ? trial.goal : trial.goal_dt) / trial.duration;
  cost.energy = (paper ? trial.energy : trial.energy_dt) / trial.duration / energy_scale;
  cost.max_energy = trial.max_energy / energy_scale;
  const CostWeights& w = options_.weights;
  cost.total = w.tracking * cost.tracking + w.goal * cost.goal + w.energy * cost.energy;

  const double total_scale = first ? cost.total : scalings_->first_trial_total;
  if (!(total_scale > 0.0)) {
    throw Error("cost: the first trial's j_T is " + number_text(total_scale) +
                "; eq. 12 cannot normalise later trials by it (perfect tracking, goal and zero weighted energy)");
  }
  cost.normalised = cost.total / total_scale;
  if (first) scalings_ = CostScalings{energy_scale, total_scale};
  cost.scalings = *scalings_;
  return cost;
}

}  // namespace wbtune::cost
