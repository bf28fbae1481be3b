#pragma once
// QpProblem <-> JSON, so the controller can record the QPs it really solves and the tests can
// replay them (tests/qp/data/*.json). Matrices are lists of rows; numbers are written with
// round-trip precision; non-finite values are the strings "inf", "-inf" and "nan" (a problem
// with NaN can be recorded to debug it; solving it gives InvalidInput).
//
// File layout: {"format": "wbtune-qp-1", "note": "...", "expected_status": "Optimal" (optional),
//               "H": [[...]], "g": [...], "A_eq": [[...]], "b_eq": [...], "C": [[...]],
//               "c_lower": [...], "c_upper": [...], "x_lower": [...], "x_upper": [...]}
#include "wbtune/qp/qp_problem.hpp"

#include <optional>
#include <string>

namespace wbtune::qp {

struct RecordedQp {
  QpProblem problem;
  std::string note;                        // where the problem came from
  std::optional<QpStatus> expected_status;  // what a correct solver returns, if recorded
};

std::string qp_to_json_string(const RecordedQp& recorded);
// `source` names the text in error messages (a file path, usually).
RecordedQp qp_from_json_string(const std::string& text, const std::string& source);

// Throw wbtune::Error naming the file and field when the file cannot be written/read/parsed.
void save_qp(const std::string& path, const QpProblem& problem, const std::string& note = "",
             std::optional<QpStatus> expected_status = std::nullopt);
RecordedQp load_qp(const std::string& path);

}  // namespace wbtune::qp
