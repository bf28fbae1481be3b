#pragma once
// A figure written into the results directory, as report.html shows it.
#include <filesystem>
#include <string>

namespace wbtune::report {

struct Figure {
  std::string file;     // PNG name relative to the results directory
  std::string title;
  std::string caption;
};

// Where figure functions put their PNG (dir) and their gnuplot script and data (work_dir).
struct FigureContext {
  std::filesystem::path dir;
  std::filesystem::path work_dir;
  std::string gnuplot;
  int width = 1200;
  int height = 700;
};

}  // namespace wbtune::report
