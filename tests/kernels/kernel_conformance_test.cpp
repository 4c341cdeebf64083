// Every generated kernel against the interpreter (the oracle): point values
// and gradients bit-equal in double and in float, boxes bit-equal to the box
// evaluator and containing every sampled point value, the 8-lane calls equal
// to the scalar ones lane by lane, NaN and infinite inputs defined, and the
// descriptor's metadata that of the module.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "compiler/ir/interpreter.hpp"
#include "compiler/ir/liveness.hpp"
#include "compiler/support/version.hpp"
#include "csg/interval.hpp"
#include "csg/kernel.h"

#define CSG_KERNEL(p) extern "C" const csg_kernel* csg_kernel_##p(void);
#include CSG_KERNEL_LIST
#undef CSG_KERNEL

namespace {

using Id = csg::ia::Interval<double>;
using If = csg::ia::Interval<float>;
using csg::ir::Function;

struct KernelCase {
  const char* name;
  const csg_kernel* (*get)();
};
void PrintTo(const KernelCase& c, std::ostream* os) { *os << c.name; }
const KernelCase kCases[] = {
#define CSG_KERNEL(p) {#p, csg_kernel_##p},
#include CSG_KERNEL_LIST
#undef CSG_KERNEL
};

constexpr std::size_t kPoints = 10000;
constexpr int kBoxes = 2000;
constexpr int kLanes = CSG_KERNEL_LANES;

// Bit-equal, any NaN equal to any NaN.
template <class T> bool same(T a, T b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::bit_cast<std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>>(a) ==
         std::bit_cast<std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>>(b);
}
template <class I> bool same_box(I a, I b) {
  if (a.is_empty() || b.is_empty()) return a.is_empty() && b.is_empty();
  return same(a.lo, b.lo) && same(a.hi, b.hi);
}

class KernelTest : public ::testing::TestWithParam<KernelCase> {
 protected:
  void SetUp() override {
    k_ = GetParam().get();
    ASSERT_NE(k_, nullptr);
    c_ = csg::driver::compile_file(std::string(CSG_PAPER_DIR) + "/" + GetParam().name + ".csg", {});
    ASSERT_TRUE(c_->ok());
    fn_ = csg::driver::select_scene(*c_, "");
    ASSERT_NE(fn_, nullptr);
    params_ = csg::ir::default_params(*c_->module);
    oracle_ = std::make_unique<csg::ir::PointEvaluator<long double>>(*fn_);
  }
  const double* params() const { return params_.empty() ? nullptr : params_.data(); }
  // A coordinate in the bounds widened by a tenth on each side.
  double coord(int axis) {
    const double lo = fn_->bounds_lo[axis], hi = fn_->bounds_hi[axis], w = hi - lo;
    return std::uniform_real_distribution<double>(lo - 0.1 * w, hi + 0.1 * w)(rng_);
  }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  // A random box: a centre in the bounds, half widths 2^-k of the bounds.
  Id box_axis(int axis) {
    const double c = coord(axis), w = fn_->bounds_hi[axis] - fn_->bounds_lo[axis];
    const double h = std::ldexp(w, -std::uniform_int_distribution<int>(1, 14)(rng_)) * uniform(0, 1);
    return Id::of(c - h, c + h);
  }
  static If to_float(Id x) { return If::of(csg::ia::float_down(x.lo), csg::ia::float_up(x.hi)); }
  // The field in long double where every step stays finite: the real value, near enough.
  bool exact_value(double x, double y, double z, double t, long double* out) {
    const auto r = oracle_->eval(x, y, z, t, params_);
    for (long double v : oracle_->values())
      if (!std::isfinite(v)) return false;
    *out = r.field;
    return true;
  }
  bool exact_value_l(long double x, long double y, long double z, double t, long double* out) {
    const auto r = oracle_->eval(x, y, z, t, params_);
    for (long double v : oracle_->values())
      if (!std::isfinite(v)) return false;
    *out = r.field;
    return true;
  }

