#include "compiler/kernel_build/scene_kernel.hpp"

#include "compiler/backend/cpp/cpp_backend.hpp"

namespace csg::kbuild {

namespace {
constexpr const char* kHeaderName = "kernel.hpp";

backend::cpp::CppOptions options(const std::string& prefix) {
  backend::cpp::CppOptions o;
  o.prefix = prefix;
  return o;
}
}  // namespace

KernelSource scene_source(const ir::Module& m, const ir::Function& scene, const std::string& prefix) {
  backend::cpp::CppSources s = backend::cpp::emit_cpp(m, scene, options(prefix), kHeaderName);
  return {kHeaderName, std::move(s.header), std::move(s.source)};
}

std::string scene_symbol(const ir::Function& scene, const std::string& prefix) {
  return backend::cpp::kernel_symbol(scene, options(prefix));
}

CachedKernel build_scene(const ir::Module& m, const ir::Function& scene, const std::string& prefix, OutputKind kind) {
  const KernelSource src = scene_source(m, scene, prefix);
  Toolchain tc = find_toolchain();
  if (kind == OutputKind::Archive) tc.ar = find_ar();
  return build_cached(src, kind, tc, default_cache_dir());
}

}  // namespace csg::kbuild
