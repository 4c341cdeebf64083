#include "runtime/mesh/mesh.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <thread>

#include "runtime/mesh/qef.hpp"
#include "runtime/mesh/quad_split.hpp"

namespace csg::mesh {
namespace {

using Key = std::uint64_t;
using Vec = std::array<double, 3>;
using Ix = std::array<std::uint32_t, 3>;

Key key_of(std::uint32_t i, std::uint32_t j, std::uint32_t k) {
  return Key(i) | Key(j) << 16 | Key(k) << 32;
}
Ix ix_of(Key key) {
  return {std::uint32_t(key & 0xffff), std::uint32_t(key >> 16 & 0xffff), std::uint32_t(key >> 32 & 0xffff)};
}

// A Field per thread; work is split into contiguous chunks (run) or taken
// item by item (each).
class Workers {
 public:
  Workers(render::Field& field, unsigned threads) {
    fields_.push_back(&field);
    for (unsigned t = 1; t < std::max(1u, threads); ++t) {
      owned_.push_back(field.clone());
      fields_.push_back(owned_.back().get());
    }
  }
  void run(std::size_t n, const std::function<void(render::Field&, std::size_t, std::size_t)>& fn) {
    const std::size_t parts = std::min<std::size_t>(fields_.size(), (n + 1023) / 1024);
    if (parts <= 1) {
      if (n > 0) fn(*fields_[0], 0, n);
      return;
    }
    parallel(parts, [&](std::size_t p) { fn(*fields_[p], n * p / parts, n * (p + 1) / parts); });
  }
  // fn(field, i) for every i < n, each thread taking the next item in turn.
  void each(std::size_t n, const std::function<void(render::Field&, std::size_t)>& fn) {
    std::atomic<std::size_t> next{0};
    parallel(std::min(fields_.size(), n), [&](std::size_t p) {
      try {
        for (std::size_t i; (i = next++) < n;) fn(*fields_[p], i);
      } catch (...) {
        next = n;  // the others stop after their current item
        throw;
      }
    });
  }

 private:
  void parallel(std::size_t parts, const std::function<void(std::size_t)>& fn) {
    if (parts <= 1) {
      if (parts == 1) fn(0);
      return;
    }
    std::vector<std::thread> pool;
    std::vector<std::exception_ptr> errors(parts);
    for (std::size_t p = 0; p < parts; ++p)
      pool.emplace_back([&, p] {
        try {
          fn(p);
        } catch (...) {
          errors[p] = std::current_exception();
        }
      });
    for (auto& t : pool) t.join();
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
  }

