#include "wbtune/qp/qp_problem.hpp"

namespace wbtune::qp {

std::string to_string(QpStatus status) {
  switch (status) {
    case QpStatus::Optimal: return "Optimal";
    case QpStatus::Infeasible: return "Infeasible";
    case QpStatus::MaxIterations: return "MaxIterations";
    case QpStatus::NotConvex: return "NotConvex";
    case QpStatus::InvalidInput: return "InvalidInput";
  }
  return "UnknownStatus";
}

}  // namespace wbtune::qp
