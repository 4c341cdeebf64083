#pragma once
// What the mesher's stages share (runtime/mesh only): cell and corner keys,
// the leaf grid, a Field per thread, and the surface cells that the block
// walk (block_walk.cpp) gathers from its groups (group_sample.cpp).
#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "runtime/mesh/mesh.hpp"

namespace csg::mesh::detail {

using Key = std::uint64_t;
using Vec = std::array<double, 3>;
using Ix = std::array<std::uint32_t, 3>;

inline Key key_of(std::uint32_t i, std::uint32_t j, std::uint32_t k) {
  return Key(i) | Key(j) << 16 | Key(k) << 32;
}
inline Ix ix_of(Key key) {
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

inline bool inside(double v) { return v < 0; }  // NaN: outside


// A cell of the level whose cells span `span` leaf cells per axis.
inline render::Region cell_region(const Grid& g, const Ix& c, std::uint32_t span) {
  render::Region r{};
  for (std::size_t a = 0; a < 3; ++a) {
    r.lo[a] = g.coord(a, c[a] * span);
    r.hi[a] = g.coord(a, (c[a] + 1) * span);
  }
  return r;
}

inline void push_children(const Ix& c, std::vector<Ix>& out) {
  for (std::uint32_t d = 0; d < 8; ++d)
    out.push_back({2 * c[0] + (d & 1), 2 * c[1] + (d >> 1 & 1), 2 * c[2] + (d >> 2 & 1)});
}

inline std::ptrdiff_t find(const std::vector<Key>& sorted, Key k) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), k);
  return it != sorted.end() && *it == k ? it - sorted.begin() : -1;
}

inline Vec corner_point(const Grid& g, const Ix& c) { return {g.coord(0, c[0]), g.coord(1, c[1]), g.coord(2, c[2])}; }

inline constexpr const std::size_t kCellEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

inline Ix corner_of(const Ix& cell, std::size_t d) {
  return {cell[0] + std::uint32_t(d & 1), cell[1] + std::uint32_t(d >> 1 & 1), cell[2] + std::uint32_t(d >> 2 & 1)};
}
inline std::size_t axis_of_edge(std::size_t e) { return e / 4; }


// The surface cells and what the later stages need of them: their vertices
// (with normals, in leaf order) and the sign-changing edges.
struct SurfaceCells {
  std::vector<Key> leaves;  // sorted
  std::vector<std::size_t> first_vertex;  // per leaf, and one past the last
  std::vector<std::int64_t> vertex_of;    // per leaf and cell edge: a vertex or -1
  std::vector<Vec> vertices, normals;
  std::vector<Key> edges;    // sign-changing edges: corner key * 3 + axis, sorted
  std::vector<char> low_in;  // per edge: its lower corner is the inside one
  MeshStats st;  // cells evaluated and culled
};

// One group's leaves: corners, crossings, vertices and normals, with its Field.
SurfaceCells sample(render::Field& field, const Grid& g, const std::vector<Ix>& cells);

// Levels 0..block_level in whole-level batches over the threads, then the
// blocks, each walked by one thread (docs/mesh.md, "Specialization"): the
// leaves, their vertices and the sign-changing edges.
SurfaceCells surface_cells(Workers& w, const Grid& g, const MeshOptions& o);

}  // namespace csg::mesh::detail
