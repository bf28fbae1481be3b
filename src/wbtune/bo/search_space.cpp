#include "wbtune/bo/search_space.hpp"

#include "wbtune/common/error.hpp"

#include <cmath>
#include <sstream>

namespace wbtune::bo {

SearchSpace::SearchSpace(Eigen::VectorXd lower, Eigen::VectorXd upper)
    : lower_(std::move(lower)), upper_(std::move(upper)) {
  if (lower_.size() == 0) throw Error("bo: search space needs at least one dimension (lower bound vector is empty)");
  if (lower_.size() != upper_.size()) {
    std::ostringstream msg;
    msg << "bo: search space lower bounds have " << lower_.size() << " entries but upper bounds have "
        << upper_.size();
    throw Error(msg.str());
  }
  for (Eigen::Index i = 0; i < lower_.size(); ++i) {
    if (!std::isfinite(lower_[i]) || !std::isfinite(upper_[i]) || !(lower_[i] < upper_[i])) {
      std::ostringstream msg;
      msg << "bo: search space dimension " << i << " has lower bound " << lower_[i] << " and upper bound "
          << upper_[i] << "; expected finite bounds with lower < upper";
      throw Error(msg.str());
    }
  }
}

void SearchSpace::check_point(const Eigen::VectorXd& x, const std::string& what) const {
  if (x.size() != lower_.size()) {
    std::ostringstream msg;
    msg << "bo: " << what << " has " << x.size() << " entries; the search space has " << lower_.size()
        << " dimensions";
    throw Error(msg.str());
  }
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double tolerance = 1e-9 * (upper_[i] - lower_[i]);
    if (!std::isfinite(x[i]) || x[i] < lower_[i] - tolerance || x[i] > upper_[i] + tolerance) {
      std::ostringstream msg;
      msg << "bo: " << what << " entry " << i << " is " << x[i] << "; expected a finite value in ["
          << lower_[i] << ", " << upper_[i] << "]";
      throw Error(msg.str());
    }
  }
}

Eigen::VectorXd SearchSpace::to_unit(const Eigen::VectorXd& x) const {
  return ((x - lower_).array() / (upper_ - lower_).array()).matrix();
}

Eigen::VectorXd SearchSpace::from_unit(const Eigen::VectorXd& unit) const {
  return (lower_.array() + unit.array() * (upper_ - lower_).array()).matrix();
}

}  // namespace wbtune::bo
