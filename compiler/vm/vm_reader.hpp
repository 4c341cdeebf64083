#pragma once
// Reads a .vm file (the SSA text format fidget and libfive models are
// exchanged in, docs/vm.md) into an ir::Module with one scene `main` over
// [-1, 1]^3. Errors are located diagnostics; the module is absent if any.
#include <optional>

#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/source.hpp"
#include "compiler/ir/ir.hpp"

namespace csg::vm {

std::optional<ir::Module> read_vm(const fe::SourceManager& sources, fe::FileId file, fe::DiagEngine& diags);

}  // namespace csg::vm
