#pragma once
// The long double side of the harness: real points of a float interval and
// the value of each op at them (NaN where the op is undefined: set-based
// domains drop those points, as docs/interval.md says).
#include <string>
#include <vector>

namespace csg::glsl_ia {

// Points of [lo, hi] as reals: both ends (an infinite end stands for +-2^200),
// three interior points, and +-2^-16000 when 0 is in reach (poles and domain
// edges at 0: 1/y, log x, atan2 near the negative x axis).
std::vector<long double> real_points(float lo, float hi);

// Op values; NaN when undefined at the point. Unknown names throw.
long double ref_unary(const std::string& op, long double x);
long double ref_binary(const std::string& op, long double x, long double y);
long double ref_ternary(const std::string& op, long double a, long double b, long double c);

// Values the range over [lo, hi] reaches beyond the sampled points: the
// extrema k pi/2 of sin and cos, and +-inf across a pole of tan.
std::vector<long double> critical_values(const std::string& op, float lo, float hi);

// Whether [lo, hi] encloses v, with the reference's own slack (2^-56
// relative: its rounding, far below a float ulp).
bool encloses(float lo, float hi, long double v);

std::string describe(float x);  // "%a (%g)"

}  // namespace csg::glsl_ia
