#include "wbtune/report/trajectory_figure.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/trial_log_columns.hpp"
#include "wbtune/report/gnuplot.hpp"
#include "wbtune/report/text_file.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <sstream>
#include <string_view>

namespace wbtune::report {

namespace {

namespace columns = trial_log;

const std::array<std::string, 3> kAxes{"x", "y", "z"};

// t, reference x y z, actual x y z, goal error of one trial (trial_log's columns, looked up by
// name), for gnuplot: columns 1, 2-4, 5-7 and 8 of the .dat file, as the script below uses them.
void write_trial_data(const std::filesystem::path& file, const CsvTable& table) {
  std::vector<std::size_t> picked{table.column(columns::kTime)};
  for (const auto* axes : {&columns::kReference, &columns::kActual})
    for (const std::string_view name : *axes) picked.push_back(table.column(name));
  picked.push_back(table.column(columns::kGoalError));
  std::ostringstream out;
  out << "# t ref_x ref_y ref_z act_x act_y act_z goal_err (from " << table.file.filename().string() << ")\n";
  for (const auto& row : table.rows) {
    for (std::size_t k = 0; k < picked.size(); ++k) out << (k ? " " : "") << gnuplot_number(row[picked[k]]);
    out << '\n';
  }
  write_text_file(file, out.str());
}

double range(const CsvTable& table, std::string_view column) {
  const std::vector<double> v = table.values(column);
  if (v.empty()) return 0.0;
  const auto [low, high] = std::minmax_element(v.begin(), v.end());
  return *high - *low;
}

// The optimised coordinates are those whose reference moves (a waypoint the optimiser shapes);
// a coordinate held still carries no information.
std::vector<int> shown_coordinates(const CsvTable& nominal, const CsvTable& optimized) {
  std::vector<int> shown;
  for (int k = 0; k < 3; ++k)
    if (std::max(range(nominal, columns::kReference[static_cast<std::size_t>(k)]),
                 range(optimized, columns::kReference[static_cast<std::size_t>(k)])) > 1e-3)
      shown.push_back(k);
  if (shown.empty()) shown = {0, 1, 2};
  return shown;
}

// summary.json's goal, else the optimised reference's final point.
std::array<double, 3> goal_point(const Summary& summary, const CsvTable& optimized) {
  std::array<double, 3> goal{};
  if (summary.goal.has_value()) {
    goal = *summary.goal;
  } else {
    const auto& last = optimized.rows.back();
    for (std::size_t k = 0; k < 3; ++k) goal[k] = last[optimized.column(columns::kReference[k])];
  }
  return goal;
}

// trajectory.gp: one panel per shown coordinate, then the goal error.
std::string trajectory_script(const FigureContext& context, const Summary& summary, const std::vector<int>& shown,
                              const std::array<double, 3>& goal) {
  const int panels = static_cast<int>(shown.size()) + 1;
  std::ostringstream s;
  s << "# Trajectory figure; re-run with: gnuplot trajectory.gp\n"
    << "set terminal pngcairo size " << context.width << "," << std::max(context.height, 260 * panels)
    << " noenhanced font 'Sans,13'\n"
    << "set output " << gnuplot_quote((context.dir / "trajectory.png").string()) << "\n"
    << "set multiplot layout " << panels << ",1 title "
    << gnuplot_quote("Task point of " + summary.scenario + ": reference vs actual, nominal (trial " +
                     std::to_string(summary.nominal.trial) + ") and optimised (trial " +
                     std::to_string(summary.optimized.trial) + ")")
    << " font 'Sans,14'\n"
    << "set grid\nset key outside right top\nset lmargin 12\nset rmargin 30\n"
    // Keep the goal line and the curves off the frame border.
    << "set offsets 0, 0, graph 0.06, graph 0.06\n";
  for (const int k : shown) {
    const int ref = 2 + k, act = 5 + k;
    s << "set ylabel " << gnuplot_quote(kAxes[static_cast<std::size_t>(k)] + " [m]") << "\nunset xlabel\n"
      << "plot 'trajectory_nominal.dat' using 1:" << ref
      << " with lines dt 2 lw 2 lc rgb '#2166ac' title " << gnuplot_quote(kAxes[k] + "_ref nominal") << ", \\\n"
      << "     'trajectory_nominal.dat' using 1:" << act
      << " with lines lw 2 lc rgb '#2166ac' title " << gnuplot_quote(kAxes[k] + "_real nominal") << ", \\\n"
      << "     'trajectory_optimized.dat' using 1:" << ref
      << " with lines dt 2 lw 2 lc rgb '#d6604d' title " << gnuplot_quote(kAxes[k] + "_ref optimised") << ", \\\n"
      << "     'trajectory_optimized.dat' using 1:" << act
      << " with lines lw 2 lc rgb '#d6604d' title " << gnuplot_quote(kAxes[k] + "_real optimised") << ", \\\n"
      << "     " << gnuplot_number(goal[static_cast<std::size_t>(k)]) << " with lines dt 3 lw 1.5 lc rgb '#1a9641' title "
      << gnuplot_quote("goal " + kAxes[k]) << "\n";
  }
  s << "set xlabel 't [s]'\nset ylabel 'goal error [m]'\n"
    << "plot 'trajectory_nominal.dat' using 1:8 with lines lw 2 lc rgb '#2166ac' title 'nominal', \\\n"
    << "     'trajectory_optimized.dat' using 1:8 with lines lw 2 lc rgb '#d6604d' title 'optimised'\n"
    << "unset multiplot\n";
  return s.str();
}

}  // namespace

Figure write_trajectory_figure(const FigureContext& context, const Summary& summary, const CsvTable& nominal,
                               const CsvTable& optimized) {
  for (const CsvTable* table : {&nominal, &optimized})
    if (table->rows.empty()) throw Error(table->file.string() + ": no data rows");
  write_trial_data(context.work_dir / "trajectory_nominal.dat", nominal);
  write_trial_data(context.work_dir / "trajectory_optimized.dat", optimized);

  const std::vector<int> shown = shown_coordinates(nominal, optimized);
  const std::array<double, 3> goal = goal_point(summary, optimized);
  const auto script_file = context.work_dir / "trajectory.gp";
  write_text_file(script_file, trajectory_script(context, summary, shown, goal));
  run_gnuplot(context.gnuplot, script_file, context.dir / "trajectory.png");

  std::string coordinates;
  for (const int k : shown) coordinates += (coordinates.empty() ? "" : ", ") + kAxes[static_cast<std::size_t>(k)];
  Figure figure;
  figure.file = "trajectory.png";
  figure.title = "Task trajectory";
  figure.caption = "Reference (dashed) and actual (solid) world " + coordinates +
                   " of the optimised task point against time, for the nominal trial " +
                   std::to_string(summary.nominal.trial) + " (blue) and the optimised trial " +
                   std::to_string(summary.optimized.trial) + " (red); dotted green: the goal (" +
                   (summary.goal.has_value() ? "from summary.json" : "the optimised reference's final point") +
                   "). Bottom: distance to the goal.";
  return figure;
}

}  // namespace wbtune::report