  const csg_kernel* k_ = nullptr;
  std::unique_ptr<csg::driver::Compilation> c_;
  const Function* fn_ = nullptr;
  std::vector<double> params_;
  std::mt19937_64 rng_{20261215};
  std::unique_ptr<csg::ir::PointEvaluator<long double>> oracle_;
};

TEST_P(KernelTest, Metadata) {
  EXPECT_EQ(k_->abi_version, static_cast<std::uint32_t>(CSG_KERNEL_ABI_VERSION));
  EXPECT_EQ(k_->struct_size, sizeof(csg_kernel));
  EXPECT_STREQ(k_->scene_name, fn_->name.c_str());
  EXPECT_STREQ(k_->csgc_version, csg::kCsgcVersion);
  const csg::ir::ValueId roots[] = {fn_->field};
  std::uint32_t live = 0;
  for (bool b : csg::ir::live_values(*fn_, roots)) live += b ? 1 : 0;
  EXPECT_EQ(k_->op_count, live);
  EXPECT_EQ(k_->is_condition != 0, fn_->surface != fn_->field);
  EXPECT_EQ(k_->condition_box_d != nullptr, fn_->surface != fn_->field);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(k_->bounds_lo[a], fn_->bounds_lo[a]);
    EXPECT_EQ(k_->bounds_hi[a], fn_->bounds_hi[a]);
  }
  const auto& mp = c_->module->params;
  ASSERT_EQ(k_->param_count, mp.size());
  for (std::size_t i = 0; i < mp.size(); ++i) {
    EXPECT_STREQ(k_->params[i].name, mp[i].name.c_str());
    EXPECT_EQ(k_->params[i].default_value, mp[i].default_value);
    EXPECT_EQ(k_->params[i].lo, mp[i].lo);
    EXPECT_EQ(k_->params[i].hi, mp[i].hi);
  }
  const auto& mm = c_->module->materials;
  ASSERT_EQ(k_->material_count, mm.size());
  for (std::size_t i = 0; i < mm.size(); ++i) {
    EXPECT_STREQ(k_->materials[i].name, mm[i].name.c_str());
    for (int j = 0; j < 3; ++j) EXPECT_EQ(k_->materials[i].color[j], mm[i].color[j]);
    EXPECT_EQ(k_->materials[i].specular, mm[i].specular);
    EXPECT_EQ(k_->materials[i].shininess, mm[i].shininess);
    EXPECT_EQ(k_->materials[i].reflect, mm[i].reflect);
    EXPECT_EQ(k_->materials[i].transparency, mm[i].transparency);
  }
}

// FNV-1a 64 of the generated .cpp without its hash line (docs/kernel-abi.md).
TEST_P(KernelTest, SourceHashIsTheGeneratedSourcesHash) {
  std::ifstream in(std::string(CSG_KERNEL_GEN_DIR) + "/" + GetParam().name + ".cpp", std::ios::binary);
  ASSERT_TRUE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string marker = "constexpr std::uint64_t kSourceHash = ";
  const std::size_t at = text.find(marker);
  ASSERT_NE(at, std::string::npos);
  text.erase(at, text.find('\n', at) + 1 - at);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  EXPECT_EQ(k_->source_hash, h);
}

TEST_P(KernelTest, CheckInputs) {
  const std::size_t n = params_.size();
  EXPECT_EQ(k_->check_inputs(0.5, params(), n), CSG_OK);
  EXPECT_EQ(k_->check_inputs(0.5, params(), n + 1), CSG_ERR_PARAM_COUNT);
  EXPECT_EQ(k_->check_inputs(std::nan(""), params(), n), CSG_ERR_PARAM_NOT_FINITE);
  EXPECT_EQ(k_->check_inputs(HUGE_VAL, params(), n), CSG_ERR_PARAM_NOT_FINITE);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> p = params_;
    p[i] = std::nan("");
    EXPECT_EQ(k_->check_inputs(0, p.data(), n), CSG_ERR_PARAM_NOT_FINITE) << i;
    p[i] = c_->module->params[i].hi + 1;
    EXPECT_EQ(k_->check_inputs(0, p.data(), n), CSG_ERR_PARAM_OUT_OF_RANGE) << i;
    p[i] = c_->module->params[i].lo - 1;
    EXPECT_EQ(k_->check_inputs(0, p.data(), n), CSG_ERR_PARAM_OUT_OF_RANGE) << i;
  }
}

