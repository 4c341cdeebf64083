// Compiled as C++17: generated kernels include these headers in C++17 mode.
#include <gtest/gtest.h>

#include "csg/interval.hpp"
#include "csg/interval_simd.hpp"

static_assert(__cplusplus == 201703L, "this file must build as C++17");

TEST(Cxx17, HeadersCompileAndWork) {
  namespace ia = csg::ia;
  constexpr ia::Intervalf e = ia::Intervalf::empty();
  static_assert(e.is_empty(), "constexpr empty");
  const ia::Intervalf r = ia::sqrt(ia::Intervalf::of(-5.0f, 25.0f));
  EXPECT_EQ(r.lo, 0.0f);
  EXPECT_TRUE(r.contains(5.0f));
  const ia::Interval8f v = ia::Interval8f::broadcast(r) * ia::Interval8f::broadcast(r);
  EXPECT_TRUE(v.lane(7).contains(25.0f));
}
