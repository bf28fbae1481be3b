#pragma once
// What write_report() produces and with which tools.
#include "wbtune/report/figure.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wbtune::report {

struct ReportOptions {
  bool plots = true;                 // surrogate.png, trajectory.png, cost.png (needs gnuplot)
  bool snapshots = true;             // snapshots_*.png (MuJoCo off-screen rendering)
  std::string gnuplot = "gnuplot";   // executable, looked up in PATH
  int snapshot_width = 360;          // pixels per frame
  int snapshot_height = 480;
  int plot_width = 1200;
  int plot_height = 700;
};

struct ReportResult {
  std::filesystem::path html;
  std::vector<Figure> figures;
  std::vector<std::string> warnings;  // optional inputs that were missing or skipped
};

}  // namespace wbtune::report
