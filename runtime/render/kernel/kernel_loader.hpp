#pragma once
// Loading compiled kernels (csg/kernel.h): open a shared object, find its
// descriptor, check the ABI, and hand out the descriptor with what keeps it
// alive. Apps and csgc use the same loader (docs/kernel-abi.md).
#include <memory>
#include <stdexcept>
#include <string>

#include "csg/kernel.h"

namespace csg::render {

// A kernel that cannot be used: missing file or symbol, another ABI version,
// a descriptor too small. The message says which and what to do.
class KernelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A checked descriptor and, for a loaded .so, the library handle that keeps
// its code mapped (closed when the last copy goes). Cheap to share.
class Kernel {
 public:
  // dlopen(path, RTLD_LOCAL | RTLD_NOW) and the descriptor returned by
  // `symbol` (default CSG_KERNEL_ENTRY_SYMBOL; or a `csg_kernel_<prefix>`).
  static std::shared_ptr<const Kernel> load(const std::string& path, const std::string& symbol = "");
  // A kernel linked into the program (no dlopen): the same checks.
  // `name` only labels messages.
  static std::shared_ptr<const Kernel> wrap(const csg_kernel* descriptor, const std::string& name = "kernel");

  const csg_kernel& descriptor() const { return *desc_; }
  const std::string& name() const { return name_; }

  ~Kernel();
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;

 private:
  Kernel(void* handle, const csg_kernel* desc, std::string name) : handle_(handle), desc_(desc), name_(std::move(name)) {}
  void* handle_;  // null for a static kernel
  const csg_kernel* desc_;
  std::string name_;
};

// Why `d` cannot be read by this loader ("" if it can): a null descriptor,
// another abi_version, a struct_size below ours, a missing entry point.
std::string kernel_problem(const csg_kernel* d, const std::string& name);

}  // namespace csg::render