  std::vector<render::Field*> fields_;
  std::vector<std::unique_ptr<render::Field>> owned_;
};

// The leaf grid: corner i on axis a lies at lo + i * step, the last at hi
// exactly, so the boxes of every level nest.
struct Grid {
  render::Region region;
  std::uint32_t n;  // cells per axis
  double coord(std::size_t a, std::uint32_t i) const {
    if (i >= n) return region.hi[a];
    return region.lo[a] + (region.hi[a] - region.lo[a]) * (double(i) / double(n));
  }
  bool on_boundary(const Ix& c) const {
    for (std::size_t a = 0; a < 3; ++a)
      if (c[a] == 0 || c[a] >= n) return true;
    return false;
  }
};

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

bool inside(double v) { return v < 0; }  // NaN: outside

// A cell of the level whose cells span `span` leaf cells per axis.
render::Region cell_region(const Grid& g, const Ix& c, std::uint32_t span) {
  render::Region r{};
  for (std::size_t a = 0; a < 3; ++a) {
    r.lo[a] = g.coord(a, c[a] * span);
    r.hi[a] = g.coord(a, (c[a] + 1) * span);
  }
  return r;
}

void push_children(const Ix& c, std::vector<Ix>& out) {
  for (std::uint32_t d = 0; d < 8; ++d)
    out.push_back({2 * c[0] + (d & 1), 2 * c[1] + (d >> 1 & 1), 2 * c[2] + (d >> 2 & 1)});
}

// Octree culling from `level` (cells of level l, not yet evaluated) down to
// level `stop`: the cells of `stop` whose enclosure may contain 0. Cells
// touching the region's boundary are never culled as full: their boundary
// corners count as outside. `progress`: called after each level.
std::vector<Ix> cull_levels(Workers& w, const Grid& g, std::vector<Ix> level, int l, int stop, int depth,
                            MeshStats& st, const MeshOptions* progress = nullptr) {
  for (; l <= stop; ++l) {
    const std::uint32_t span = 1u << (depth - l);
    std::vector<ia::Interval<double>> enc(level.size());
    w.run(level.size(), [&](render::Field& f, std::size_t b, std::size_t e) {
      std::vector<ia::Interval<double>> x, y, z;
      for (std::size_t i = b; i < e; ++i) {
        const render::Region r = cell_region(g, level[i], span);
        x.push_back({r.lo[0], r.hi[0]});
        y.push_back({r.lo[1], r.hi[1]});
        z.push_back({r.lo[2], r.hi[2]});
      }
      f.boxes({x, y, z}, std::span<ia::Interval<double>>(enc).subspan(b, e - b));
    });
    st.cells_evaluated += static_cast<long long>(level.size());
    std::vector<Ix> next;
    for (std::size_t i = 0; i < level.size(); ++i) {
      const Ix& c = level[i];
      const ia::Interval<double> r = enc[i];
      const bool empty = r.lo > 0 || (r.lo == ia::Interval<double>::inf() && r.hi == -ia::Interval<double>::inf());
      const bool touches = c[0] == 0 || c[1] == 0 || c[2] == 0 || (c[0] + 1) * span >= g.n ||
                           (c[1] + 1) * span >= g.n || (c[2] + 1) * span >= g.n;
      const bool full = r.lo <= r.hi && r.hi < 0 && !touches;
      if (empty || full) {
        ++st.cells_culled;
        continue;
      }
      if (l == stop) next.push_back(c);
      else push_children(c, next);
    }
    level = std::move(next);
    if (progress && progress->progress) progress->progress(l, depth, st.cells_evaluated);
  }
  return level;
}

std::ptrdiff_t find(const std::vector<Key>& sorted, Key k) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), k);
  return it != sorted.end() && *it == k ? it - sorted.begin() : -1;
}

Vec corner_point(const Grid& g, const Ix& c) { return {g.coord(0, c[0]), g.coord(1, c[1]), g.coord(2, c[2])}; }

// The sign-changing edges of the leaves and where they cross the surface.
struct Crossings {
  std::vector<Key> edges;  // corner key * 3 + axis, sorted
  std::vector<char> low_in;  // per edge: its lower corner is the inside one
  std::vector<Plane> planes;
};

const std::size_t kCellEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

Ix corner_of(const Ix& cell, std::size_t d) {
  return {cell[0] + std::uint32_t(d & 1), cell[1] + std::uint32_t(d >> 1 & 1), cell[2] + std::uint32_t(d >> 2 & 1)};
}
std::size_t axis_of_edge(std::size_t e) { return e / 4; }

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

// The surface cells and what the later stages need of them: their vertices
// (with normals, in leaf order) and the sign-changing edges.
struct SurfaceCells {
  std::vector<Key> leaves;  // sorted
  std::vector<std::size_t> first_vertex;  // per leaf, and one past the last
  std::vector<std::int64_t> vertex_of;    // per leaf and cell edge: a vertex or -1
  std::vector<Vec> vertices, normals;
  std::vector<Key> edges;     // Crossings::edges
  std::vector<char> low_in;   // Crossings::low_in
  MeshStats st;  // cells evaluated and culled
};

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

// Below the block level the octree is walked depth first per block, the
// Field specialized to each cell while the cell spans at least
// 2^specialize_levels leaf cells per axis (a specialization costs about a
// box of the whole tape; smaller cells are left to their parent's), carried
// down. A cell spanning 2^group_levels leaf cells or fewer is a group: the
// rest of its levels in batches, then its corners and crossings, all with
// its Field. Live Fields: one per level of the walk per thread.
class BlockWalk {
 public:
  BlockWalk(const Grid& g, const MeshOptions& o) : g_(g), o_(o) {}

