// A group's leaves sampled with the group's Field: corner signs, edge
// crossings (bisection and gradients), the QEF vertex of each patch and its
// normal (docs/mesh.md, "Method" 2-4).
#include <algorithm>
#include <cmath>
#include <span>

#include "runtime/mesh/mesh_cells.hpp"
#include "runtime/mesh/qef.hpp"

namespace csg::mesh::detail {
namespace {

void eval_points(Workers& w, const std::vector<Vec>& pts, std::vector<double>& out) {
  out.assign(pts.size(), 0);
  w.run(pts.size(), [&](render::Field& f, std::size_t b, std::size_t e) {
    std::vector<double> x, y, z;
    for (std::size_t i = b; i < e; ++i) {
      x.push_back(pts[i][0]);
      y.push_back(pts[i][1]);
      z.push_back(pts[i][2]);
    }
    f.points({x, y, z}, std::span<double>(out).subspan(b, e - b));
  });
}

// The sign-changing edges of the leaves and where they cross the surface.
struct Crossings {
  std::vector<Key> edges;  // corner key * 3 + axis, sorted
  std::vector<char> low_in;  // per edge: its lower corner is the inside one
  std::vector<Plane> planes;
};

// The field at the eight corners of every leaf, sampled once per distinct
// corner (sorted (key, slot) pairs, no lookups afterwards).
class CornerSigns {
 public:
  CornerSigns() = default;
  CornerSigns(Workers& w, const Grid& g, const std::vector<Key>& leaves) : values_(leaves.size() * 8), in_(leaves.size() * 8) {
    std::vector<std::pair<Key, std::size_t>> slots;
    slots.reserve(leaves.size() * 8);
    for (std::size_t li = 0; li < leaves.size(); ++li)
      for (std::size_t d = 0; d < 8; ++d) {
        const Ix c = corner_of(ix_of(leaves[li]), d);
        slots.push_back({key_of(c[0], c[1], c[2]), li * 8 + d});
      }
    std::sort(slots.begin(), slots.end());
    std::vector<Vec> pts;
    for (std::size_t i = 0; i < slots.size(); ++i)
      if (i == 0 || slots[i].first != slots[i - 1].first) pts.push_back(corner_point(g, ix_of(slots[i].first)));
    std::vector<double> v;
    eval_points(w, pts, v);
    std::size_t k = 0;
    for (std::size_t i = 0; i < slots.size(); ++i) {
      if (i > 0 && slots[i].first != slots[i - 1].first) ++k;
      values_[slots[i].second] = v[k];
      // Boundary corners count as outside: the clipped surface gets a cap.
      in_[slots[i].second] = !g.on_boundary(ix_of(slots[i].first)) && inside(v[k]);
    }
  }
  double value(std::size_t leaf, std::size_t d) const { return values_[leaf * 8 + d]; }
  bool in(std::size_t leaf, std::size_t d) const { return in_[leaf * 8 + d] != 0; }

