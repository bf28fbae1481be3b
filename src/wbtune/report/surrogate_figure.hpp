#pragma once
// surrogate.png: the surrogate's mean (and std) over two omega components, samples as green
// dots and the optimum as a blue dot (as the paper's Fig. 3).
#include "wbtune/report/figure.hpp"
#include "wbtune/report/results_data.hpp"

namespace wbtune::report {

Figure write_surrogate_figure(const FigureContext& context, const Summary& summary, const SurrogateGrid& grid);

}  // namespace wbtune::report
