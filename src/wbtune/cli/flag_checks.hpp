#pragma once
// Checks of command-line values with messages that say what was expected and repeat the
// value; CLI11 puts the flag in front ("--max-trials: expected a whole number >= 1, got -3").
#include "wbtune/common/error.hpp"

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

namespace wbtune::cli {

// A whole number in [minimum, maximum], written in decimal digits.
inline CLI::Validator whole_number(long long minimum, long long maximum) {
  return CLI::Validator(
      [minimum, maximum](std::string& text) -> std::string {
        long long value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        const std::string range = maximum == std::numeric_limits<long long>::max()
                                      ? ">= " + std::to_string(minimum)
                                      : "in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]";
        if (text.empty() || error != std::errc() || stop != end || value < minimum || value > maximum)
          return "expected a whole number " + range + ", got '" + text + "'";
        return {};
      },
      "INT", "whole_number");
}

// A finite number > 0 (CLI11's PositiveNumber prints its range as a 309-digit number).
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || stop != end || !std::isfinite(value) || !(value > 0.0))
          return "expected a finite number > 0, got '" + text + "'";
        return {};
      },
      "NUMBER", "positive_number");
}

// "a,b,c" -> finite numbers; the message names the flag, the whole value and the bad entry.
inline Eigen::VectorXd parse_number_list(const std::string& flag, const std::string& text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    double value = 0.0;
    const char* end = item.data() + item.size();
    const auto [stop, error] = std::from_chars(item.data(), end, value);
    if (item.empty() || error != std::errc() || stop != end || !std::isfinite(value))
      throw Error(flag + " " + text + ": value " + std::to_string(values.size() + 1) + " ('" + item +
                  "') is not a finite number; expected finite numbers separated by commas");
    values.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace wbtune::cli
