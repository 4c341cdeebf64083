#include "runtime/mesh/mesh_io.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "runtime/image/atomic_file.hpp"

namespace csg::mesh {
namespace {

bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return s.size() > n && s.compare(s.size() - n, n, suffix) == 0;
}

void put_f32(std::ofstream& out, double v) {
  const float f = static_cast<float>(v);
  unsigned char b[4];
  std::memcpy(b, &f, 4);  // little-endian hosts only (x86-64, aarch64)
  out.write(reinterpret_cast<const char*>(b), 4);
}

void put_u32(std::ofstream& out, std::uint32_t v) {
  const unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                              static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 24)};
  out.write(reinterpret_cast<const char*>(b), 4);
}

std::array<double, 3> face_normal(const Mesh& m, const std::array<std::uint32_t, 3>& t) {
  const auto &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0)
    for (double& x : n) x /= len;
  return n;
}

void write_stl(std::ofstream& out, const Mesh& m) {
  char header[80] = {};
  std::snprintf(header, sizeof header, "csgc mesh");
  out.write(header, sizeof header);
  put_u32(out, static_cast<std::uint32_t>(m.triangles.size()));
  for (const auto& t : m.triangles) {
    for (double c : face_normal(m, t)) put_f32(out, c);
    for (std::uint32_t v : t)
      for (double c : m.vertices[v]) put_f32(out, c);
    out.write("\0\0", 2);
  }
}

void write_obj(std::ofstream& out, const Mesh& m) {
  char line[160];
  out << "# csgc mesh\n";
  for (const auto& v : m.vertices) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", v[0], v[1], v[2]);
    out << line;
  }
  for (const auto& n : m.normals) {
    std::snprintf(line, sizeof line, "vn %.6g %.6g %.6g\n", n[0], n[1], n[2]);
    out << line;
  }
  for (const auto& t : m.triangles)
    out << "f " << t[0] + 1 << "//" << t[0] + 1 << ' ' << t[1] + 1 << "//" << t[1] + 1 << ' ' << t[2] + 1 << "//"
        << t[2] + 1 << '\n';
}

void write_ply(std::ofstream& out, const Mesh& m) {
  out << "ply\nformat ascii 1.0\ncomment csgc mesh\n"
      << "element vertex " << m.vertices.size() << "\n"
      << "property float x\nproperty float y\nproperty float z\n"
      << "property float nx\nproperty float ny\nproperty float nz\n"
      << "element face " << m.triangles.size() << "\n"
      << "property list uchar int vertex_indices\nproperty int material\nend_header\n";
  char line[200];
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto &v = m.vertices[i], &n = m.normals[i];
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g %.6g %.6g %.6g\n", v[0], v[1], v[2], n[0], n[1], n[2]);
    out << line;
  }
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const auto& t = m.triangles[i];
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << m.materials[i] << '\n';
  }
}

}  // namespace

std::optional<MeshFormat> format_of(const std::string& path) {
  if (ends_with(path, ".stl")) return MeshFormat::Stl;
  if (ends_with(path, ".obj")) return MeshFormat::Obj;
  if (ends_with(path, ".ply")) return MeshFormat::Ply;
  return std::nullopt;
}

std::string write_mesh(const std::string& path, MeshFormat format, const Mesh& mesh) {
  return image::detail::write_atomically(path, [&](const std::string& temp) -> std::string {
    std::ofstream out(temp, std::ios::binary);
    if (!out) return "cannot open " + path + " for writing";
    switch (format) {
      case MeshFormat::Stl: write_stl(out, mesh); break;
      case MeshFormat::Obj: write_obj(out, mesh); break;
      case MeshFormat::Ply: write_ply(out, mesh); break;
    }
    out.close();
    if (!out) return "cannot write " + path;
    return "";
  });
}

}  // namespace csg::mesh
