#pragma once
// Lowering: inlines functions, shapes (closures sampled at remapped points),
// vectors (scalarized) and materials into one ir::Function per scene.
// Runs after check_program succeeded; the few errors only visible here
// (e.g. a param range that is not constant) go to diags.
#include <optional>

#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/loader.hpp"
#include "compiler/ir/ir.hpp"

namespace csg::lower {

std::optional<ir::Module> lower_program(const fe::Program& program, fe::DiagEngine& diags);

}  // namespace csg::lower
