// Containment of every GLSL prelude interval op, run on the GL path (OSMesa
// or a GPU's EGL device) over 4096 generated cases each; and the proof that
// the harness can fail: without outward rounding it must find violations.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "tests/glsl_ia/ia_harness.hpp"

namespace csg::glsl_ia {
namespace {

render::gl::GlContext& context() {
  static std::unique_ptr<render::gl::GlContext> ctx;
  if (!ctx) {
    ctx = std::make_unique<render::gl::GlContext>(render::gl::GlApi::Auto);
    std::printf("glsl_ia on %s: %s\n", ctx->route().c_str(), ctx->renderer().c_str());
  }
  return *ctx;
}

std::string report_text(const OpReport& r) {
  std::string s = r.op + ": " + std::to_string(r.violations) + " of " + std::to_string(r.cases) + " cases";
  for (const std::string& e : r.examples) s += "\n  " + e;
  return s;
}

class GlslIa : public ::testing::TestWithParam<OpSpec> {};

TEST_P(GlslIa, EnclosesTheReference) {
  const OpReport r = run_op(context(), GetParam(), {});
  std::printf("GLSL_IA %-9s cases %d violations %d (GL %.0f ms)\n", r.op.c_str(), r.cases, r.violations, r.gl_ms);
  EXPECT_GE(r.cases, 1000) << "too few cases with a real point: the generator lost its spread";
  EXPECT_EQ(r.violations, 0) << report_text(r);
}

// IA_OUTWARD = false is what `--no-outward-rounding` compiles: the same
// prelude with every step and absolute widening off. Each op that rounds
// must then be caught, so a lost rounding step cannot pass unnoticed.
class GlslIaRounding : public GlslIa {};

TEST_P(GlslIaRounding, CatchesNoOutwardRounding) {
  RunOptions o;
  o.outward_rounding = false;
  const OpReport r = run_op(context(), GetParam(), o);
  std::printf("GLSL_IA %-9s without outward rounding: %d violations of %d\n", r.op.c_str(), r.violations,
              r.cases);
  EXPECT_GT(r.violations, 0) << r.op << " passes without outward rounding: the harness cannot see it";
}

std::string op_name(const ::testing::TestParamInfo<OpSpec>& p) { return p.param.name; }
std::vector<OpSpec> rounding_ops() {
  std::vector<OpSpec> r;
  for (const OpSpec& op : all_ops())
    if (op.rounds) r.push_back(op);
  return r;
}
INSTANTIATE_TEST_SUITE_P(Prelude, GlslIa, ::testing::ValuesIn(all_ops()), op_name);
INSTANTIATE_TEST_SUITE_P(Prelude, GlslIaRounding, ::testing::ValuesIn(rounding_ops()), op_name);

}  // namespace
}  // namespace csg::glsl_ia
