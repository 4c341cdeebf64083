#pragma once
// Structural checks of the IR. An empty list means the function/module is
// well formed. The pipeline turns a problem into an InternalError (a compiler
// bug); the .csgir parser reports the same problems as user errors.
#include <optional>
#include <string>
#include <vector>

#include "compiler/ir/ir.hpp"

namespace csg::ir {

struct Problem {
  std::string scene;             // empty for module-level problems
  std::optional<ValueId> instr;  // the offending instruction, if any
  std::string message;
};

// m supplies the param and material counts; fn need not be one of m.scenes.
std::vector<Problem> verify_function(const Module& m, const Function& fn);
std::vector<Problem> verify_module(const Module& m);
std::string format_problem(const Problem& p);  // "scene main: %3: message"
// Throws InternalError listing every problem; `context` names the caller (a pass).
void verify_or_throw(const Module& m, const std::string& context);

}  // namespace csg::ir
