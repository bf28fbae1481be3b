#pragma once
// report.html: one self-contained page (inline CSS, relative links to the PNGs).
#include "wbtune/report/figure.hpp"
#include "wbtune/report/results_data.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace wbtune::report {

std::string html_escape(std::string_view text);

std::string render_html(const Summary& summary, const TrialHistory& log, const std::vector<Figure>& figures,
                        const std::vector<std::string>& warnings);

}  // namespace wbtune::report
