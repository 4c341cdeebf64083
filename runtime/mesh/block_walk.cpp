// The culling octree: whole-level batches down to the block level, then a
// depth-first walk per block with the Field specialized per cell, and the
// groups merged (docs/mesh.md, "Method" 1 and "Specialization").
#include <algorithm>
#include <span>

#include "runtime/mesh/mesh_cells.hpp"

namespace csg::mesh::detail {
namespace {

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
    if (below <= std::max(0, o_.group_levels)) {  // a leaf is always a group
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

}  // namespace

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

}  // namespace csg::mesh::detail
