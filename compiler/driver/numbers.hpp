#pragma once
// Numbers as the command line, batch files and render requests accept them.
#include <optional>
#include <string>

namespace csg::driver {

// Decimal, hex float, inf, nan; the whole text must be the number.
std::optional<double> parse_number(const std::string& text);

}  // namespace csg::driver
