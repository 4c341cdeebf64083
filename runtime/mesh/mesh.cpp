#include "runtime/mesh/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include "runtime/mesh/mesh_cells.hpp"
#include "runtime/mesh/quad_split.hpp"

namespace csg::mesh {

using namespace detail;

Mesh mesh_field(render::Field& field, const render::Region& region, const MeshOptions& options, MeshStats* stats) {
  if (options.depth < 1 || options.depth > kMaxDepth) throw std::invalid_argument("mesh depth out of range");
  for (std::size_t a = 0; a < 3; ++a)
    if (!(region.hi[a] > region.lo[a]) || !std::isfinite(region.hi[a] - region.lo[a]))
      throw std::invalid_argument("mesh region of zero size");
  Workers w(field, options.threads);
  const Grid g{region, 1u << options.depth};
  SurfaceCells cells = surface_cells(w, g, options);
  MeshStats st = cells.st;
  const std::vector<Key>& leaves = cells.leaves;
  st.leaf_cells = static_cast<long long>(leaves.size());
  if (options.progress) options.progress(options.depth + 1, options.depth, st.cells_evaluated);  // faces next

  Mesh m;
  std::swap(m.vertices, cells.vertices);
  std::swap(m.normals, cells.normals);
  const std::vector<std::int64_t>& vertex_of = cells.vertex_of;

  // A quad per sign-changing edge, from the four leaves around it, facing
  // from the inside end toward the outside end.
  const int db[4] = {-1, 0, 0, -1}, dc[4] = {-1, -1, 0, 0};
  for (std::size_t ei = 0; ei < cells.edges.size(); ++ei) {
    const Key ek = cells.edges[ei];
    const std::size_t a = std::size_t(ek % 3), b = (a + 1) % 3, c = (a + 2) % 3;
    const Ix p = ix_of(ek / 3);
    std::int64_t q[4];
    bool ok = true;
    for (std::size_t s = 0; s < 4 && ok; ++s) {
      Ix cell = p;
      if ((db[s] < 0 && cell[b] == 0) || (dc[s] < 0 && cell[c] == 0)) {
        ok = false;
        break;
      }
      cell[b] = std::uint32_t(std::int64_t(cell[b]) + db[s]);
      cell[c] = std::uint32_t(std::int64_t(cell[c]) + dc[s]);
      const std::ptrdiff_t li = find(leaves, key_of(cell[0], cell[1], cell[2]));
      // The edge's place in that cell: its lower corner, along axis a.
      const std::size_t d = (db[s] < 0 ? std::size_t(1) << b : 0) | (dc[s] < 0 ? std::size_t(1) << c : 0);
      std::size_t local = 0;
      while (kCellEdges[local][0] != d || axis_of_edge(local) != a) ++local;
      ok = li >= 0 && vertex_of[static_cast<std::size_t>(li) * 12 + local] >= 0;
      if (ok) q[s] = vertex_of[static_cast<std::size_t>(li) * 12 + local];
    }
    if (!ok) {
      ++st.open_edges;
      continue;
    }
    if (!cells.low_in[ei]) {
      std::swap(q[1], q[3]);
    }
    auto tri = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
      m.triangles.push_back({std::uint32_t(i), std::uint32_t(j), std::uint32_t(k)});
    };
    if (split_on_first_diagonal(m.vertices[std::size_t(q[0])], m.vertices[std::size_t(q[1])],
                                m.vertices[std::size_t(q[2])], m.vertices[std::size_t(q[3])])) {
      tri(q[0], q[1], q[2]);
      tri(q[0], q[2], q[3]);
    } else {
      tri(q[1], q[2], q[3]);
      tri(q[1], q[3], q[0]);
    }
  }

  if (options.progress) options.progress(options.depth + 2, options.depth, st.cells_evaluated);  // materials next
  // Materials at each triangle's centroid.
  const std::size_t nt = m.triangles.size();
  std::vector<double> mat(nt);
  // With one material every result maps to 0: nothing to evaluate.
  if (options.material_count > 1) w.run(nt, [&](render::Field& f, std::size_t b, std::size_t e) {
    std::vector<double> px, py, pz;
    for (std::size_t i = b; i < e; ++i) {
      Vec s{0, 0, 0};
      for (std::uint32_t v : m.triangles[i])
        for (std::size_t k = 0; k < 3; ++k) s[k] += m.vertices[v][k] / 3;
      px.push_back(s[0]);
      py.push_back(s[1]);
      pz.push_back(s[2]);
    }
    f.materials({px, py, pz}, std::span<double>(mat).subspan(b, e - b));
  });
  m.materials.resize(nt);
  for (std::size_t i = 0; i < nt; ++i) {
    const double r = std::nearbyint(mat[i]);
    m.materials[i] = r >= 0 && r < options.material_count ? int(r) : 0;
  }
  if (stats) *stats = st;
  return m;
}

}  // namespace csg::mesh
