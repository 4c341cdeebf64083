#pragma once
// Meshes from a Field: an interval-culled octree over a region, then dual
// contouring on the leaf cells that may hold the surface (docs/mesh.md).
// Uses only the Field interface (boxes, points, gradients, materials).
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "runtime/render/core/field.hpp"

namespace csg::mesh {

// The deepest octree: 2^12 cells per axis (cell and corner keys fit 64 bits).
inline constexpr int kMaxDepth = 12;

struct Mesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<double, 3>> normals;  // unit, per vertex (zero where the gradient is not finite)
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<int> materials;  // per triangle: an index into the scene's materials (0 where out of range)
};

struct MeshOptions {
  int depth = 6;         // 2^depth leaf cells per axis, 1..kMaxDepth
  unsigned threads = 1;  // Fields cloned per thread
  int material_count = 1;
  // Below block_level the octree is walked depth first per block (a thread
  // per block), the Field specialized to each cell spanning at least
  // 2^specialize_levels leaf cells per axis; cells spanning 2^group_levels
  // or fewer sample their corners, crossings, vertices and normals with
  // their own Field. The
  // mesh does not depend on these (docs/mesh.md, "Specialization").
  bool specialize = true;
  int block_level = 3;
  int specialize_levels = 2;
  int group_levels = 3;
  // Called after each octree level down to block_level (level, depth, cells
  // so far), at level depth once every block is walked, and once per later
  // stage (level = depth + 1..2): for a progress line; may be empty.
  std::function<void(int level, int depth, long long cells)> progress;
};

struct MeshStats {
  long long cells_evaluated = 0;  // octree cells whose enclosure was computed
  long long cells_culled = 0;     // of those, proven empty or full
  long long leaf_cells = 0;       // leaves that may hold the surface
  long long open_edges = 0;       // sign changes without four leaf cells (0 unless a point value contradicts its box)
};

// The surface f = 0 of `field` inside `region` (which must have positive
// size on every axis). Grid corners on the region's boundary count as
// outside, so a surface the region clips is closed by a cap one cell inside.
Mesh mesh_field(render::Field& field, const render::Region& region, const MeshOptions& options,
                MeshStats* stats = nullptr);

}  // namespace csg::mesh
