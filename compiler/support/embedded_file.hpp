#pragma once
// A file embedded at build time by csg_embed_files (cmake/CsgEmbed.cmake):
// the stdlib modules and the GLSL prelude travel inside the binaries.
#include <cstddef>
#include <string_view>

namespace csg {

struct EmbeddedFile {
  const char* name;  // relative to the BASE folder given to csg_embed_files
  const unsigned char* data;
  std::size_t size;

  std::string_view text() const { return {reinterpret_cast<const char*>(data), size}; }
};

}  // namespace csg
