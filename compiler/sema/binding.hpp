#pragma once
// Matching call arguments (positional, then named) to a callee's parameters,
// for user functions and built-ins alike. Sema reports the problems; lowering
// runs on checked programs and only uses the mapping.
#include <optional>
#include <string>
#include <vector>

#include "compiler/frontend/ast.hpp"
#include "compiler/frontend/diag.hpp"

namespace csg::sema {

struct FormalParam {
  std::string name;
  bool has_default = false;
  std::optional<fe::Span> decl_span;  // for notes (user functions)
};

struct BindingProblem {
  fe::DiagKind kind;
  fe::Span span;
  std::string message;
  std::vector<fe::Note> notes;
};

struct BoundArgs {
  // For each formal parameter, the index of its argument in the call, or -1.
  std::vector<int> arg_for_param;
  // For each argument, whether it was matched to a parameter.
  std::vector<bool> arg_used;
  std::vector<BindingProblem> problems;
};

BoundArgs bind_arguments(const std::vector<FormalParam>& params, const std::vector<fe::Arg>& args,
                         const std::string& callee_name, fe::Span call_span);

}  // namespace csg::sema
