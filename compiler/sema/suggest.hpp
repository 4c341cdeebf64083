#pragma once
// "did you mean ...?" for unknown names, fields and arguments.
#include <string>
#include <string_view>
#include <vector>

namespace csg::sema {

std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `name` when it is close enough to be a likely typo
// (ties go to the first candidate); empty otherwise.
std::string closest_name(std::string_view name, const std::vector<std::string>& candidates);

// "" or " (did you mean 'sphere'?)"-style suffix for a message.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace csg::sema
