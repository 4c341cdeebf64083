#include "tests/mesh/mesh_checks.hpp"

#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "compiler/driver/driver.hpp"
#include "compiler/ir/interpreter_field.hpp"
#include "runtime/mesh/quad_split.hpp"

namespace csg::mesh::test {
namespace {

double area(const Mesh& m, const std::array<std::uint32_t, 3>& t) {
  return triangle_area(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
}

Meshed mesh_main(driver::Compilation& c, const std::string& what, int depth) {
  const ir::Function* fn = c.ok() ? driver::select_scene(c, "main") : nullptr;
  if (!fn) {
    ADD_FAILURE() << what << " does not compile or has no scene main";
    return {};
  }
  return mesh_scene(*c.module, *fn, depth);
}

}  // namespace

Meshed mesh_scene(const ir::Module& module, const ir::Function& fn, int depth) {
  Meshed m;
  const render::SceneDesc desc = ir::describe_scene(module, fn);
  for (std::size_t k = 0; k < 3; ++k) {
    m.region.lo[k] = desc.bounds_lo[k];
    m.region.hi[k] = desc.bounds_hi[k];
    m.cell[k] = (desc.bounds_hi[k] - desc.bounds_lo[k]) / double(1 << depth);
  }
  auto field = ir::interpreter_field(module, fn);
  MeshOptions o;
  o.depth = depth;
  o.threads = 2;
  o.material_count = static_cast<int>(desc.materials.size());
  m.mesh = mesh_field(*field, m.region, o, &m.stats);
  m.checker = std::move(field);
  return m;
}

Meshed mesh_text(const std::string& text, int depth) {
  auto c = driver::compile_text("mesh_test.csg", text, {});
  return mesh_main(*c, text, depth);
}

Meshed mesh_file(const std::string& path, int depth) {
  auto c = driver::compile_file(std::string(CSG_SOURCE_DIR) + "/" + path, {});
  return mesh_main(*c, path, depth);
}

void expect_closed_manifold(const Meshed& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  const double min_area = 1e-9 * m.cell[0] * m.cell[1];
  int degenerate = 0, repeated = 0;
  for (const auto& t : m.mesh.triangles) {
    for (std::size_t k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) ++repeated;
    if (!(area(m.mesh, t) > min_area)) ++degenerate;
  }
  int bad = 0;
  for (const auto& [e, count] : directed) {
    const auto rev = directed.find({e.second, e.first});
    if (count != 1 || rev == directed.end() || rev->second != 1) ++bad;
  }
  EXPECT_GT(m.mesh.triangles.size(), 0u);
  EXPECT_EQ(bad, 0) << "edges not used exactly once each way";
  EXPECT_EQ(repeated, 0) << "triangles with two equal vertices";
  EXPECT_EQ(degenerate, 0) << "triangles of zero area";
  EXPECT_EQ(m.stats.open_edges, 0);
}

}  // namespace csg::mesh::test
