// The stdlib's HyperFun library against HyperFun's own formulas: each scene
// of examples/hyperfun/FILE.csg equals -F at random points, where F is the
// HyperFun function (f >= 0 inside) written here from its definition, apart
// from the .csg. Enclosures of the same scenes: enclosure_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "compiler/ir/interpreter.hpp"
#include "tests/support/compile_example.hpp"
#include "tests/examples/hyperfun_formulas.hpp"
#include "tests/examples/hyperfun_sardef_formulas.hpp"

namespace csg::test {
namespace {

struct Case {
  const char* file;   // under examples/hyperfun/, without .csg
  const char* scene;
  hf::Formula F;      // HyperFun's value (>= 0 inside)
};

using hf::V3;
const V3 kC{0.3, -0.2, 0.4};  // the centre primitives.csg uses
// operators.csg's two spheres, as HyperFun values.
double opA(double x, double y, double z) { return hf::sphere({x, y, z}, {-0.35, 0, 0}, 0.8); }
double opB(double x, double y, double z) { return hf::sphere({x, y, z}, {0.4, 0.15, 0}, 0.7); }
// space_maps.csg's block and sphere.
double smBox(V3 q) { return hf::block(q, {-0.6, -0.3, -0.9}, 1.2, 0.6, 1.8); }
double smBall(V3 q) { return hf::sphere(q, {0.1, 0, 0}, 0.8); }
const V3 kC1{-0.5, 0, 0}, kC2{0.45, 0.1, 0}, kC3{0, 0.6, -0.2};  // soft.csg's

// arrays.csg's helix centres and trefoil polyline, computed here apart from the .csg.
double helix_blobby(V3 x) {
  double f = 0;
  for (int i = 0; i < 50; ++i) {
    const V3 c{0.9 * std::cos(0.4 * i), 0.9 * std::sin(0.4 * i), -1.2 + 0.05 * i};
    f += std::exp(-12 * hf::dist2(x, c));
  }
  return f - 0.5;
}
V3 trefoil(double s) {
  return {0.4 * (std::sin(s) + 2 * std::sin(2 * s)), 0.4 * (std::cos(s) - 2 * std::cos(2 * s)), -0.4 * std::sin(3 * s)};
}
double knot_curve(V3 x) {
  double f = 0;
  for (int i = 0; i < 200; ++i)
    f += hf::conv_line_term(x, trefoil(6.283185307179586 * i / 200), trefoil(6.283185307179586 * (i + 1) / 200), 6);
  return f - 0.2;
}

const Case kCases[] = {
    {"primitives", "sphere", [](double x, double y, double z, double) { return hf::sphere({x, y, z}, kC, 1.1); }},
    {"primitives", "ellipsoid",
     [](double x, double y, double z, double) { return hf::ellipsoid({x, y, z}, kC, 1.2, 0.8, 0.6); }},
    {"primitives", "cylinder_x", [](double x, double y, double z, double) { return hf::cylinder({x, y, z}, kC, 0.7, 0); }},
    {"primitives", "cylinder_y", [](double x, double y, double z, double) { return hf::cylinder({x, y, z}, kC, 0.7, 1); }},
    {"primitives", "cylinder_z", [](double x, double y, double z, double) { return hf::cylinder({x, y, z}, kC, 0.7, 2); }},
    {"primitives", "ellcylinder_x",
     [](double x, double y, double z, double) { return hf::ell_cylinder({x, y, z}, kC, 0.9, 0.5, 0); }},
    {"primitives", "ellcylinder_y",
     [](double x, double y, double z, double) { return hf::ell_cylinder({x, y, z}, kC, 0.9, 0.5, 1); }},
    {"primitives", "ellcylinder_z",
     [](double x, double y, double z, double) { return hf::ell_cylinder({x, y, z}, kC, 0.9, 0.5, 2); }},
    {"primitives", "cone_x", [](double x, double y, double z, double) { return hf::ell_cone({x, y, z}, kC, 0.6, 0.6, 0); }},
    {"primitives", "cone_y", [](double x, double y, double z, double) { return hf::ell_cone({x, y, z}, kC, 0.6, 0.6, 1); }},
    {"primitives", "cone_z", [](double x, double y, double z, double) { return hf::ell_cone({x, y, z}, kC, 0.6, 0.6, 2); }},
    {"primitives", "ellcone_x", [](double x, double y, double z, double) { return hf::ell_cone({x, y, z}, kC, 0.7, 0.4, 0); }},
    {"primitives", "ellcone_y", [](double x, double y, double z, double) { return hf::ell_cone({x, y, z}, kC, 0.7, 0.4, 1); }},
    {"primitives", "ellcone_z", [](double x, double y, double z, double) { return hf::ell_cone({x, y, z}, kC, 0.7, 0.4, 2); }},
    {"primitives", "torus_x", [](double x, double y, double z, double) { return hf::torus({x, y, z}, kC, 0.8, 0.3, 0); }},
    {"primitives", "torus_y", [](double x, double y, double z, double) { return hf::torus({x, y, z}, kC, 0.8, 0.3, 1); }},
    {"primitives", "torus_z", [](double x, double y, double z, double) { return hf::torus({x, y, z}, kC, 0.8, 0.3, 2); }},
    {"primitives", "block",
     [](double x, double y, double z, double) { return hf::block({x, y, z}, {-0.5, -0.7, -0.2}, 1.2, 0.9, 1.1); }},
    {"primitives", "superellipsoid",
     [](double x, double y, double z, double) { return hf::superell({x, y, z}, kC, 1, 0.8, 0.9, 0.7, 1.3); }},
    {"primitives", "superellipsoid_int",
     [](double x, double y, double z, double) { return hf::superell({x, y, z}, kC, 1, 0.8, 0.9, 0.5, 0.5); }},

    {"soft", "blobby",
     [](double x, double y, double z, double) {
       return hf::blobby({x, y, z}, {{kC1, 3, 1.2}, {kC2, 3, 1.2}, {kC3, 3, 1.2}}, 0.6);
     }},
    {"soft", "blobby_terms",
     [](double x, double y, double z, double) { return hf::blobby({x, y, z}, {{kC1, 2, 0.7}, {kC2, 5, 1.4}}, 0.4); }},
    {"soft", "metaball",
     [](double x, double y, double z, double) {
       return hf::metaball({x, y, z}, {{kC1, 1.1, 1.2}, {kC2, 1.1, 1.2}, {kC3, 1.1, 1.2}}, 0.5);
     }},
    {"soft", "metaball_terms",
     [](double x, double y, double z, double) { return hf::metaball({x, y, z}, {{kC1, 0.8, 0.9}, {kC2, 1.3, 1.5}}, 0.3); }},
    {"soft", "soft",
     [](double x, double y, double z, double) {
       return hf::soft({x, y, z}, {{kC1, 1.1, 0}, {kC2, 1.1, 0}, {kC3, 1.1, 0}}, 0.4);
     }},
    {"soft", "soft_terms",
     [](double x, double y, double z, double) { return hf::soft({x, y, z}, {{kC1, 0.9, 0}, {kC2, 1.4, 0}}, 0.3); }},

    {"operators", "r_union", [](double x, double y, double z, double) { return hf::r_or(opA(x, y, z), opB(x, y, z)); }},
    {"operators", "r_union_alpha",
     [](double x, double y, double z, double) { return hf::r_or(opA(x, y, z), opB(x, y, z), 0.4); }},
    {"operators", "r_intersection",
     [](double x, double y, double z, double) { return hf::r_and(opA(x, y, z), opB(x, y, z)); }},
    {"operators", "r_intersection_alpha",
     [](double x, double y, double z, double) { return hf::r_and(opA(x, y, z), opB(x, y, z), 0.7); }},
    {"operators", "r_difference",
     [](double x, double y, double z, double) { return hf::r_and(opA(x, y, z), -opB(x, y, z)); }},
    {"operators", "r_difference_alpha",
     [](double x, double y, double z, double) { return hf::r_and(opA(x, y, z), -opB(x, y, z), 0.25); }},
    {"operators", "fillet_union",
     [](double x, double y, double z, double) { return hf::dblend_uni(opA(x, y, z), opB(x, y, z), 0.3); }},
    {"operators", "fillet_intersection",
     [](double x, double y, double z, double) { return hf::dblend_int(opA(x, y, z), opB(x, y, z), 0.3); }},

    {"operators", "sardef_union",
     [](double x, double y, double z, double) { return hf::sardef_union(opA(x, y, z), opB(x, y, z), 0.3, 0.3); }},
    {"operators", "sardef_intersection",
     [](double x, double y, double z, double) { return hf::sardef_intersection(opA(x, y, z), opB(x, y, z), 0.3, 0.2); }},
    {"operators", "sardef_difference",
     [](double x, double y, double z, double) { return hf::sardef_intersection(opA(x, y, z), -opB(x, y, z), 0.25, 0.35); }},
    // The planes x, y are HyperFun's -x, -y.
    {"operators", "sardef_union_planes",
     [](double x, double y, double, double) { return hf::sardef_union(-x, -y, 0.5, 0.3); }},

    {"space_maps", "twist_x",
     [](double x, double y, double z, double) { return smBox(hf::twist({x, y, z}, 0, -0.5, 0.8, -0.3, 1.2)); }},
    {"space_maps", "twist_y",
     [](double x, double y, double z, double) { return smBox(hf::twist({x, y, z}, 1, -0.5, 0.8, -0.3, 1.2)); }},
    {"space_maps", "twist_z",
     [](double x, double y, double z, double) { return smBox(hf::twist({x, y, z}, 2, -0.5, 0.8, -0.3, 1.2)); }},
    {"space_maps", "taper_x",
     [](double x, double y, double z, double) { return smBox(hf::taper({x, y, z}, 0, -0.4, 0.6, 0.5, 1.5)); }},
    {"space_maps", "taper_y",
     [](double x, double y, double z, double) { return smBox(hf::taper({x, y, z}, 1, -0.4, 0.6, 0.5, 1.5)); }},
    {"space_maps", "taper_z",
     [](double x, double y, double z, double) { return smBox(hf::taper({x, y, z}, 2, -0.4, 0.6, 0.5, 1.5)); }},
    {"space_maps", "stretch",
     [](double x, double y, double z, double) { return smBall(hf::stretch({x, y, z}, {0.2, -0.1, 0.3}, {1.4, 0.7, 1.1})); }},
    {"space_maps", "space_map_exp",
     [](double x, double y, double z, double) {
       return smBall(hf::space_map({x, y, z}, {0.8, 0, 0}, {1.2, 0.2, 0.1}, {0.3, 0.4, 0.5}, false));
     }},
    {"space_maps", "space_map_cubic",
     [](double x, double y, double z, double) {
       return smBall(hf::space_map({x, y, z}, {0.8, 0, 0}, {1.2, 0.2, 0.1}, {0.5, 0.6, 0.7}, true));
     }},
    {"space_maps", "space_map_exp2",
     [](double x, double y, double z, double) {
       V3 q = hf::space_map({x, y, z}, {0.8, 0, 0}, {1.2, 0.2, 0.1}, {0.3, 0.4, 0.5}, false);
       return smBall(hf::space_map(q, {-0.7, 0, 0}, {-1, -0.3, 0.2}, {0.4, 0.4, 0.4}, false));
     }},
    // csgc's f0 = 0.5 at the centre is HyperFun's F0 = -0.5.
    {"space_maps", "fmap_blob",
     [](double x, double y, double z, double) { return hf::fmap_blob({x, y, z}, smBall({x, y, z}), {1.1, 0.3, 0}, -0.5, 0.4); }},

    {"convolution", "conv_point",
     [](double x, double y, double z, double) { return hf::conv_point({x, y, z}, {0.2, -0.1, 0.3}, 1.7, 0.3); }},
    {"convolution", "conv_line",
     [](double x, double y, double z, double) {
       return hf::conv_line_term({x, y, z}, {-0.8, -0.2, 0.1}, {0.7, 0.4, -0.3}, 2.5) - 0.4;
     }},
    {"convolution", "conv_sum",
     [](double x, double y, double z, double) {
       return hf::conv_line_term({x, y, z}, {-0.8, 0, 0}, {0.8, 0, 0}, 3) + hf::conv_point({x, y, z}, {0, 0.7, 0}, 2, 0) -
              0.5;
     }},
    {"convolution", "conv_triangle",
     [](double x, double y, double z, double) {
       return hf::conv_triangle_term({x, y, z}, {-0.7, -0.5, 0}, {0.8, -0.3, 0.2}, {0.1, 0.7, -0.1}, 3) - 0.5;
     }},
    {"convolution", "conv_triangle_long_23",
     [](double x, double y, double z, double) {
       return hf::conv_triangle_term({x, y, z}, {0.1, 0.6, 0.1}, {-0.9, -0.4, 0}, {0.9, -0.3, -0.2}, 2.5) - 0.4;
     }},
    {"convolution", "conv_triangle_long_31",
     [](double x, double y, double z, double) {
       return hf::conv_triangle_term({x, y, z}, {0.9, -0.3, -0.2}, {0.1, 0.6, 0.1}, {-0.9, -0.4, 0}, 2.5) - 0.4;
     }},
    {"convolution", "conv_line_r",
     [](double x, double y, double z, double) { return hf::conv_line_r({x, y, z}, {{V3{-0.8, -0.2, 0.1}, V3{0.7, 0.4, -0.3}}}, 0.3); }},
    {"convolution", "conv_lines_r",
     [](double x, double y, double z, double) {
       return hf::conv_line_r({x, y, z}, {{V3{-0.8, 0, 0}, V3{0.8, 0, 0}}, {V3{0.8, 0, 0}, V3{0, 0.9, 0.2}}}, 0.25);
     }},
    {"convolution", "conv_arc",
     [](double x, double y, double z, double) {
       return hf::conv_arc_term({x, y, z}, {0.1, -0.1, 0}, 0.8, 120, {1, 0.5, 0.2}, 30, 3) - 0.3;
     }},
    {"convolution", "conv_arc_wide",
     [](double x, double y, double z, double) {
       return hf::conv_arc_term({x, y, z}, {0, 0.1, 0.1}, 0.7, 250, {0.2, 1, 0}, 50, 2.5) - 0.4;
     }},
    {"arrays", "blobby50", [](double x, double y, double z, double) { return helix_blobby({x, y, z}); }},
    {"arrays", "curve200", [](double x, double y, double z, double) { return knot_curve({x, y, z}); }},
    {"arrays", "blobby_ab",
     [](double x, double y, double z, double) { return hf::blobby({x, y, z}, {{kC1, 2, 0.7}, {kC2, 5, 1.4}, {kC3, 3, 1}}, 0.4); }},
    {"arrays", "mesh",
     [](double x, double y, double z, double) {
       const V3 v0{-0.7, -0.5, 0}, v1{0.8, -0.3, 0.2}, v2{0.1, 0.7, -0.1}, v3{0.2, -0.9, -0.4};
       return hf::conv_triangle_term({x, y, z}, v0, v1, v2, 3) + hf::conv_triangle_term({x, y, z}, v0, v3, v1, 3) - 0.5;
     }},
    // HyperFun adds the noise to a field: F + a N is f - a N' here.
    {"noise", "noise",
     [](double x, double y, double z, double) {
       return hf::sphere({x, y, z}, {0, 0, 0}, 1.2) + 0.1 * hf::noise_g({x, y, z}, 2.5, 0.7, 1.4);
     }},
    {"noise", "noise_params",
     [](double x, double y, double z, double) {
       return hf::sphere({x, y, z}, {0, 0, 0}, 1.2) + 0.05 * hf::noise_g({x, y, z}, 1.5, 3, 0.8);
     }},
    {"noise", "sawtooth",
     [](double x, double y, double z, double) {
       return hf::sphere({x, y, z}, {0, 0, 0}, 1.2) + 0.1 * hf::sawtooth(x + 0.5 * y, 6, 1, 1.5);
     }},
};

bool close(double got, double want) {
  if (std::isinf(want) || std::isinf(got)) return got == want;
  return std::abs(got - want) <= 1e-9 * (1 + std::abs(want));
}

// Test names show the scene, not the parameter's bytes.
void PrintTo(const Case& k, std::ostream* os) { *os << k.file << "/" << k.scene; }

class HyperFunTest : public ::testing::TestWithParam<Case> {};

TEST_P(HyperFunTest, IsMinusTheHyperFunFormula) {
  const Case& k = GetParam();
  auto c = compile_or_fail(std::string("examples/hyperfun/") + k.file + ".csg");
  if (!c->ok()) return;
  const ir::Function* fn = driver::select_scene(*c, k.scene);
  ASSERT_NE(fn, nullptr) << k.scene;
  ir::PointEvaluator<double> ev(*fn);
  std::vector<double> params = ir::default_params(*c->module);
  std::mt19937_64 rng(7);
  int failures = 0;
  for (int i = 0; i < 400 && failures < 5; ++i) {
    double q[3];
    for (int a = 0; a < 3; ++a)
      q[a] = std::uniform_real_distribution<double>(fn->bounds_lo[a], fn->bounds_hi[a])(rng);
    double t = std::uniform_real_distribution<double>(0, 3)(rng);
    double want = -k.F(q[0], q[1], q[2], t);
    double got = ev.eval(q[0], q[1], q[2], t, params).field;
    if (std::isnan(want) && std::isnan(got)) continue;
    if (!close(got, want)) {
      ++failures;
      ADD_FAILURE() << k.scene << " at (" << q[0] << ", " << q[1] << ", " << q[2] << ") t=" << t << ": got " << got
                    << ", -HyperFun " << want;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Library, HyperFunTest, ::testing::ValuesIn(kCases), [](const auto& param_info) {
  return std::string(param_info.param.file) + "_" + param_info.param.scene;
});

}  // namespace
}  // namespace csg::test
