#pragma once
// A task on chosen world axes of a 3-D task quantity (a point position, the CoM, a rotation
// vector), shared by PositionTask, ComTask and OrientationTask. The axes are a subset of
// "xyz" given as a string such as "xz"; row i of the task is world axis axes()[i] (0, 1, 2),
// in the order given, with its own weight. Units are those of the derived task (m or rad).
// Invariant: axes() is non-empty, without repeats, and its size is dimension().
#include "wbtune/control/task.hpp"

#include <string>
#include <vector>

namespace wbtune::control {

class AxisSubsetTask : public Task {
 public:
  const std::vector<int>& axes() const { return axes_; }
  // Weight of world axis 0/1/2; throws Error when that axis is not one of axes().
  void set_axis_weight(int axis, double weight);

 protected:
  // `label` names the task in error messages, e.g. "position task 'hand'" or "CoM task";
  // throws Error naming it, the bad `axes` value and the choices for an invalid subset.
  AxisSubsetTask(std::string name, const std::string& label, const std::string& axes, int nv, double kp, double kd);

  const std::string& label() const { return label_; }

  // Throws Error("<label>: reference must be finite") unless every argument is finite; called
  // before a reference is stored, so that a rejected one leaves the previous in place.
  template <class... Values>
  void require_finite_reference(const Values&... values) const {
    if (!(values.allFinite() && ...)) throw_non_finite_reference();
  }

  // The task law on the selected axes: row i takes axis axes()[i] of the 3 x nv `jacobian`,
  // of the errors (reference minus current) and of the drift, with the reference
  // acceleration reference_acceleration_.
  void apply_law_on_axes(const Eigen::Ref<const Eigen::MatrixXd>& jacobian, const Eigen::Vector3d& error,
                         const Eigen::Vector3d& error_rate, const Eigen::Vector3d& drift);

  // World-axis reference rates (all three axes; unselected ones are ignored).
  Eigen::Vector3d reference_velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d reference_acceleration_ = Eigen::Vector3d::Zero();

 private:
  // Parsing first lets Task be sized by the number of axes.
  AxisSubsetTask(std::string name, std::string label, std::vector<int> axes, int nv, double kp, double kd);
  [[noreturn]] void throw_non_finite_reference() const;

  std::string label_;
  std::vector<int> axes_;
};

}  // namespace wbtune::control
