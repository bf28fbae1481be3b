#pragma once
// The text form of a JobResult (process_pool.hpp) where it crosses from one process to
// another: a worker's result file and an MPI rank's result message (mpi_pool.cpp). It is
// "value\n" followed by the value's bytes, or "error\n" followed by the error's text, so any
// bytes travel unchanged. Internal to parallel/: the callers of the pool see JobResult only.
#include "wbtune/parallel/process_pool.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace wbtune::parallel {

std::string result_text(const JobResult& result);
// The result `text` holds; nullopt when it starts with neither header (a truncated or foreign text).
std::optional<JobResult> result_from_text(std::string_view text);

}  // namespace wbtune::parallel
