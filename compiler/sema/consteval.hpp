#pragma once
// Compile-time evaluation of num/vec/bool expressions, for what must be
// constant: param defaults and ranges, scene bounds, material fields and the
// level c of `c in F`. Inside a function, a value may depend on the
// function's parameters: that is Unknown here and checked again by lowering
// once the call is inlined.
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "compiler/sema/bindings.hpp"

namespace csg::sema {

struct ConstValue {
  fe::Type type = fe::Type::Error;  // Num, Bool, Vec2..Vec4
  double v[4] = {0, 0, 0, 0};
  bool b = false;
  int size() const;  // number components (1 for num)
};

enum class Constness : unsigned char { Known, Dynamic, Unknown };

struct ConstResult {
  Constness state = Constness::Unknown;
  ConstValue value;      // when Known
  fe::Span culprit;      // when Dynamic: the first thing that is not constant
  std::string why;       // when Dynamic: "depends on the point 'x'", ...
};

class ConstEvaluator {
 public:
  ConstEvaluator(const ProgramScopes& scopes, const BindingTable& bindings) : scopes_(scopes), bindings_(bindings) {}
  ConstResult eval(const fe::Expr& e);

 private:
  ConstResult eval_name(const fe::NameExpr& e);
  ConstResult eval_unary(const fe::UnaryExpr& e);
  ConstResult eval_binary(const fe::BinaryExpr& e);
  ConstResult eval_call(const fe::CallExpr& e);
  ConstResult eval_member(const fe::MemberExpr& e);
  ConstResult eval_if(const fe::IfExpr& e);
  ConstResult eval_let_value(const fe::LetDecl& let);

  const ProgramScopes& scopes_;
  const BindingTable& bindings_;
  std::unordered_map<const fe::LetDecl*, ConstResult> let_memo_;
  std::unordered_set<const fe::LetDecl*> in_progress_;
};

}  // namespace csg::sema
