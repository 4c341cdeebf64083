#pragma once
// The C++ backend: one scene of an IR module -> the source of a kernel that
// fills the C ABI descriptor of csg/kernel.h (docs/kernel-abi.md). The
// generated code includes only standard headers and runtime/include/csg, and
// only what the scene uses; everything but the exported descriptor function
// has internal linkage, so several kernels link into one program.
#include <string>

#include "compiler/ir/ir.hpp"

namespace csg::backend::cpp {

struct CppOptions {
  std::string prefix;  // empty: the scene name sanitized to [A-Za-z0-9_]
};

struct CppSources {
  std::string header;  // OUT.hpp: declares the descriptor function
  std::string source;  // OUT.cpp: the kernel
};

// header_file_name: what the .cpp #includes (the basename of OUT.hpp).
CppSources emit_cpp(const ir::Module& m, const ir::Function& scene, const CppOptions& o,
                    const std::string& header_file_name);

// "csg_kernel_<prefix>": the exported function returning the descriptor.
std::string kernel_symbol(const ir::Function& scene, const CppOptions& o);

}  // namespace csg::backend::cpp
