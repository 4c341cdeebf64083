#include "compiler/frontend/decimal.hpp"

#include <cfenv>
#include <cstdlib>
#include <string>

namespace csg::fe {

// strtod honours the rounding mode: rounding down and up gives the doubles
// just below and above the real value.
DecimalBounds decimal_bounds(std::string_view lit) {
  const std::string text(lit);
  const int saved = std::fegetround();
  std::fesetround(FE_DOWNWARD);
  const double lo = std::strtod(text.c_str(), nullptr);
  std::fesetround(FE_UPWARD);
  const double hi = std::strtod(text.c_str(), nullptr);
  std::fesetround(saved);
  return {lo, hi};
}

}  // namespace csg::fe
