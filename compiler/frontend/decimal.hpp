#pragma once
// The real number a decimal literal denotes, as the doubles around it: the
// lexer's literals and the .vm reader's constants share this one rounding.
#include <string_view>

namespace csg::fe {

struct DecimalBounds {
  double lo, hi;  // equal when the literal is a double; infinite past the largest double
};
// lit must be a plain decimal (digits, '.', an exponent; a sign allowed):
// strtod would also take hex, "inf" and "nan", which are no real numbers.
DecimalBounds decimal_bounds(std::string_view lit);

}  // namespace csg::fe
