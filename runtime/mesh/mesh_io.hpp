#pragma once
// Mesh files: binary STL, OBJ (with vertex normals) and ASCII PLY (vertex
// normals, a material id per face), chosen by the path's suffix; written
// atomically (a temp file renamed into place).
#include <optional>
#include <string>

#include "runtime/mesh/mesh.hpp"

namespace csg::mesh {

enum class MeshFormat { Stl, Obj, Ply };

// ".stl", ".obj" or ".ply" (lower case), else nullopt.
std::optional<MeshFormat> format_of(const std::string& path);

// "" on success, else why the file could not be written.
std::string write_mesh(const std::string& path, MeshFormat format, const Mesh& mesh);

}  // namespace csg::mesh
