// Interval8f agrees with scalar Intervalf lane by lane, bit-exactly (signed
// zeros included), on random batches with empty, point and infinite lanes.
// Built twice: with -mavx2 (AVX2 backend) and with CSG_IA_SIMD_SCALAR.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "csg/interval/simd_blend.hpp"
#include "csg/interval_simd.hpp"
#include "ia_test_support.hpp"
#include "ia_vector_rows.hpp"

namespace {

namespace ia = csg::ia;
using ia::Interval8f;
using ia::Intervalf;
using ia_test::same_bits;
using ia_test::str;

using Vec = std::function<Interval8f(Interval8f, Interval8f)>;
using Sca = std::function<Intervalf(Intervalf, Intervalf)>;

#define CSG_IA_OP2(name, expr) {name, [](Interval8f x, Interval8f y) { return expr; }, [](Intervalf x, Intervalf y) { return expr; }}
#define CSG_IA_OP1(name, expr) CSG_IA_OP2(name, ((void)y, expr))

struct Op {
  const char* name;
  Vec vec;
  Sca sca;
};

const std::vector<Op>& ops() {
  static const std::vector<Op> v = {
      CSG_IA_OP2("add", x + y), CSG_IA_OP2("sub", x - y), CSG_IA_OP2("mul", x * y), CSG_IA_OP2("div", x / y),
      CSG_IA_OP2("min", ia::min(x, y)), CSG_IA_OP2("max", ia::max(x, y)), CSG_IA_OP2("hull", ia::hull(x, y)),
      CSG_IA_OP2("intersect", ia::intersect(x, y)), CSG_IA_OP2("pow", ia::pow(x, y)),
      CSG_IA_OP2("atan2", ia::atan2(x, y)), CSG_IA_OP2("mod", ia::mod(x, y)), CSG_IA_OP2("clamp", ia::clamp(x, y, x)),
      CSG_IA_OP1("neg", -x), CSG_IA_OP1("recip", ia::recip(x)), CSG_IA_OP1("sqr", ia::sqr(x)),
      CSG_IA_OP1("sqrt", ia::sqrt(x)), CSG_IA_OP1("abs", ia::abs(x)), CSG_IA_OP1("floor", ia::floor(x)),
      CSG_IA_OP1("ceil", ia::ceil(x)), CSG_IA_OP1("exp", ia::exp(x)), CSG_IA_OP1("log", ia::log(x)),
      CSG_IA_OP1("sin", ia::sin(x)), CSG_IA_OP1("cos", ia::cos(x)), CSG_IA_OP1("tan", ia::tan(x)),
      CSG_IA_OP1("cbrt", ia::cbrt(x)), CSG_IA_OP1("sign", ia::sign(x)), CSG_IA_OP1("fract", ia::fract(x)),
      CSG_IA_OP2("runion", ia::r_union(x, y, ia::fract(y))), CSG_IA_OP2("smoothunion", ia::smooth_union(x, y, ia::fract(x))),
      CSG_IA_OP1("pown0", ia::pown(x, 0)), CSG_IA_OP1("pown1", ia::pown(x, 1)), CSG_IA_OP1("pown2", ia::pown(x, 2)),
      CSG_IA_OP1("pown3", ia::pown(x, 3)), CSG_IA_OP1("pown4", ia::pown(x, 4)), CSG_IA_OP1("pown5", ia::pown(x, 5)),
      CSG_IA_OP1("pown6", ia::pown(x, 6)), CSG_IA_OP1("pown13", ia::pown(x, 13)),
      CSG_IA_OP1("pown200", ia::pown(x, 200)), CSG_IA_OP1("pown500", ia::pown(x, 500)),
      CSG_IA_OP1("pown501", ia::pown(x, 501)), CSG_IA_OP1("pown-1", ia::pown(x, -1)),
      CSG_IA_OP1("pown-2", ia::pown(x, -2)), CSG_IA_OP1("pown-3", ia::pown(x, -3)),
      CSG_IA_OP1("pown-7", ia::pown(x, -7)), CSG_IA_OP1("pown-500", ia::pown(x, -500)),
      CSG_IA_OP1("pownmin", ia::pown(x, std::numeric_limits<long>::min())),
      CSG_IA_OP1("asin", ia::asin(x)), CSG_IA_OP1("acos", ia::acos(x)), CSG_IA_OP1("atan", ia::atan(x)), CSG_IA_OP1("sinh", ia::sinh(x)),
      CSG_IA_OP1("cosh", ia::cosh(x)), CSG_IA_OP1("tanh", ia::tanh(x)), CSG_IA_OP1("trunc", ia::trunc(x)), CSG_IA_OP1("log10", ia::log10(x)),
  };
  return v;
}

Intervalf lane_input(ia_test::Gen<float>& g) {
  switch (g.pick(11)) {
    case 0: return Intervalf::empty();
    case 1: return Intervalf::point(0.0f);
    case 2: return Intervalf::of(-0.0f, g.value() < 0 ? 0.0f : 1.0f);
    case 3: {  // near +-1, where x^500 neither overflows nor underflows
      const float a = static_cast<float>((g.pick(2) != 0 ? 1.0 : -1.0) * (1.0 + 0.3 * (g.uni() - 0.5)));
      const float b = static_cast<float>(static_cast<double>(a) + 0.1 * g.uni() * (g.pick(2) != 0 ? 1.0 : -10.0));
      return a <= b ? Intervalf::of(a, b) : Intervalf::of(b, a);
    }
    default: return g.interval();
  }
}

TEST(Simd, BackendIsTheOneRequested) {
#if defined(CSG_IA_EXPECT_AVX2)
  EXPECT_EQ(CSG_IA_SIMD_AVX2, 1);
#else
  EXPECT_EQ(CSG_IA_SIMD_AVX2, 0);
#endif
}

TEST(Simd, AgreesWithScalarBitExactly) {
  ia_test::Gen<float> g(4242);
  for (const Op& op : ops()) {
    int bad = 0;
    for (int batch = 0; batch < 1500; ++batch) {
      Intervalf xs[8], ys[8];
      float xl[8], xh[8], yl[8], yh[8];
      for (int i = 0; i < 8; ++i) {
        xs[i] = lane_input(g);
        ys[i] = g.pick(6) == 0 ? xs[i] : lane_input(g);
        xl[i] = xs[i].lo;
        xh[i] = xs[i].hi;
        yl[i] = ys[i].lo;
        yh[i] = ys[i].hi;
      }
      const Interval8f r = op.vec(Interval8f::load(xl, xh), Interval8f::load(yl, yh));
      for (int i = 0; i < 8; ++i) {
        const Intervalf want = op.sca(xs[i], ys[i]);
        if (!same_bits(r.lane(i), want) && bad++ < 3)
          ADD_FAILURE() << op.name << " lane " << i << " x=" << str(xs[i]) << " y=" << str(ys[i]) << " simd "
                        << str(r.lane(i)) << " scalar " << str(want);
      }
    }
    EXPECT_EQ(bad, 0) << op.name;
  }
}

TEST(Simd, ComparisonsAndSelectAgree) {
  ia_test::Gen<float> g(777);
  int bad = 0;
  for (int batch = 0; batch < 3000; ++batch) {
    Interval8f x = Interval8f::empty(), y = Interval8f::empty();
    Intervalf xs[8], ys[8];
    for (int i = 0; i < 8; ++i) {
      xs[i] = lane_input(g);
      ys[i] = g.pick(4) == 0 ? xs[i] : lane_input(g);
      x.set_lane(i, xs[i]);
      y.set_lane(i, ys[i]);
    }
    const ia::Tri8 c[] = {ia::lt(x, y), ia::le(x, y), ia::gt(x, y), ia::ge(x, y), ia::eq(x, y), ia::ne(x, y),
                          ia::tri_and(ia::lt(x, y), ia::ne(x, y)), ia::tri_or(ia::gt(x, y), ia::eq(x, y))};
    const Interval8f s = ia::select(c[0], x, y);
    for (int i = 0; i < 8; ++i) {
      const ia::Tri w[] = {ia::lt(xs[i], ys[i]), ia::le(xs[i], ys[i]), ia::gt(xs[i], ys[i]), ia::ge(xs[i], ys[i]),
                           ia::eq(xs[i], ys[i]), ia::ne(xs[i], ys[i]),
                           ia::tri_and(ia::lt(xs[i], ys[i]), ia::ne(xs[i], ys[i])),
                           ia::tri_or(ia::gt(xs[i], ys[i]), ia::eq(xs[i], ys[i]))};
      for (int k = 0; k < 8; ++k) bad += c[k].lane(i) != w[k];
      bad += !same_bits(s.lane(i), ia::select(w[0], xs[i], ys[i]));
    }
  }
  EXPECT_EQ(bad, 0);
}

// exp, log, sin, cos (poly_elementary.hpp) in their regimes: ends near
// k pi/2, both sides of sin/cos's reduction limit (2^20, beyond it the libm
// path per lane, mixed with reduced lanes), exp's clamps, log near 1 and 0.
Intervalf elementary_input(ia_test::Gen<float>& g) {
  const double sgn = g.pick(2) != 0 ? 1.0 : -1.0;
  double a = 0;
  switch (g.pick(6)) {
    case 0: a = 1.5707963267948966 * static_cast<double>(g.pick(1000)); break;
    case 1: a = std::ldexp(1.0, 20) * (1.0 + (g.uni() - 0.5) * 1e-5); break;
    case 2: a = std::ldexp(1.0, 20 + g.pick(100)) * (1.0 + g.uni()); break;
    case 3: a = -120.0 + 230.0 * g.uni(); break;
    case 4: a = 1.0 + (g.uni() - 0.5) * std::ldexp(1.0, -g.pick(30)); break;
    default: a = std::ldexp(g.uni(), -g.pick(150)); break;
  }
  const float lo = static_cast<float>(sgn * a);
  const float hi = g.pick(3) == 0 ? lo : ia::step(lo, g.pick(20));
  return Intervalf::of(lo, hi);
}

TEST(Simd, ElementaryAgreeAcrossRegimes) {
  ia_test::Gen<float> g(9191);
  const char* names[] = {"exp", "log", "sin", "cos"};
  int bad[4] = {};
  for (int batch = 0; batch < 20000; ++batch) {
    Intervalf xs[8];
    float xl[8], xh[8];
    for (int i = 0; i < 8; ++i) {
      xs[i] = g.pick(8) == 0 ? lane_input(g) : elementary_input(g);
      xl[i] = xs[i].lo;
      xh[i] = xs[i].hi;
    }
    const Interval8f x = Interval8f::load(xl, xh);
    const Interval8f r[4] = {ia::exp(x), ia::log(x), ia::sin(x), ia::cos(x)};
    for (int i = 0; i < 8; ++i) {
      const Intervalf w[4] = {ia::exp(xs[i]), ia::log(xs[i]), ia::sin(xs[i]), ia::cos(xs[i])};
      for (int f = 0; f < 4; ++f)
        if (!same_bits(r[f].lane(i), w[f]) && bad[f]++ < 3)
          ADD_FAILURE() << names[f] << " lane " << i << " x=" << str(xs[i]) << " simd " << str(r[f].lane(i))
                        << " scalar " << str(w[f]);
    }
  }
  for (int f = 0; f < 4; ++f) EXPECT_EQ(bad[f], 0) << names[f];
}

// The binary32 IEEE 1788 rows of exp, log, sin, cos through Interval8f: each
// row in every lane position (beside the other rows), contained, and equal to
// Intervalf's result.
TEST(Simd, Ieee1788Binary32ElementaryRows) {
  std::ifstream in(std::string(CSG_IA_VECTORS_DIR) + "/binary32.tsv");
  ASSERT_TRUE(in.good()) << "the vendored tests/data/ia-vectors are missing";
  std::vector<std::pair<std::string, std::pair<Intervalf, Intervalf>>> rows;  // op, (x, out)
  std::string line;
  while (std::getline(in, line)) {
    const std::vector<std::string> col = ia_test::columns(line);
    if (col.empty() || (col[0] != "exp" && col[0] != "log" && col[0] != "sin" && col[0] != "cos")) continue;
    std::vector<ia_test::Arg> args;
    ia_test::Arg out;
    ASSERT_TRUE(ia_test::parse_row(col, args, out)) << line;
    rows.push_back({col[0], {ia_test::to_interval<float>(args[0]), ia_test::to_interval<float>(out)}});
  }
  ASSERT_GE(rows.size(), 40u);
  int bad = 0;
  for (std::size_t first = 0; first < rows.size(); ++first) {
    Interval8f x = Interval8f::empty();
    for (int i = 0; i < 8; ++i) x.set_lane(i, rows[(first + static_cast<std::size_t>(i)) % rows.size()].second.first);
    const Interval8f r[4] = {ia::exp(x), ia::log(x), ia::sin(x), ia::cos(x)};
    for (int i = 0; i < 8; ++i) {
      const auto& row = rows[(first + static_cast<std::size_t>(i)) % rows.size()];
      const int f = row.first == "exp" ? 0 : row.first == "log" ? 1 : row.first == "sin" ? 2 : 3;
      const Intervalf xi = row.second.first, want = row.second.second, got = r[f].lane(i);
      const Intervalf sca = f == 0 ? ia::exp(xi) : f == 1 ? ia::log(xi) : f == 2 ? ia::sin(xi) : ia::cos(xi);
      if ((!ia::subset(want, got) || !same_bits(got, sca)) && bad++ < 3)
        ADD_FAILURE() << row.first << " " << str(xi) << ": lanes " << str(got) << " scalar " << str(sca) << " want "
                      << str(want);
    }
  }
  EXPECT_EQ(bad, 0);
}

TEST(Simd, Pown500Overflow) {
  const Interval8f r = ia::pown(Interval8f::broadcast(Intervalf::of(-1.2f, 1.2f)), 500);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(r.lane(i).lo, 0.0f);
    EXPECT_EQ(r.lane(i).hi, Intervalf::inf());
  }
}

}  // namespace
