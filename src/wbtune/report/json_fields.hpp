#pragma once
// Typed access to JSON fields for report/: the one implementation lives in record/ (below
// report/ and optim/, so the trials.jsonl reader shares it); report/ uses it under its old names.
#include "wbtune/record/json_fields.hpp"

namespace wbtune::report {

using record::JsonFields;
using record::read_json_file;

}  // namespace wbtune::report