  // Block `cell` of level l (evaluated, not culled): its groups, appended.
  void block(render::Field& parent, const Ix& cell, int l, std::vector<SurfaceCells>& out, MeshStats& st) const {
    const int below = o_.depth - l;  // levels under the cell
    std::unique_ptr<render::Field> own;
    render::Field* f = &parent;
    if (o_.specialize && below >= o_.specialize_levels) {
      own = parent.specialize(cell_region(g_, cell, 1u << below));
      f = own.get();
    }
    Workers one(*f, 1);
    std::vector<Ix> children;
    if (below > 0) push_children(cell, children);
    if (below <= o_.group_levels) {
      std::vector<Ix> leaves = below > 0 ? cull_levels(one, g_, std::move(children), l + 1, o_.depth, o_.depth, st)
                                         : std::vector<Ix>{cell};
      if (!leaves.empty()) out.push_back(sample(*f, g_, std::move(leaves)));
      return;
    }
    for (const Ix& c : cull_levels(one, g_, std::move(children), l + 1, l + 1, o_.depth, st)) block(*f, c, l + 1, out, st);
  }

 private:
  const Grid& g_;
  const MeshOptions& o_;
};

// The groups as one sorted set, vertices in leaf order. An edge on a
// group's face is found by each group around it: kept once.
SurfaceCells merge(std::vector<SurfaceCells>& parts) {
  SurfaceCells all;
  struct Ref {
    Key key;
    std::uint32_t part, index;
    bool operator<(const Ref& o) const { return key < o.key; }
  };
  std::vector<Ref> refs;
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (std::size_t i = 0; i < parts[p].leaves.size(); ++i)
      refs.push_back({parts[p].leaves[i], std::uint32_t(p), std::uint32_t(i)});
  std::sort(refs.begin(), refs.end());
  all.vertex_of.reserve(refs.size() * 12);
  for (const Ref& r : refs) {
    const SurfaceCells& p = parts[r.part];
    const std::size_t b = p.first_vertex[r.index], e = p.first_vertex[r.index + 1];
    const auto shift = std::int64_t(all.vertices.size()) - std::int64_t(b);
    all.leaves.push_back(r.key);
    for (std::size_t k = 0; k < 12; ++k) {
      const std::int64_t v = p.vertex_of[r.index * 12 + k];
      all.vertex_of.push_back(v < 0 ? v : v + shift);
    }
    all.vertices.insert(all.vertices.end(), p.vertices.begin() + std::ptrdiff_t(b), p.vertices.begin() + std::ptrdiff_t(e));
    all.normals.insert(all.normals.end(), p.normals.begin() + std::ptrdiff_t(b), p.normals.begin() + std::ptrdiff_t(e));
  }
  for (auto& p : parts) {
    p.leaves = {};
    p.vertex_of = {};
    p.vertices = {};
    p.normals = {};
  }
  refs.clear();
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (std::size_t i = 0; i < parts[p].edges.size(); ++i) refs.push_back({parts[p].edges[i], std::uint32_t(p), std::uint32_t(i)});
  std::sort(refs.begin(), refs.end());
  for (std::size_t k = 0; k < refs.size(); ++k) {
    if (k > 0 && refs[k].key == refs[k - 1].key) continue;
    all.edges.push_back(refs[k].key);
    all.low_in.push_back(parts[refs[k].part].low_in[refs[k].index]);
  }
  return all;
}

// Levels 0..block_level in whole-level batches over the threads, then the
// blocks (one per thread at a time).
SurfaceCells surface_cells(Workers& w, const Grid& g, const MeshOptions& o) {
  MeshStats top;
  const int block_level = std::clamp(o.block_level, 0, o.depth);
  const std::vector<Ix> blocks = cull_levels(w, g, {{0, 0, 0}}, 0, block_level, o.depth, top, &o);
  std::vector<std::vector<SurfaceCells>> per_block(blocks.size());
  std::vector<MeshStats> block_stats(blocks.size());
  const BlockWalk walk(g, o);
  w.each(blocks.size(), [&](render::Field& f, std::size_t i) {
    walk.block(f, blocks[i], block_level, per_block[i], block_stats[i]);
  });
  std::vector<SurfaceCells> parts;
  for (auto& b : per_block)
    for (auto& p : b) parts.push_back(std::move(p));
  per_block = {};
  SurfaceCells all = merge(parts);
  all.st = top;
  for (const MeshStats& b : block_stats) {
    all.st.cells_evaluated += b.cells_evaluated;
    all.st.cells_culled += b.cells_culled;
  }
  if (block_level < o.depth && o.progress) o.progress(o.depth, o.depth, all.st.cells_evaluated);
  return all;
}

}  // namespace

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
  if (options.progress) options.progress(options.depth + 1, options.depth, st.cells_evaluated);
  if (options.progress) options.progress(options.depth + 2, options.depth, st.cells_evaluated);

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
