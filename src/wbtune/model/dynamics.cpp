#include "wbtune/model/dynamics.hpp"

#include <string>

namespace wbtune::model {

void inverse_dynamics(const RobotModel& model, const RobotData& data, const Eigen::VectorXd& qddot,
                      Eigen::VectorXd& generalized_force) {
  if (qddot.size() != model.nv())
    throw Error("inverse_dynamics: robot model '" + model.description().model_file + "' expects qddot of size " +
                std::to_string(model.nv()) + ", got " + std::to_string(qddot.size()));
  generalized_force.resize(model.nv());
  generalized_force.noalias() = data.mass_matrix.selfadjointView<Eigen::Lower>() * qddot;
  generalized_force += data.bias_forces - data.passive_forces;
}

Eigen::VectorXd nonlinear_forces(const RobotData& data) { return data.bias_forces - data.passive_forces; }

}  // namespace wbtune::model
