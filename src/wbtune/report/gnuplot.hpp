#pragma once
// Figures are drawn by gnuplot (pngcairo terminal) run as a subprocess on a script file that
// stays next to its data, so a user can edit and re-run it.
#include <filesystem>
#include <string>
#include <string_view>

namespace wbtune::report {

// Runs `executable script` with the script's folder as working directory. Throws wbtune::Error
// when gnuplot is missing (with the package to install), fails, or leaves no `expected_output`.
void run_gnuplot(const std::string& executable, const std::filesystem::path& script,
                 const std::filesystem::path& expected_output);

// A gnuplot single-quoted string literal (a ' inside is doubled); used with `noenhanced` text
// so names such as "z'" or "j_T" print as written.
std::string gnuplot_quote(std::string_view text);

// A number as gnuplot data or script text: 10 significant digits, no locale.
std::string gnuplot_number(double x);

// The axis label "name [unit]" (just "name" without a unit).
std::string axis_label(const std::string& name, const std::string& unit);

}  // namespace wbtune::report