TEST_P(KernelTest, PointsEqualTheInterpreter) {
  csg::ir::PointEvaluator<double> pd(*fn_);
  csg::ir::PointEvaluator<float> pf(*fn_);
  csg::ir::PointEvaluator<double> sd(csg::ir::surface_function(*fn_));
  const std::size_t n = kPoints + 3;  // not a multiple of 8: the batch tail
  std::vector<double> x(n), y(n), z(n), out(n), mat(n), surf(n);
  std::vector<float> xf(n), yf(n), zf(n), outf(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = coord(0), y[i] = coord(1), z[i] = coord(2);
    xf[i] = static_cast<float>(x[i]), yf[i] = static_cast<float>(y[i]), zf[i] = static_cast<float>(z[i]);
  }
  const double t = 0.375;
  k_->points_d(n, x.data(), y.data(), z.data(), t, params(), out.data());
  k_->points_f(n, xf.data(), yf.data(), zf.data(), t, params(), outf.data());
  k_->materials_d(n, x.data(), y.data(), z.data(), t, params(), mat.data());
  k_->surface_points_d(n, x.data(), y.data(), z.data(), t, params(), surf.data());
  int bad = 0;
  for (std::size_t i = 0; i < n && bad < 5; ++i) {
    const auto want = pd.eval(x[i], y[i], z[i], t, params_);
    const auto wantf = pf.eval(xf[i], yf[i], zf[i], static_cast<float>(t), params_);
    const double got = k_->point_d(x[i], y[i], z[i], t, params());
    const float gotf = k_->point_f(xf[i], yf[i], zf[i], t, params());
    const bool ok = same(got, want.field) && same(out[i], want.field) && same(gotf, wantf.field) &&
                    same(outf[i], wantf.field) && same(mat[i], want.material) &&
                    same(surf[i], sd.eval(x[i], y[i], z[i], t, params_).field);
    if (!ok) {
      ++bad;
      ADD_FAILURE() << "at (" << x[i] << ", " << y[i] << ", " << z[i] << "): kernel " << got << " / " << out[i]
                    << " float " << gotf << " / " << outf[i] << " material " << mat[i] << "; interpreter "
                    << want.field << " float " << wantf.field << " material " << want.material;
    }
  }
}

TEST_P(KernelTest, GradientsEqualTheInterpreter) {
  csg::ir::GradientEvaluator<double> gd(*fn_);
  csg::ir::GradientEvaluator<float> gf(*fn_);
  const std::size_t n = 2003;
  std::vector<double> x(n), y(n), z(n), v(n), gx(n), gy(n), gz(n);
  std::vector<float> xf(n), yf(n), zf(n), vf(n), gxf(n), gyf(n), gzf(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = coord(0), y[i] = coord(1), z[i] = coord(2);
    xf[i] = static_cast<float>(x[i]), yf[i] = static_cast<float>(y[i]), zf[i] = static_cast<float>(z[i]);
  }
  const double t = 1.25;
  k_->gradients_d(n, x.data(), y.data(), z.data(), t, params(), v.data(), gx.data(), gy.data(), gz.data());
  k_->gradients_f(n, xf.data(), yf.data(), zf.data(), t, params(), vf.data(), gxf.data(), gyf.data(), gzf.data());
  int bad = 0;
  for (std::size_t i = 0; i < n && bad < 5; ++i) {
    const auto w = gd.eval(x[i], y[i], z[i], t, params_);
    const auto wf = gf.eval(xf[i], yf[i], zf[i], static_cast<float>(t), params_);
    const bool ok = same(v[i], w.value) && same(gx[i], w.dfdx) && same(gy[i], w.dfdy) && same(gz[i], w.dfdz) &&
                    same(vf[i], wf.value) && same(gxf[i], wf.dfdx) && same(gyf[i], wf.dfdy) &&
                    same(gzf[i], wf.dfdz);
    if (!ok) {
      ++bad;
      ADD_FAILURE() << "at (" << x[i] << ", " << y[i] << ", " << z[i] << "): kernel " << v[i] << " [" << gx[i]
                    << " " << gy[i] << " " << gz[i] << "] interpreter " << w.value << " [" << w.dfdx << " "
                    << w.dfdy << " " << w.dfdz << "]";
    }
  }
}

