#include "wbtune/parallel/result_text.hpp"

namespace wbtune::parallel {

namespace {

constexpr std::string_view kValue = "value\n";
constexpr std::string_view kError = "error\n";

bool starts_with(std::string_view text, std::string_view head) { return text.substr(0, head.size()) == head; }

}  // namespace

std::string result_text(const JobResult& result) {
  if (!result.ok()) return std::string(kError) + result.error;
  return std::string(kValue) + result.value;
}

std::optional<JobResult> result_from_text(std::string_view text) {
  if (starts_with(text, kValue)) return JobResult{std::string(text.substr(kValue.size())), ""};
  if (starts_with(text, kError) && text.size() > kError.size()) return JobResult{"", std::string(text.substr(kError.size()))};
  return std::nullopt;
}

}  // namespace wbtune::parallel
