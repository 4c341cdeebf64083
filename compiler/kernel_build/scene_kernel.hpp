#pragma once
// One scene -> generated C++ (backend/cpp) -> a built kernel in the cache:
// what `csgc build` and `csgc eval --backend kernel` share.
#include <string>

#include "compiler/ir/ir.hpp"
#include "compiler/kernel_build/kernel_cache.hpp"

namespace csg::kbuild {

// The generated header and source of `scene` (prefix "": the scene name).
KernelSource scene_source(const ir::Module& m, const ir::Function& scene, const std::string& prefix);
// The symbol returning its descriptor, csg_kernel_<prefix>.
std::string scene_symbol(const ir::Function& scene, const std::string& prefix);

// Builds `scene` as `kind` through the cache ($XDG_CACHE_HOME/csgc, else
// ~/.cache/csgc) with $CXX (else c++). BuildError for a setup problem,
// InternalError when the compiler fails.
CachedKernel build_scene(const ir::Module& m, const ir::Function& scene, const std::string& prefix, OutputKind kind);

}  // namespace csg::kbuild
