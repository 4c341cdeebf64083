// Interval arithmetic that never lies: for every operation F and interval X,
// the true range f(X) lies inside F(X), under float32/float64 rounding,
// overflow and partial domains (IEEE 1788 set-based semantics), without
// touching the FPU rounding mode. See docs/interval.md.
//
// Header-only, C++17, standard library only. Compile with -ffp-contract=off:
// the error bounds assume every + - * / rounds once.
#pragma once

#include "csg/interval/core.hpp"        // Interval, + - * / recip sqr sqrt
#include "csg/interval/elementary.hpp"  // pown pow exp log sin cos tan atan2 cbrt
#include "csg/interval/fp.hpp"          // next_up next_down step float_down float_up
#include "csg/interval/misc.hpp"        // abs sign min max clamp floor fract mod, Tri, select
#include "csg/interval/blend.hpp"       // r_union smooth_union (monotone blends)
