#pragma once
// "Did you mean" help for unknown names: a typo in a frame, joint or actuator name should be
// answered with the few names the user most likely meant, not with a bare "not found".
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace wbtune::model {

// Case-insensitive Levenshtein distance.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The `count` candidates closest to `query` by edit distance (ties: candidate order).
std::vector<std::string> nearest_names(std::string_view query, const std::vector<std::string>& candidates,
                                       std::size_t count = 5);

// "'a', 'b', 'c'" for the nearest names, or "(none)" when there are no candidates.
std::string format_nearest_names(std::string_view query, const std::vector<std::string>& candidates,
                                 std::size_t count = 5);

}  // namespace wbtune::model
