#pragma once
// trajectory.png: reference vs actual of the optimised task point against time for the
// nominal and optimised trials (the paper's Fig. 2d), the goal, and the goal error.
#include "wbtune/report/csv_table.hpp"
#include "wbtune/report/figure.hpp"
#include "wbtune/report/results_data.hpp"

namespace wbtune::report {

Figure write_trajectory_figure(const FigureContext& context, const Summary& summary, const CsvTable& nominal,
                               const CsvTable& optimized);

}  // namespace wbtune::report
