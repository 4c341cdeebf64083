// Interval8f: eight float intervals with the semantics of csg::ia::Intervalf
// lane by lane, bit-exactly (same formulas, same operand order, same
// nextUp/nextDown). AVX2 when __AVX2__ is defined, else a scalar-array
// fallback; CSG_IA_SIMD_SCALAR forces the fallback. + - * / sqr sqrt abs min
// max clamp floor ceil trunc sign fract mod pown exp log sin cos hull
// intersect, comparisons and select run vectorized; the other libm-based
// functions (tan atan2 pow cbrt ...) call the scalar Intervalf code per lane.
#pragma once

#include "csg/interval.hpp"
#include "csg/interval/simd_core.hpp"        // Interval8f, Tri8, arithmetic, comparisons, select
#include "csg/interval/simd_elementary.hpp"  // pown exp log sin cos tan cbrt pow atan2 ...
