#include "wbtune/report/cost_figure.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/report/gnuplot.hpp"
#include "wbtune/report/text_file.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

namespace wbtune::report {

namespace {

// The plotted trials split by outcome, as gnuplot "trial cost" lines, with what the script and
// the caption need to know about them.
struct CostSeries {
  std::string success, failure, fallen, best, optimum;
  int plotted = 0, successes = 0, failures = 0, falls = 0;
  bool positive = true;
  double low = std::numeric_limits<double>::infinity(), high = -std::numeric_limits<double>::infinity();
};

CostSeries collect_costs(const Summary& summary, const TrialHistory& log, bool normalised) {
  const auto cost_of = [&](const TrialRecord& r) { return normalised ? r.cost.j_T_normalised : r.cost.j_T; };
  CostSeries series;
  std::ostringstream success, failure, fallen, best, optimum;
  double best_so_far = std::numeric_limits<double>::infinity();
  for (const TrialRecord& r : log.trials) {
    const std::optional<double> cost = cost_of(r);
    if (!cost) continue;  // a trial that produced no cost (e.g. rejected before the rollout)
    ++series.plotted;
    const std::string point = std::to_string(r.trial) + ' ' + gnuplot_number(*cost) + '\n';
    if (r.success) {
      success << point;
      ++series.successes;
    } else if (r.fell) {
      fallen << point;
      ++series.falls;
    } else {
      failure << point;
      ++series.failures;
    }
    if (r.trial == summary.optimized.trial) optimum << point;
    best_so_far = std::min(best_so_far, *cost);
    best << r.trial << ' ' << gnuplot_number(best_so_far) << '\n';
    series.positive = series.positive && *cost > 0.0;
    series.low = std::min(series.low, *cost);
    series.high = std::max(series.high, *cost);
  }
  series.success = success.str();
  series.failure = failure.str();
  series.fallen = fallen.str();
  series.best = best.str();
  series.optimum = optimum.str();
  return series;
}

void write_cost_data(const FigureContext& context, const CostSeries& series) {
  write_text_file(context.work_dir / "cost_success.dat", series.success);
  write_text_file(context.work_dir / "cost_failure.dat", series.failure);
  write_text_file(context.work_dir / "cost_fallen.dat", series.fallen);
  write_text_file(context.work_dir / "cost_best.dat", series.best);
  write_text_file(context.work_dir / "cost_optimum.dat", series.optimum);
}

std::string cost_script(const FigureContext& context, const Summary& summary, const TrialHistory& log,
                        const CostSeries& series, const std::string& cost_name, bool log_scale) {
  std::ostringstream s;
  s << "# Cost figure; re-run with: gnuplot cost.gp\n"
    << "set terminal pngcairo size " << context.width << "," << context.height << " noenhanced font 'Sans,13'\n"
    << "set output " << gnuplot_quote((context.dir / "cost.png").string()) << "\n"
    << "set title " << gnuplot_quote(cost_name + " per trial (" + summary.optimizer + ", " + summary.scenario + ")")
    << "\nset xlabel 'trial'\nset ylabel " << gnuplot_quote(cost_name) << "\n"
    << "set grid\nset key outside right top box\nset offsets 0.5, 0.5, 0, 0\nset xtics 1\n"
    << "set xrange [" << log.trials.front().trial - 0.5 << ":" << log.trials.back().trial + 0.5 << "]\n";
  if (log.trials.size() > 30) s << "set xtics autofreq\n";
  if (log_scale) s << "set logscale y\n";
  std::vector<std::string> plots;
  plots.push_back("'cost_best.dat' using 1:2 with steps lw 2 lc rgb '#555555' title 'best so far'");
  if (series.successes)
    plots.push_back("'cost_success.dat' using 1:2 with points pt 7 ps 1.6 lc rgb '#1a9641' title 'success'");
  if (series.failures)
    plots.push_back("'cost_failure.dat' using 1:2 with points pt 6 ps 1.6 lw 2 lc rgb '#d7301f' title 'goal not reached'");
  if (series.falls) plots.push_back("'cost_fallen.dat' using 1:2 with points pt 2 ps 1.8 lw 2 lc rgb '#7b3294' title 'fell'");
  if (!series.optimum.empty())
    plots.push_back("'cost_optimum.dat' using 1:2 with points pt 6 ps 3.2 lw 2 lc rgb '#1f4ed8' title 'optimised'");
  s << "plot ";
  for (std::size_t k = 0; k < plots.size(); ++k) s << (k ? ", \\\n     " : "") << plots[k];
  s << "\n";
  return s.str();
}

}  // namespace

Figure write_cost_figure(const FigureContext& context, const Summary& summary, const TrialHistory& log) {
  // Plot the normalised cost when every trial has it (the optimiser's objective), else j_T.
  const bool normalised = std::all_of(log.trials.begin(), log.trials.end(),
                                      [](const TrialRecord& r) { return r.cost.j_T_normalised.has_value(); });
  const CostSeries series = collect_costs(summary, log, normalised);
  if (series.plotted == 0) throw Error("trials.jsonl has no trial with a cost: no cost figure");
  write_cost_data(context, series);

  const std::string cost_name = normalised ? "normalised cost j_T" : "cost j_T";
  // Costs spanning decades (a fall next to a good trial) are unreadable on a linear axis.
  const bool log_scale = series.positive && series.high > 50.0 * series.low;
  const auto script_file = context.work_dir / "cost.gp";
  write_text_file(script_file, cost_script(context, summary, log, series, cost_name, log_scale));
  run_gnuplot(context.gnuplot, script_file, context.dir / "cost.png");

  Figure figure;
  figure.file = "cost.png";
  figure.title = "Cost per trial";
  figure.caption = "The " + cost_name + " of each of the " + std::to_string(series.plotted) +
                   " trials in order: green dots reached the goal, red circles did not" +
                   std::string(series.falls ? ", purple crosses fell" : "") +
                   "; the grey line is the best cost so far and the blue ring marks the optimised trial " +
                   std::to_string(summary.optimized.trial) + (log_scale ? " (logarithmic cost axis)." : ".");
  return figure;
}

}  // namespace wbtune::report
