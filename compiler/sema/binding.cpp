#include "compiler/sema/binding.hpp"

#include "compiler/sema/suggest.hpp"

namespace csg::sema {

BoundArgs bind_arguments(const std::vector<FormalParam>& params, const std::vector<fe::Arg>& args,
                         const std::string& callee_name, fe::Span call_span) {
  BoundArgs out;
  out.arg_for_param.assign(params.size(), -1);
  out.arg_used.assign(args.size(), false);
  bool seen_named = false;
  std::size_t next_positional = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const fe::Arg& arg = args[i];
    const int index = static_cast<int>(i);
    if (!arg.name) {
      if (seen_named) {
        out.problems.push_back({fe::DiagKind::PositionalAfterNamed, arg.value->span,
                                "positional argument after a named argument in call to '" + callee_name + "'",
                                {}});
        continue;
      }
      if (next_positional >= params.size()) {
        out.problems.push_back({fe::DiagKind::ArityMismatch, arg.value->span,
                                "too many arguments to '" + callee_name + "': it takes " +
                                    std::to_string(params.size()) + ", got " + std::to_string(args.size()),
                                {}});
        break;
      }
      out.arg_for_param[next_positional++] = index;
      out.arg_used[i] = true;
      continue;
    }
    seen_named = true;
    std::size_t p = 0;
    while (p < params.size() && params[p].name != *arg.name) ++p;
    if (p == params.size()) {
      std::vector<std::string> names;
      for (const FormalParam& f : params) names.push_back(f.name);
      out.problems.push_back({fe::DiagKind::UnknownArgument, arg.name_span,
                              "'" + callee_name + "' has no parameter named '" + *arg.name + "'" +
                                  did_you_mean(*arg.name, names),
                              {}});
      continue;
    }
    if (out.arg_for_param[p] >= 0) {
      const fe::Arg& first = args[static_cast<std::size_t>(out.arg_for_param[p])];
      fe::Span first_span = first.name ? first.name_span : first.value->span;
      out.problems.push_back({fe::DiagKind::DuplicateArgument, arg.name_span,
                              "argument '" + *arg.name + "' given twice in call to '" + callee_name + "'",
                              {{first_span, "first given here"}}});
      continue;
    }
    out.arg_for_param[p] = index;
    out.arg_used[i] = true;
  }
  // A misnamed or misplaced argument is most likely the missing one: one error.
  if (!out.problems.empty()) return out;
  for (std::size_t p = 0; p < params.size(); ++p) {
    if (out.arg_for_param[p] >= 0 || params[p].has_default) continue;
    BindingProblem problem{fe::DiagKind::MissingArgument, call_span,
                           "missing argument '" + params[p].name + "' in call to '" + callee_name + "'",
                           {}};
    if (params[p].decl_span) problem.notes.push_back({*params[p].decl_span, "parameter declared here"});
    out.problems.push_back(std::move(problem));
  }
  return out;
}

}  // namespace csg::sema
