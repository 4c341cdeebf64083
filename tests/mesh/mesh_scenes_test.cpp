// Issue 14's list: closed, manifold output for every paper scene and every
// Table 1 primitive (examples/paper and examples/paper/primitives, every
// scene of each file) at two depths: each edge used exactly twice, once each
// way, and no degenerate triangle (docs/mesh.md, "Faces").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/mesh/mesh_checks.hpp"
#include "tests/support/compile_example.hpp"
#include "tests/support/example_files.hpp"

namespace csg::mesh {
namespace {

// Low depths keep the test in seconds; both are deep enough for two sheets
// per cell (bretzel, tangle) and for the singular points (the heart's cusp,
// the trig sphere's pinches) to reach cells of their own.
constexpr int kDepths[] = {4, 6};

std::vector<csg::test::ExampleScene> paper_scenes() {
  std::vector<csg::test::ExampleScene> out;
  for (const auto& e : csg::test::example_scenes())
    if (e.file.rfind("examples/paper/", 0) == 0) out.push_back(e);
  return out;
}

class PaperMesh : public ::testing::TestWithParam<csg::test::ExampleScene> {};

// A clipped surface (the cylinders, the trigonometric primitive's z faces)
// is closed by a cap, as boundary corners count as outside. A condition
// scene's field is the non-negative distance-like h, whose surface is a set
// rather than a solid's boundary: no corner is inside, the mesh is empty.
TEST_P(PaperMesh, IsClosedManifoldAtTwoDepths) {
  const auto c = csg::test::compile_scene(GetParam().file, GetParam().scene);
  ASSERT_NE(c.fn, nullptr);
  const bool condition = c.fn->surface != c.fn->field;
  for (int depth : kDepths) {
    SCOPED_TRACE("depth " + std::to_string(depth));
    const test::Meshed m = test::mesh_scene(c.module(), *c.fn, depth);
    if (condition) {
      EXPECT_EQ(m.mesh.triangles.size(), 0u);
      EXPECT_EQ(m.stats.open_edges, 0);
    } else {
      test::expect_closed_manifold(m);
    }
  }
}

// Every file of both folders is listed (a new paper scene cannot be missed).
TEST(PaperMeshList, HoldsThePaperScenesAndTheTwelvePrimitives) {
  int primitives = 0, figures = 0;
  for (const auto& e : paper_scenes()) (e.file.rfind("examples/paper/primitives/", 0) == 0 ? primitives : figures)++;
  EXPECT_EQ(primitives, 12);
  EXPECT_GE(figures, static_cast<int>(csg::test::paper_files().size()));
}

std::string scene_id(const ::testing::TestParamInfo<csg::test::ExampleScene>& p) { return p.param.id(); }

INSTANTIATE_TEST_SUITE_P(Paper, PaperMesh, ::testing::ValuesIn(paper_scenes()), scene_id);

}  // namespace
}  // namespace csg::mesh
