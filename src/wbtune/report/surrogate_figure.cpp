#include "wbtune/report/surrogate_figure.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/report/gnuplot.hpp"
#include "wbtune/report/text_file.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace wbtune::report {

namespace {

std::string omega_name(const Summary& summary, int index) {
  if (index >= 0 && static_cast<std::size_t>(index) < summary.omega_names.size())
    return summary.omega_names[static_cast<std::size_t>(index)];
  return "omega[" + std::to_string(index) + "]";
}

std::string omega_unit(const Summary& summary, int index) {
  if (index >= 0 && static_cast<std::size_t>(index) < summary.omega_units.size())
    return summary.omega_units[static_cast<std::size_t>(index)];
  return "";
}

// One panel: a filled map of `values` with contour lines, samples and the optimum on top.
std::string panel(double key_x, const std::string& title, const std::string& column, const std::string& contours, bool markers,
                  bool has_samples, bool has_optimum, bool has_nominal, const std::string& cblabel) {
  std::ostringstream s;
  // In map view gnuplot puts a "below" key over the tic labels: place it under the x label.
  s << "set key at screen " << key_x << ", 0.06 center center horizontal maxcols 3 maxrows 1 samplen 1\n"
    << "set title " << gnuplot_quote(title) << "\n"
    << "set cblabel " << gnuplot_quote(cblabel) << "\n"
    << "splot 'surrogate_grid.dat' using 1:2:" << column << " with pm3d notitle, \\\n"
    << "      " << gnuplot_quote(contours) << " using 1:2:(0) with lines lc rgb '#555555' lw 0.8 notitle";
  if (markers && has_samples)
    s << ", \\\n      'surrogate_samples.dat' using 1:2:(0) with points pt 7 ps 1.3 lc rgb '#1a9641' title 'samples'";
  if (markers && has_nominal)
    s << ", \\\n      'surrogate_nominal.dat' using 1:2:(0) with points pt 2 ps 2.2 lw 2.5 lc rgb 'black' title 'nominal'";
  if (markers && has_optimum)
    s << ", \\\n      'surrogate_optimum.dat' using 1:2:(0) with points pt 7 ps 2.2 lc rgb '#1f4ed8' title 'optimum'";
  s << "\n";
  return s.str();
}

// surrogate_grid.dat: one "x y mean [std]" line per grid point, scan by scan.
void write_grid_data(const FigureContext& context, const SurrogateGrid& grid) {
  std::ostringstream data;
  for (std::size_t j = 0; j < grid.y.size(); ++j) {
    for (std::size_t i = 0; i < grid.x.size(); ++i) {
      data << gnuplot_number(grid.x[i]) << ' ' << gnuplot_number(grid.y[j]) << ' ' << gnuplot_number(grid.mean[j][i]);
      if (!grid.std.empty()) data << ' ' << gnuplot_number(grid.std[j][i]);
      data << '\n';
    }
    data << '\n';  // gnuplot: a blank line ends one scan of the grid
  }
  write_text_file(context.work_dir / "surrogate_grid.dat", data.str());
}

// The samples, optimum and nominal parameters projected on the grid's two dimensions; returns
// whether the nominal parameters have both dimensions (and so were written).
bool write_marker_data(const FigureContext& context, const Summary& summary, const SurrogateGrid& grid) {
  const auto [dx, dy] = grid.dims;
  const auto project = [&](const std::vector<double>& omega) {
    return gnuplot_number(omega[static_cast<std::size_t>(dx)]) + ' ' + gnuplot_number(omega[static_cast<std::size_t>(dy)]) + '\n';
  };
  std::string samples;
  for (const auto& omega : grid.samples) samples += project(omega);
  write_text_file(context.work_dir / "surrogate_samples.dat", samples);
  if (!grid.optimum.empty()) write_text_file(context.work_dir / "surrogate_optimum.dat", project(grid.optimum));
  const bool has_nominal = summary.nominal.omega.size() > static_cast<std::size_t>(std::max(dx, dy));
  if (has_nominal) write_text_file(context.work_dir / "surrogate_nominal.dat", project(summary.nominal.omega));
  return has_nominal;
}

// "name = value unit, ..." for the components held fixed by the slice; empty for a 2-D space.
std::string slice_description(const Summary& summary, const SurrogateGrid& grid) {
  std::string slice_text;
  for (const auto& [index, value] : grid.slice_fixed) {
    slice_text += (slice_text.empty() ? "" : ", ") + omega_name(summary, index) + " = " + gnuplot_number(value);
    const std::string unit = omega_unit(summary, index);
    if (!unit.empty()) slice_text += " " + unit;
  }
  return slice_text;
}

std::string figure_title(const std::string& x_name, const std::string& y_name, const std::string& slice_text,
                         const SurrogateGrid& grid) {
  std::string title = "Surrogate of the cost over (" + x_name + ", " + y_name + ")";
  // Beyond two fixed variables the values do not fit on the figure's title line (12 variables:
  // ten values); the caption gives them in full.
  if (!slice_text.empty())
    title += grid.slice_fixed.size() <= 2 ? ": slice through the optimum at " + slice_text
                                          : ": slice through the optimum (the other values under the figure)";
  return title;
}

// surrogate.gp: the contour tables, the map settings, then one panel (mean) or two (mean, std).
std::string surrogate_script(const FigureContext& context, const Summary& summary, const SurrogateGrid& grid,
                             const std::string& x_name, const std::string& y_name, const std::string& title,
                             bool has_nominal) {
  const auto [dx, dy] = grid.dims;
  const bool two_panels = !grid.std.empty();
  std::ostringstream script;
  script << "# Surrogate figure; re-run with: gnuplot surrogate.gp\n"
         << "set terminal pngcairo size " << (two_panels ? context.width + 300 : context.width) << ","
         << context.height << " noenhanced font 'Sans,13'\n"
         << "set output " << gnuplot_quote((context.dir / "surrogate.png").string()) << "\n"
         // Contour lines are computed into a table first, then drawn flat over the map.
         << "set contour base\nset cntrparam levels auto 10\nunset surface\n"
         << "set table 'surrogate_contours_mean.dat'\nsplot 'surrogate_grid.dat' using 1:2:3\nunset table\n";
  if (two_panels)
    script << "set table 'surrogate_contours_std.dat'\nsplot 'surrogate_grid.dat' using 1:2:4\nunset table\n";
  script << "unset contour\nset surface\n"
         << "set view map\nset pm3d map interpolate 2,2\n"
         // Light-to-dark orange: green samples and a blue optimum stay visible on any value.
         << "set palette defined (0 '#fff5eb', 0.35 '#fdbe85', 0.7 '#f16913', 1 '#7f2704')\n"
         << "set xrange [" << gnuplot_number(grid.x.front()) << ":" << gnuplot_number(grid.x.back()) << "]\n"
         << "set yrange [" << gnuplot_number(grid.y.front()) << ":" << gnuplot_number(grid.y.back()) << "]\n"
         << "set xlabel " << gnuplot_quote(axis_label(x_name, omega_unit(summary, dx))) << "\n"
         << "set ylabel " << gnuplot_quote(axis_label(y_name, omega_unit(summary, dy))) << "\n"
         << "set bmargin 6\n"
         << "set tics out\nset colorbox\n";
  if (two_panels) script << "set multiplot layout 1,2 title " << gnuplot_quote(title) << " font 'Sans,14'\n";
  const bool has_samples = !grid.samples.empty();
  const bool has_optimum = !grid.optimum.empty();
  script << panel(two_panels ? 0.25 : 0.5, two_panels ? "mean" : title, "3", "surrogate_contours_mean.dat", true, has_samples, has_optimum,
                  has_nominal, "surrogate mean of the cost");
  if (two_panels) {
    script << panel(0.75, "standard deviation", "4", "surrogate_contours_std.dat", true, has_samples, has_optimum,
                    has_nominal, "surrogate std of the cost");
    script << "unset multiplot\n";
  }
  return script.str();
}

std::string surrogate_caption(const SurrogateGrid& grid, const std::string& x_name, const std::string& y_name,
                              const std::string& slice_text) {
  const bool two_panels = !grid.std.empty();
  return "Gaussian-process surrogate of the cost over (" + x_name + ", " + y_name +
         "): mean" + std::string(two_panels ? " (left) and standard deviation (right)" : "") +
         ", with the sampled parameters (green dots, " + std::to_string(grid.samples.size()) +
         " samples), the optimum (blue dot) and the nominal parameters (black cross)." +
         (slice_text.empty() ? "" : " The parameter space has more than two dimensions: this is the slice "
                                    "through the optimum at " + slice_text + ".");
}

}  // namespace

Figure write_surrogate_figure(const FigureContext& context, const Summary& summary, const SurrogateGrid& grid) {
  const auto [dx, dy] = grid.dims;
  const std::string x_name = grid.names[0].empty() ? omega_name(summary, dx) : grid.names[0];
  const std::string y_name = grid.names[1].empty() ? omega_name(summary, dy) : grid.names[1];

  write_grid_data(context, grid);
  const bool has_nominal = write_marker_data(context, summary, grid);
  const std::string slice_text = slice_description(summary, grid);
  const std::string title = figure_title(x_name, y_name, slice_text, grid);

  const auto script_file = context.work_dir / "surrogate.gp";
  write_text_file(script_file, surrogate_script(context, summary, grid, x_name, y_name, title, has_nominal));
  run_gnuplot(context.gnuplot, script_file, context.dir / "surrogate.png");

  Figure figure;
  figure.file = "surrogate.png";
  figure.title = "Surrogate model";
  figure.caption = surrogate_caption(grid, x_name, y_name, slice_text);
  return figure;
}

}  // namespace wbtune::report
