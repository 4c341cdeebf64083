#include "runtime/render/kernel/kernel_loader.hpp"

#include <dlfcn.h>

namespace csg::render {

std::string kernel_problem(const csg_kernel* d, const std::string& name) {
  if (!d) return "kernel " + name + " returned no descriptor";
  if (d->abi_version != CSG_KERNEL_ABI_VERSION)
    return "kernel " + name + " was built for ABI version " + std::to_string(d->abi_version) +
           "; this csgc reads version " + std::to_string(CSG_KERNEL_ABI_VERSION) + "; rebuild it with csgc build";
  // A larger struct is a later addition at the end within the same version; a smaller one lacks fields.
  if (d->struct_size < sizeof(csg_kernel))
    return "kernel " + name + " has a descriptor of " + std::to_string(d->struct_size) + " bytes, expected " +
           std::to_string(sizeof(csg_kernel)) + "; rebuild it with csgc build";
  const bool complete = d->point_d && d->point_f && d->points_d && d->points_f && d->box_d && d->box_f &&
                        d->box8_d && d->box8_f && d->segments8_d && d->segments8_f && d->gradients_d &&
                        d->gradients_f && d->surface_points_d && d->materials_d && d->check_inputs &&
                        (!d->is_condition || d->condition_box_d);
  if (!complete) return "kernel " + name + " lacks an entry point its descriptor must have";
  if (d->material_count < 1 || !d->materials) return "kernel " + name + " has no material table";
  if (d->param_count > 0 && !d->params) return "kernel " + name + " has no parameter table";
  return "";
}

std::shared_ptr<const Kernel> Kernel::load(const std::string& path, const std::string& symbol) {
  const std::string sym = symbol.empty() ? CSG_KERNEL_ENTRY_SYMBOL : symbol;
  // A path without '/' would make dlopen search the library path.
  const std::string open_path = path.find('/') == std::string::npos ? "./" + path : path;
  void* handle = dlopen(open_path.c_str(), RTLD_LOCAL | RTLD_NOW);
  if (!handle) {
    const char* why = dlerror();
    throw KernelError("cannot load kernel " + path + ": " + (why ? why : "dlopen failed"));
  }
  dlerror();
  void* entry = dlsym(handle, sym.c_str());
  if (!entry) {
    dlclose(handle);
    throw KernelError("kernel " + path + " has no symbol " + sym + " (not a csgc kernel, or another --prefix)");
  }
  // POSIX guarantees object and function pointers convert through dlsym's void*.
  auto fn = reinterpret_cast<csg_kernel_entry_fn>(entry);
  const csg_kernel* d = fn();
  if (std::string why = kernel_problem(d, path); !why.empty()) {
    dlclose(handle);
    throw KernelError(why);
  }
  return std::shared_ptr<const Kernel>(new Kernel(handle, d, path));
}

std::shared_ptr<const Kernel> Kernel::wrap(const csg_kernel* descriptor, const std::string& name) {
  if (std::string why = kernel_problem(descriptor, name); !why.empty()) throw KernelError(why);
  return std::shared_ptr<const Kernel>(new Kernel(nullptr, descriptor, name));
}

Kernel::~Kernel() {
  if (handle_) dlclose(handle_);
}

}  // namespace csg::render