 private:
  std::vector<double> values_;
  std::vector<char> in_;
};

Crossings find_crossings(Workers& w, const Grid& g, const std::vector<Key>& leaves, const CornerSigns& signs) {
  Crossings x;
  struct Found {
    Key edge;
    bool low_in, capped;
    bool operator<(const Found& o) const { return edge < o.edge; }
  };
  std::vector<Found> found;
  for (std::size_t li = 0; li < leaves.size(); ++li) {
    const Ix cell = ix_of(leaves[li]);
    for (std::size_t e = 0; e < 12; ++e) {
      const std::size_t da = kCellEdges[e][0], db = kCellEdges[e][1];
      if (signs.in(li, da) == signs.in(li, db)) continue;
      const Ix a = corner_of(cell, da);
      const bool low_in = signs.in(li, da);
      // Inside the field but on the boundary: the cap lies on the boundary.
      const std::size_t out = low_in ? db : da;
      const bool capped = g.on_boundary(corner_of(cell, out)) && inside(signs.value(li, out));
      found.push_back({key_of(a[0], a[1], a[2]) * 3 + Key(axis_of_edge(e)), low_in, capped});
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<char> capped;
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (i > 0 && found[i].edge == found[i - 1].edge) continue;
    x.edges.push_back(found[i].edge);
    x.low_in.push_back(found[i].low_in);
    capped.push_back(found[i].capped);
  }
  found = {};
  const std::size_t n = x.edges.size();
  // Bisection on [0, 1] along each edge, batched: t_in is on the inside end.
  std::vector<double> t_in(n), t_out(n);
  std::vector<Vec> p0(n), p1(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t axis = std::size_t(x.edges[i] % 3);
    const Ix a = ix_of(x.edges[i] / 3);
    Ix b = a;
    ++b[axis];
    p0[i] = corner_point(g, a);
    p1[i] = corner_point(g, b);
    t_in[i] = x.low_in[i] ? 0 : 1;
    t_out[i] = 1 - t_in[i];
  }
  auto at = [&](std::size_t i, double t) {
    Vec p;
    for (std::size_t k = 0; k < 3; ++k) p[k] = p0[i][k] + (p1[i][k] - p0[i][k]) * t;
    return p;
  };
  std::vector<Vec> mid(n);
  std::vector<double> v;
  for (int it = 0; it < 10; ++it) {
    for (std::size_t i = 0; i < n; ++i) mid[i] = at(i, 0.5 * (t_in[i] + t_out[i]));
    eval_points(w, mid, v);
    for (std::size_t i = 0; i < n; ++i) (inside(v[i]) ? t_in[i] : t_out[i]) = 0.5 * (t_in[i] + t_out[i]);
  }
  for (std::size_t i = 0; i < n; ++i) mid[i] = capped[i] ? at(i, t_out[i] < 0.5 ? 0.0 : 1.0) : at(i, 0.5 * (t_in[i] + t_out[i]));
  std::vector<render::FieldGradient<double>> grads(n);
  w.run(n, [&](render::Field& f, std::size_t b, std::size_t e) {
    std::vector<double> px, py, pz;
    for (std::size_t i = b; i < e; ++i) {
      px.push_back(mid[i][0]);
      py.push_back(mid[i][1]);
      pz.push_back(mid[i][2]);
    }
    f.gradients({px, py, pz}, std::span<render::FieldGradient<double>>(grads).subspan(b, e - b));
  });
  x.planes.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec nrm{grads[i].dx, grads[i].dy, grads[i].dz};
    if (capped[i]) {  // the boundary's outward normal
      const std::size_t axis = std::size_t(x.edges[i] % 3);
      nrm = {0, 0, 0};
      nrm[axis] = t_out[i] < 0.5 ? -1 : 1;
    }
    const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    if (std::isfinite(len) && len > 0)
      for (double& c : nrm) c /= len;
    else
      nrm = {0, 0, 0};
    x.planes[i] = {mid[i], nrm};
  }
  return x;
}

// How far (in cells) a vertex is clamped inside its cell. The four cells
// around a grid edge lie in four quadrants about it, so their clamped
// vertices project, across the edge, into four quadrants at least this far
// from both planes through it: no line holds all four, and the quad's
// projected area is at least 4 margin^2 cell faces (docs/mesh.md, "Faces").
// Small enough that a sharp feature on a cell face moves by < 0.02 cell.
constexpr double kClampMargin = 1e-2;


// A vertex per surface patch of each leaf: a patch per group of inside
// corners joined by cube edges (so two sheets through one cell get two
// vertices and the mesh stays manifold). Its QEF point is clamped to the
// cell shrunk by kClampMargin, so the four vertices of a face's quad lie in
// four quadrants around its edge, apart from both planes through it.
// vertex_of: per leaf and cell edge, the vertex of the edge's patch (-1: none).
// first: per leaf, its first vertex (its vertices are contiguous), and one
// past the last vertex.
void leaf_vertices(const Grid& g, const std::vector<Key>& leaves, const CornerSigns& signs, const Crossings& x,
                   std::vector<Vec>& vertices, std::vector<std::int64_t>& vertex_of, std::vector<std::size_t>& first) {
  vertex_of.assign(leaves.size() * 12, -1);
  first.clear();
  std::vector<Plane> planes;
  for (std::size_t li = 0; li < leaves.size(); ++li) {
    first.push_back(vertices.size());
    const Ix cell = ix_of(leaves[li]);
    bool in[8];
    std::size_t group[8];
    for (std::size_t d = 0; d < 8; ++d) {
      in[d] = signs.in(li, d);
      group[d] = d;
    }
    auto root = [&](std::size_t d) {
      while (group[d] != d) d = group[d];
      return d;
    };
    for (const auto& e : kCellEdges)
      if (in[e[0]] && in[e[1]]) group[root(e[0])] = root(e[1]);
    std::ptrdiff_t edge_index[12];
    for (std::size_t e = 0; e < 12; ++e) {
      const Ix a = corner_of(cell, kCellEdges[e][0]);
      edge_index[e] = in[kCellEdges[e][0]] != in[kCellEdges[e][1]]
                          ? find(x.edges, key_of(a[0], a[1], a[2]) * 3 + Key(axis_of_edge(e)))
                          : -1;
    }
    for (std::size_t r = 0; r < 8; ++r) {
      if (!in[r] || root(r) != r) continue;
      planes.clear();
      for (std::size_t e = 0; e < 12; ++e) {
        if (edge_index[e] < 0) continue;
        const std::size_t inner = in[kCellEdges[e][0]] ? kCellEdges[e][0] : kCellEdges[e][1];
        if (root(inner) == r) planes.push_back(x.planes[static_cast<std::size_t>(edge_index[e])]);
      }
      if (planes.empty()) continue;
      Vec p = solve_qef(planes);
      for (std::size_t a = 0; a < 3; ++a) {
        const double lo = g.coord(a, cell[a]), hi = g.coord(a, cell[a] + 1), margin = kClampMargin * (hi - lo);
        p[a] = std::clamp(p[a], lo + margin, hi - margin);
      }
      for (std::size_t e = 0; e < 12; ++e) {
        if (edge_index[e] < 0) continue;
        const std::size_t inner = in[kCellEdges[e][0]] ? kCellEdges[e][0] : kCellEdges[e][1];
        if (root(inner) == r) vertex_of[li * 12 + e] = static_cast<std::int64_t>(vertices.size());
      }
      vertices.push_back(p);
    }
  }
  first.push_back(vertices.size());
}

// The unit gradient at each vertex (zero where it is not finite).
std::vector<Vec> unit_normals(render::Field& field, const std::vector<Vec>& vertices) {
  const std::size_t nv = vertices.size();
  std::vector<double> px(nv), py(nv), pz(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    px[i] = vertices[i][0];
    py[i] = vertices[i][1];
    pz[i] = vertices[i][2];
  }
  std::vector<render::FieldGradient<double>> grads(nv);
  field.gradients({px, py, pz}, grads);
  std::vector<Vec> normals(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const Vec n{grads[i].dx, grads[i].dy, grads[i].dz};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    normals[i] = std::isfinite(len) && len > 0 ? Vec{n[0] / len, n[1] / len, n[2] / len} : Vec{0, 0, 0};
  }
  return normals;
}

}  // namespace

// One group's leaves: corners, crossings, vertices and normals, with its Field.
SurfaceCells sample(render::Field& field, const Grid& g, const std::vector<Ix>& cells) {
  SurfaceCells s;
  for (const Ix& c : cells) s.leaves.push_back(key_of(c[0], c[1], c[2]));
  std::sort(s.leaves.begin(), s.leaves.end());
  Workers one(field, 1);
  const CornerSigns signs(one, g, s.leaves);
  Crossings x = find_crossings(one, g, s.leaves, signs);
  leaf_vertices(g, s.leaves, signs, x, s.vertices, s.vertex_of, s.first_vertex);
  s.normals = unit_normals(field, s.vertices);
  s.edges = std::move(x.edges);
  s.low_in = std::move(x.low_in);
  return s;
}

}  // namespace csg::mesh::detail
