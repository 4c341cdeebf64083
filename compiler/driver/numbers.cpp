#include "compiler/driver/numbers.hpp"

#include <charconv>
#include <cstdlib>

namespace csg::driver {

std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const char* b = text.data();
  const char* e = b + text.size();
  if (*b == '+') ++b;  // from_chars rejects a leading '+'
  double v = 0;
  bool hex = (e - b > 2 && b[0] == '0' && (b[1] == 'x' || b[1] == 'X')) ||
             (e - b > 3 && b[0] == '-' && b[1] == '0' && (b[2] == 'x' || b[2] == 'X'));
  if (hex) {  // strtod reads C99 hex floats; from_chars wants no "0x"
    char* end = nullptr;
    v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size()) return std::nullopt;
    return v;
  }
  auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e) return std::nullopt;
  return v;
}

}  // namespace csg::driver
