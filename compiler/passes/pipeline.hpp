#pragma once
// The optimization pipeline: a plain, ordered list of passes (pipeline.cpp).
#include <iosfwd>

#include "compiler/ir/ir.hpp"

namespace csg::passes {

struct PipelineOptions {
  bool verify_each = true;                  // verify before and after every pass (InternalError)
  std::ostream* dump_after_each = nullptr;  // "# after NAME" + the module, after each pass
  // Leave each scene of instances' flattened union as lowered (its shapes
  // are optimized): for renderers that walk the instances and never
  // evaluate it (docs/language.md, "Placed instances").
  bool skip_scenes_of_instances = false;
};

void run_pipeline(ir::Module& m, const PipelineOptions& options);

}  // namespace csg::passes
