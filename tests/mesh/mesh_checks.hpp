#pragma once
// What the mesh tests check on a mesh: scenes meshed over their bounds with
// the interpreter's Field (also kept for checks), closed manifold output.
#include <memory>
#include <string>

#include "compiler/ir/ir.hpp"
#include "runtime/mesh/mesh.hpp"

namespace csg::mesh::test {

struct Meshed {
  Mesh mesh;
  MeshStats stats;
  render::Region region;
  double cell[3];
  std::unique_ptr<render::Field> checker;  // the interpreter, for checks
};

// Scene `fn` of `module` over its bounds at `depth`, two threads.
Meshed mesh_scene(const ir::Module& module, const ir::Function& fn, int depth);
// Scene main of the text or of the file (relative to the repository root).
Meshed mesh_text(const std::string& text, int depth);
Meshed mesh_file(const std::string& path, int depth);

// Every directed edge once and its reverse once (each edge used by exactly
// two triangles, oriented consistently), no triangle with two equal vertices
// or of zero area (under 1e-9 of a cell face), no open edges, not empty.
void expect_closed_manifold(const Meshed& m);

}  // namespace csg::mesh::test