TEST_P(KernelTest, BoxesEqualTheInterpreterAndContainPointValues) {
  csg::ir::BoxEvaluator<double> bd(*fn_);
  csg::ir::BoxEvaluator<float> bf(*fn_);
  const double t = 0.75;
  int bad = 0;
  for (int b = 0; b < kBoxes / kLanes && bad < 5; ++b) {
    Id X[kLanes], Y[kLanes], Z[kLanes];
    double xl[kLanes], xh[kLanes], yl[kLanes], yh[kLanes], zl[kLanes], zh[kLanes], lo[kLanes], hi[kLanes];
    float fxl[kLanes], fxh[kLanes], fyl[kLanes], fyh[kLanes], fzl[kLanes], fzh[kLanes], flo[kLanes], fhi[kLanes];
    for (int i = 0; i < kLanes; ++i) {
      X[i] = box_axis(0), Y[i] = box_axis(1), Z[i] = box_axis(2);
      xl[i] = X[i].lo, xh[i] = X[i].hi, yl[i] = Y[i].lo, yh[i] = Y[i].hi, zl[i] = Z[i].lo, zh[i] = Z[i].hi;
      const If fx = to_float(X[i]), fy = to_float(Y[i]), fz = to_float(Z[i]);
      fxl[i] = fx.lo, fxh[i] = fx.hi, fyl[i] = fy.lo, fyh[i] = fy.hi, fzl[i] = fz.lo, fzh[i] = fz.hi;
    }
    k_->box8_d(xl, xh, yl, yh, zl, zh, t, params(), lo, hi);
    k_->box8_f(fxl, fxh, fyl, fyh, fzl, fzh, t, params(), flo, fhi);
    for (int i = 0; i < kLanes; ++i) {
      const csg_interval_d r = k_->box_d({xl[i], xh[i]}, {yl[i], yh[i]}, {zl[i], zh[i]}, t, params());
      const csg_interval_f rf = k_->box_f({fxl[i], fxh[i]}, {fyl[i], fyh[i]}, {fzl[i], fzh[i]}, t, params());
      const Id want = bd.eval(X[i], Y[i], Z[i], t, params_);
      const If wantf = bf.eval(If{fxl[i], fxh[i]}, If{fyl[i], fyh[i]}, If{fzl[i], fzh[i]}, static_cast<float>(t),
                               params_);
      const Id got{r.lo, r.hi}, got8{lo[i], hi[i]};
      const If gotf{rf.lo, rf.hi}, gotf8{flo[i], fhi[i]};
      if (!same_box(got, want) || !same_box(got8, got) || !same_box(gotf, wantf) || !same_box(gotf8, gotf)) {
        ++bad;
        ADD_FAILURE() << "box " << b << " lane " << i << ": kernel [" << got.lo << ", " << got.hi << "] 8-lane ["
                      << got8.lo << ", " << got8.hi << "] float [" << gotf.lo << ", " << gotf.hi << "] 8-lane ["
                      << gotf8.lo << ", " << gotf8.hi << "]; interpreter [" << want.lo << ", " << want.hi
                      << "] float [" << wantf.lo << ", " << wantf.hi << "]";
      }
      for (int s = 0; s < 8; ++s) {
        const double px = s == 0 ? X[i].lo : uniform(X[i].lo, X[i].hi);
        const double py = s == 0 ? Y[i].lo : uniform(Y[i].lo, Y[i].hi);
        const double pz = s == 0 ? Z[i].lo : uniform(Z[i].lo, Z[i].hi);
        long double v = 0;
        if (!exact_value(px, py, pz, t, &v)) continue;
        if (!(got.lo <= v && v <= got.hi) || !(gotf.lo <= v && v <= gotf.hi)) {
          ++bad;
          ADD_FAILURE() << "value " << static_cast<double>(v) << " at (" << px << ", " << py << ", " << pz
                        << ") outside [" << got.lo << ", " << got.hi << "] / float [" << gotf.lo << ", "
                        << gotf.hi << "]";
        }
      }
    }
  }
}

