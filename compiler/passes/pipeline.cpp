#include "compiler/passes/pipeline.hpp"

#include <ostream>
#include <string>

#include "compiler/ir/printer.hpp"
#include "compiler/ir/verifier.hpp"
#include "compiler/passes/passes.hpp"

namespace csg::passes {
namespace {

using PassFn = bool (*)(ir::Function&);

struct Runner {
  ir::Module& m;
  const PipelineOptions& opt;

  bool run(const char* name, PassFn pass) {
    bool changed = false;
    for (ir::Function& fn : m.scenes)
      if (!(opt.skip_scenes_of_instances && !fn.instances.empty())) changed |= pass(fn);
    for (ir::Function& fn : m.shapes) changed |= pass(fn);
    if (opt.verify_each) ir::verify_or_throw(m, std::string("after pass ") + name);
    if (opt.dump_after_each) {
      *opt.dump_after_each << "# after " << name << '\n';
      ir::print_module(*opt.dump_after_each, m);
    }
    return changed;
  }
};

// Rounds of the folding/rewriting/sharing loop; each round that changes
// something shrinks or canonicalizes the DAG, so a few suffice in practice.
constexpr int kMaxRounds = 8;

}  // namespace

void run_pipeline(ir::Module& m, const PipelineOptions& options) {
  if (options.verify_each) ir::verify_or_throw(m, "before the pipeline");
  Runner r{m, options};
  r.run("dce", dce);
  for (int round = 0; round < kMaxRounds; ++round) {
    bool changed = r.run("const_fold", const_fold);
    changed |= r.run("simplify", simplify);
    changed |= r.run("cse", cse);
    if (!changed) break;
  }
  r.run("dce", dce);
}

}  // namespace csg::passes
