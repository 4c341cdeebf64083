#include "runtime/mesh/mesh.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "compiler/ir/interpreter_field.hpp"
#include "runtime/mesh/qef.hpp"
#include "runtime/mesh/quad_split.hpp"
#include "tests/mesh/mesh_checks.hpp"

namespace csg::mesh {
namespace {

using test::expect_closed_manifold;
using test::Meshed;
using test::mesh_file;
using test::mesh_text;

double cell_diagonal(const Meshed& m) {
  return std::sqrt(m.cell[0] * m.cell[0] + m.cell[1] * m.cell[1] + m.cell[2] * m.cell[2]);
}

long long euler_characteristic(const Mesh& m) {
  // On a closed manifold every edge has two triangles: E = 3F / 2.
  const long long f = static_cast<long long>(m.triangles.size());
  return static_cast<long long>(m.vertices.size()) - 3 * f / 2 + f;
}

double enclosed_volume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    const auto &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6;
}

// Each vertex lies within a cell diagonal of the zero set: the interpreter's
// values at the vertex and at that distance along each axis and the normal
// change sign (or vanish).
void expect_vertices_near_surface(const Meshed& m) {
  const double d = cell_diagonal(m);
  int far = 0;
  for (std::size_t i = 0; i < m.mesh.vertices.size(); ++i) {
    const auto& p = m.mesh.vertices[i];
    const auto& n = m.mesh.normals[i];
    double lo = m.checker->point(p[0], p[1], p[2]), hi = lo;
    const double dirs[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {n[0], n[1], n[2]}};
    for (const auto& dir : dirs)
      for (double s : {-d, d}) {
        const double v = m.checker->point(p[0] + s * dir[0], p[1] + s * dir[1], p[2] + s * dir[2]);
        lo = std::fmin(lo, v);
        hi = std::fmax(hi, v);
      }
    if (!(lo <= 0 && hi >= 0)) ++far;
  }
  EXPECT_EQ(far, 0) << "vertices farther than a cell diagonal from the surface";
}

const char* kSphere = "import primitives;\nscene main bounds(vec3(-1.5), vec3(1.5)) = sphere();\n";
const char* kTorus = "import primitives;\nscene main bounds(vec3(-1.6), vec3(1.6)) = torus();\n";
// Corners off the grid planes, so each lies strictly inside a cell.
const char* kBlock =
    "import primitives;\n"
    "scene main bounds(vec3(-1), vec3(1)) = block(corner: vec3(-0.61, -0.57, -0.53), size: vec3(1.2, 1.1, 1.0));\n";

TEST(Mesh, SphereIsClosedWithEulerTwoAtTwoDepths) {
  for (int depth : {4, 6}) {
    const Meshed m = mesh_text(kSphere, depth);
    expect_closed_manifold(m);
    EXPECT_EQ(euler_characteristic(m.mesh), 2) << "depth " << depth;
    expect_vertices_near_surface(m);
  }
}

TEST(Mesh, TorusIsClosedWithEulerZeroAtTwoDepths) {
  for (int depth : {4, 6}) {
    const Meshed m = mesh_text(kTorus, depth);
    expect_closed_manifold(m);
    EXPECT_EQ(euler_characteristic(m.mesh), 0) << "depth " << depth;
    expect_vertices_near_surface(m);
  }
}

// At depth 7 (cells of 3/128) the sphere's volume is within 0.2% of 4 pi / 3.
TEST(Mesh, SphereVolumeAtDepthSeven) {
  const Meshed m = mesh_text(kSphere, 7);
  expect_closed_manifold(m);
  EXPECT_EQ(euler_characteristic(m.mesh), 2);
  const double truth = 4 * std::numbers::pi / 3;
  EXPECT_NEAR(enclosed_volume(m.mesh), truth, 0.002 * truth);
}

TEST(Mesh, TorusVolumeAtDepthSeven) {
  const Meshed m = mesh_text(kTorus, 7);
  expect_closed_manifold(m);
  // (1 - rho)^2 + z^2 = 1/8: a tube of radius r = sqrt(1/8) about the unit circle.
  const double truth = 2 * std::numbers::pi * std::numbers::pi * 0.125;
  EXPECT_NEAR(enclosed_volume(m.mesh), truth, 0.005 * truth);
}

// Sharp features: every corner of the block has a vertex within a tenth of a cell.
TEST(Mesh, BlockCornersStaySharp) {
  for (int depth : {4, 5}) {
    const Meshed m = mesh_text(kBlock, depth);
    expect_closed_manifold(m);
    EXPECT_EQ(euler_characteristic(m.mesh), 2);
    const double lo[3] = {-0.61, -0.57, -0.53}, size[3] = {1.2, 1.1, 1.0};
    for (int corner = 0; corner < 8; ++corner) {
      double q[3];
      for (int k = 0; k < 3; ++k) q[k] = lo[k] + ((corner >> k & 1) ? size[k] : 0);
      double best = 1e300;
      for (const auto& v : m.mesh.vertices)
        best = std::fmin(best, std::hypot(v[0] - q[0], v[1] - q[1], v[2] - q[2]));
      EXPECT_LT(best, 0.1 * m.cell[0]) << "depth " << depth << " corner " << corner;
    }
    const double truth = size[0] * size[1] * size[2];
    EXPECT_NEAR(enclosed_volume(m.mesh), truth, 0.01 * truth);
  }
}

// Interval culling: at depth 6 most of the 2^18 leaves are never reached.
TEST(Mesh, CullingVisitsFarFewerCellsThanTheGrid) {
  const Meshed m = mesh_text(kSphere, 6);
  EXPECT_GT(m.stats.cells_culled, 0);
  EXPECT_LT(m.stats.cells_evaluated, (1 << 18) / 4);
  EXPECT_LT(m.stats.leaf_cells, 8 * 4 * 64 * 64);  // about the sphere's area in cells, not the volume
}

TEST(Mesh, MaterialsFollowTheScene) {
  const Meshed m = mesh_file("examples/paper/fig2_cube_sphere_difference.csg", 5);
  bool steel = false, gold = false;
  for (int id : m.mesh.materials) {
    steel |= id != 0;
    gold |= id != m.mesh.materials.front();
  }
  EXPECT_TRUE(steel);
  EXPECT_TRUE(gold) << "two materials expected on the cube minus sphere";
}

// Progress: each octree level once, in order, then the two later stages.
TEST(Mesh, ReportsProgressPerLevelAndStage) {
  auto c = driver::compile_text("mesh_test.csg", kSphere, {});
  auto field = ir::interpreter_field(*c->module, *driver::select_scene(*c, "main"));
  MeshOptions o;
  o.depth = 4;
  std::vector<int> levels;
  long long last = 0;
  bool monotone = true;
  o.progress = [&](int level, int depth, long long cells) {
    EXPECT_EQ(depth, 4);
    monotone = monotone && cells >= last;
    last = cells;
    levels.push_back(level);
  };
  MeshStats st;
  mesh_field(*field, render::Region{{-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5}}, o, &st);
  EXPECT_EQ(levels, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_TRUE(monotone);
  EXPECT_EQ(last, st.cells_evaluated);
}

TEST(Mesh, RejectsBadDepthAndEmptyRegion) {
  auto c = driver::compile_text("mesh_test.csg", kSphere, {});
  auto field = ir::interpreter_field(*c->module, *driver::select_scene(*c, "main"));
  render::Region r{{-1, -1, -1}, {1, 1, 1}};
  MeshOptions o;
  o.depth = kMaxDepth + 1;
  EXPECT_THROW(mesh_field(*field, r, o), std::invalid_argument);
  o.depth = 3;
  render::Region flat{{-1, -1, 0}, {1, 1, 0}};
  EXPECT_THROW(mesh_field(*field, flat, o), std::invalid_argument);
}

// Three orthogonal planes meeting at a point: the QEF finds the corner; one
// plane alone leaves the mass point's tangential position.
TEST(Qef, CornerAndPlane) {
  std::vector<Plane> planes = {{{0.3, 0.1, 0.2}, {1, 0, 0}}, {{0.0, 0.4, 0.9}, {0, 1, 0}}, {{0.7, 0.8, 0.5}, {0, 0, 1}}};
  const auto x = solve_qef(planes);
  EXPECT_NEAR(x[0], 0.3, 1e-12);
  EXPECT_NEAR(x[1], 0.4, 1e-12);
  EXPECT_NEAR(x[2], 0.5, 1e-12);
  std::vector<Plane> flat = {{{0.2, 0.0, 1.0}, {0, 0, 1}}, {{0.4, 0.6, 1.0}, {0, 0, 1}}};
  const auto y = solve_qef(flat);
  EXPECT_NEAR(y[0], 0.3, 1e-12);
  EXPECT_NEAR(y[1], 0.3, 1e-12);
  EXPECT_NEAR(y[2], 1.0, 1e-12);
}

// The shorter diagonal, unless its split has a triangle of (near) zero area:
// q0 q1 q2 on one line makes the short q0-q2 split degenerate, so q1-q3.
TEST(QuadSplit, ShorterDiagonalUnlessItsTriangleIsDegenerate) {
  const std::array<double, 3> a{-1, 0, 0}, b{0, -0.5, 0}, c{1, 0, 0}, d{0, 5, 0};
  EXPECT_TRUE(split_on_first_diagonal(a, b, c, d));  // q0-q2 is shorter, both its triangles fine
  EXPECT_FALSE(split_on_first_diagonal(b, c, d, a));  // the same quad from q1: q1-q3 is the shorter one
  const std::array<double, 3> on_line{0, 0, 0};
  EXPECT_FALSE(split_on_first_diagonal(a, on_line, c, d));
  EXPECT_TRUE(split_on_first_diagonal(on_line, c, d, a));
  EXPECT_GT(triangle_area(on_line, c, d), 0);
  EXPECT_EQ(triangle_area(a, on_line, c), 0);
  EXPECT_NEAR(triangle_area(a, c, d), 5, 1e-15);
}

}  // namespace
}  // namespace csg::mesh