TEST_P(KernelTest, SegmentsEqualTheirBoxesAndContainPointValues) {
  csg::ir::BoxEvaluator<double> bd(*fn_);
  csg::ir::BoxEvaluator<float> bf(*fn_);
  const double t = 0.25;
  int bad = 0;
  for (int b = 0; b < kBoxes / kLanes && bad < 5; ++b) {
    double o[3][kLanes], d[3][kLanes], t0[kLanes], t1[kLanes], lo[kLanes], hi[kLanes];
    float of[3][kLanes], df[3][kLanes], t0f[kLanes], t1f[kLanes], flo[kLanes], fhi[kLanes];
    for (int i = 0; i < kLanes; ++i) {
      for (int a = 0; a < 3; ++a) {
        o[a][i] = coord(a);
        d[a][i] = uniform(-1, 1);
        of[a][i] = static_cast<float>(o[a][i]);
        df[a][i] = static_cast<float>(d[a][i]);
      }
      t0[i] = uniform(0, 2);
      t1[i] = t0[i] + std::ldexp(uniform(0, 1), -std::uniform_int_distribution<int>(0, 12)(rng_));
      t0f[i] = static_cast<float>(t0[i]);
      t1f[i] = std::max(t0f[i], static_cast<float>(t1[i]));
    }
    k_->segments8_d(o[0], o[1], o[2], d[0], d[1], d[2], t0, t1, t, params(), lo, hi);
    k_->segments8_f(of[0], of[1], of[2], df[0], df[1], df[2], t0f, t1f, t, params(), flo, fhi);
    for (int i = 0; i < kLanes; ++i) {
      Id A[3];
      If Af[3];
      for (int a = 0; a < 3; ++a) {
        A[a] = Id::point(o[a][i]) + Id::of(t0[i], t1[i]) * Id::point(d[a][i]);
        Af[a] = If::point(of[a][i]) + If::of(t0f[i], t1f[i]) * If::point(df[a][i]);
      }
      const Id want = bd.eval(A[0], A[1], A[2], t, params_);
      const If wantf = bf.eval(Af[0], Af[1], Af[2], static_cast<float>(t), params_);
      const Id got{lo[i], hi[i]};
      const If gotf{flo[i], fhi[i]};
      if (!same_box(got, want) || !same_box(gotf, wantf)) {
        ++bad;
        ADD_FAILURE() << "segment " << b << " lane " << i << ": kernel [" << got.lo << ", " << got.hi
                      << "] float [" << gotf.lo << ", " << gotf.hi << "]; interpreter [" << want.lo << ", "
                      << want.hi << "] float [" << wantf.lo << ", " << wantf.hi << "]";
      }
      for (int s = 0; s < 4; ++s) {
        const long double u = s == 0 ? t0[i] : s == 1 ? t1[i] : uniform(t0[i], t1[i]);
        long double v = 0;
        if (!exact_value_l(o[0][i] + u * d[0][i], o[1][i] + u * d[1][i], o[2][i] + u * d[2][i], t, &v)) continue;
        if (!(got.lo <= v && v <= got.hi)) {
          ++bad;
          ADD_FAILURE() << "segment value " << static_cast<double>(v) << " outside [" << got.lo << ", " << got.hi
                        << "]";
        }
        const long double uf = s == 0 ? t0f[i] : s == 1 ? t1f[i] : t0f[i] + (t1f[i] - t0f[i]) * 0.5L;
        if (!exact_value_l(of[0][i] + uf * df[0][i], of[1][i] + uf * df[1][i], of[2][i] + uf * df[2][i], t, &v))
          continue;
        if (!(gotf.lo <= v && v <= gotf.hi)) {
          ++bad;
          ADD_FAILURE() << "float segment value " << static_cast<double>(v) << " outside [" << gotf.lo << ", "
                        << gotf.hi << "]";
        }
      }
    }
  }
}

