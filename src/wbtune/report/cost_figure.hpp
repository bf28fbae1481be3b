#pragma once
// cost.png: the cost of every trial in order, successes marked, with the best-so-far line.
#include "wbtune/report/figure.hpp"
#include "wbtune/report/results_data.hpp"

namespace wbtune::report {

Figure write_cost_figure(const FigureContext& context, const Summary& summary, const TrialHistory& log);

}  // namespace wbtune::report
