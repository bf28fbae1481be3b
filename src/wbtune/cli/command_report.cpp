// `wbtune report DIR`: figures and report.html for an optimisation results directory.
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/report/write_report.hpp"

#include <iostream>

namespace {

const wbtune::cli::RegisterCommand reg{
    {"", "report", "Turn an optimisation results directory into figures (PNG) and report.html",
     [](CLI::App& app) {
       static std::string dir;
       static wbtune::report::ReportOptions options;
       static bool no_plots = false, no_snapshots = false;
       app.add_option("DIR", dir, "results directory (holds summary.json, trials.jsonl, trial_NNNN*.csv, surrogate.json)")
           ->required();
       app.add_flag("--no-plots", no_plots, "skip the gnuplot figures (surrogate, trajectory, cost)");
       app.add_flag("--no-snapshots", no_snapshots, "skip the rendered robot snapshots");
       app.add_option("--gnuplot", options.gnuplot, "gnuplot executable")->capture_default_str();
       app.add_option("--snapshot-width", options.snapshot_width, "pixels per snapshot frame")->capture_default_str();
       app.add_option("--snapshot-height", options.snapshot_height, "pixels per snapshot frame")->capture_default_str();
       app.callback([] {
         options.plots = !no_plots;
         options.snapshots = !no_snapshots;
         const wbtune::report::ReportResult result = wbtune::report::write_report(dir, options);
         for (const std::string& warning : result.warnings) std::cerr << "wbtune report: warning: " << warning << "\n";
         for (const wbtune::report::Figure& figure : result.figures) std::cout << "wrote " << figure.file << "\n";
         std::cout << "wrote " << result.html.string() << "\n";
       });
     }}};

}  // namespace