// The three-valued condition over a box agrees with h at sampled points.
TEST_P(KernelTest, ConditionBoxAgreesWithPoints) {
  if (!k_->is_condition) GTEST_SKIP() << "not a condition scene";
  int decided = 0;
  for (int b = 0; b < kBoxes; ++b) {
    const Id X = box_axis(0), Y = box_axis(1), Z = box_axis(2);
    const csg_tri r = k_->condition_box_d({X.lo, X.hi}, {Y.lo, Y.hi}, {Z.lo, Z.hi}, 0, params());
    const csg_interval_d h = k_->box_d({X.lo, X.hi}, {Y.lo, Y.hi}, {Z.lo, Z.hi}, 0, params());
    EXPECT_EQ(r, h.lo > 0 ? CSG_TRI_FALSE : (h.lo <= h.hi && h.hi <= 0) ? CSG_TRI_TRUE : CSG_TRI_UNKNOWN);
    if (r == CSG_TRI_UNKNOWN) continue;
    ++decided;
    for (int s = 0; s < 8; ++s) {
      long double v = 0;
      if (!exact_value(uniform(X.lo, X.hi), uniform(Y.lo, Y.hi), uniform(Z.lo, Z.hi), 0, &v)) continue;
      if (r == CSG_TRI_FALSE) {
        EXPECT_GT(v, 0) << "box " << b;
      } else {
        EXPECT_EQ(v, 0) << "box " << b;
      }
    }
  }
  EXPECT_GT(decided, 0);
}

// NaN and infinities in, something defined out: malformed boxes read as
// empty, infinite ones as the interpreter reads Interval::of of them.
TEST_P(KernelTest, NonFiniteInputs) {
  csg::ir::BoxEvaluator<double> bd(*fn_);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = HUGE_VAL;
  const double specials[] = {nan, inf, -inf, 0.0, -0.0, std::numeric_limits<double>::max(), 1e-310};
  for (double a : specials)
    for (double b : specials) {
      (void)k_->point_d(a, b, 0.5, a, params());
      (void)k_->point_f(static_cast<float>(a), static_cast<float>(b), 0.5f, b, params());
      double v, gx, gy, gz, m;
      k_->gradients_d(1, &a, &b, &a, 0, params(), &v, &gx, &gy, &gz);
      k_->materials_d(1, &a, &b, &a, 0, params(), &m);
      const csg_interval_d r = k_->box_d({a, b}, {-inf, inf}, {b, a}, 0, params());
      const Id want = bd.eval(Id::of(a, b), Id::of(-inf, inf), Id::of(b, a), 0.0, params_);
      EXPECT_TRUE(same_box(Id{r.lo, r.hi}, want)) << a << " " << b;
      const csg_interval_f rf = k_->box_f({static_cast<float>(a), static_cast<float>(b)}, {-HUGE_VALF, HUGE_VALF},
                                          {0, 0}, nan, params());
      (void)rf;
    }
  float lo[kLanes], hi[kLanes], ninf[kLanes], pinf[kLanes], fnan[kLanes];
  for (int i = 0; i < kLanes; ++i) ninf[i] = -HUGE_VALF, pinf[i] = HUGE_VALF, fnan[i] = std::nanf("");
  k_->box8_f(ninf, pinf, fnan, fnan, pinf, ninf, 0, params(), lo, hi);
  k_->segments8_f(fnan, pinf, ninf, pinf, fnan, ninf, ninf, pinf, 0, params(), lo, hi);
  for (int i = 0; i < kLanes; ++i) {
    const csg_interval_f r = k_->box_f({-HUGE_VALF, HUGE_VALF}, {fnan[i], fnan[i]}, {HUGE_VALF, -HUGE_VALF}, 0,
                                       params());
    k_->box8_f(ninf, pinf, fnan, fnan, pinf, ninf, 0, params(), lo, hi);
    EXPECT_TRUE(same_box(If{lo[i], hi[i]}, If{r.lo, r.hi}));
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, KernelTest, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<KernelCase>& i) { return std::string(i.param.name); });

}  // namespace
