#pragma once
// The typechecker behind check_program (internal to csg_sema). Top-level lets
// and functions are checked on first use (their types are needed at the use,
// in any order), which also finds recursion: a use of an item whose check is
// still in progress closes a cycle.
#include <string>
#include <vector>

#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/loader.hpp"
#include "compiler/sema/bindings.hpp"
#include "compiler/sema/consteval.hpp"
#include "compiler/sema/local_scopes.hpp"
#include "compiler/sema/scope.hpp"

namespace csg::sema {

class Checker {
 public:
  Checker(fe::Program& program, fe::DiagEngine& diags);
  bool run();

 private:
  // ---- items (sema.cpp) ----
  enum class ItemState : unsigned char { Unchecked, InProgress, Done };
  struct ItemInfo {
    ItemState state = ItemState::Unchecked;
    fe::Type type = fe::Type::Error;  // let: its type; fn: its return type
  };
  void check_redefinitions(std::size_t module);
  void check_item(TopLevelRef ref);
  // The type of a let / the return type of a fn, checking it first if needed.
  fe::Type item_type(TopLevelRef ref, fe::Span use);
  void report_recursion(TopLevelRef ref, fe::Span use);
  void check_param_item(fe::ParamItem& param);
  fe::Type check_let_item(fe::LetDecl& let);  // the let's type
  fe::Type check_fn_item(fe::FnItem& fn);     // the return type
  void check_scene_item(fe::SceneItem& scene);
  void check_defined_name(const std::string& name, fe::Span span);
  // Const-evaluates `e`; reports not-constant when it depends on the point or a param.
  ConstResult require_constant(const fe::Expr& e, const std::string& what);

  // ---- names and local scopes (check_expr.cpp) ----
  void push_scope() { locals_.push(); }
  void pop_scope() { locals_.pop(); }
  void declare_local(Local local);
  const Local* find_local(const std::string& name) const;
  // Resolves and records a name; reports unknown/ambiguous names (nullptr then).
  const NameBinding* resolve(const fe::NameExpr& e);
  std::vector<std::string> visible_names() const;
  // " (the stdlib defines it: add 'import primitives;')", a HyperFun spelling's csgc name, or did-you-mean.
  std::string unknown_name_hint(const std::string& name) const;
  fe::Type binding_value_type(const NameBinding& b, const fe::NameExpr& e);

  // ---- expressions (check_expr.cpp) ----
  fe::Type check(fe::Expr& e);
  fe::Type check_name(fe::NameExpr& e);
  fe::Type check_unary(fe::UnaryExpr& e);
  fe::Type check_binary(fe::BinaryExpr& e);
  fe::Type check_member(fe::MemberExpr& e);
  fe::Type check_if(fe::IfExpr& e);
  fe::Type check_block(fe::BlockExpr& e);
  fe::Type check_shape_lit(fe::ShapeLitExpr& e);
  void check_block_let(fe::LetDecl& let);

  // ---- arrays (check_array.cpp) ----
  fe::Type array_element(const fe::Expr& e, const std::string& context);
  fe::Type check_array_lit(fe::ArrayLitExpr& e);
  fe::Type check_index(fe::IndexExpr& e);
  fe::Type check_comprehension(fe::ComprehensionExpr& e);
  fe::Type check_array_builtin(fe::CallExpr& e, Builtin id);

  // ---- calls (check_call.cpp) ----
  fe::Type check_call(fe::CallExpr& e);
  fe::Type check_fn_call(fe::CallExpr& e, TopLevelRef fn_ref, const fe::NameExpr& callee);
  fe::Type check_builtin_call(fe::CallExpr& e, Builtin id);
  fe::Type check_builtin_types(fe::CallExpr& e, Builtin id, const std::vector<const fe::Expr*>& slot);
  fe::Type check_place(const std::vector<const fe::Expr*>& slot);
  fe::Type check_vector_constructor(fe::CallExpr& e, Builtin id);
  fe::Type check_sampling(fe::CallExpr& e);
  void check_args_only(fe::CallExpr& e);

  // ---- coercions (check_types.cpp) ----
  // Whether a value of type `found` may be used where `expected` is needed
  // (num <-> shape convert; Error is compatible with everything).
  static bool compatible(fe::Type found, fe::Type expected);
  // Reports (type-mismatch, or invalid-condition for a bool) when not compatible.
  bool expect(const fe::Expr& e, fe::Type expected, const std::string& context,
              fe::DiagKind kind = fe::DiagKind::TypeMismatch);
  // num or vecN (a shape counts as num); Error after reporting otherwise.
  fe::Type expect_numeric(const fe::Expr& e, const std::string& context);
  // The componentwise result of two numeric operands (num broadcasts).
  fe::Type broadcast(const fe::Expr& lhs, const fe::Expr& rhs, const std::string& context);
  // The common type of two branches (num and shape unify to shape).
  fe::Type unify(const fe::Expr& first, const fe::Expr& second, const std::string& context);

  fe::Program& program_;
  fe::DiagEngine& diags_;
  ProgramScopes top_;
  BindingTable bindings_;
  ConstEvaluator consteval_;
  std::vector<std::vector<ItemInfo>> items_;
  std::size_t module_ = 0;
  LocalScopes locals_;  // block, parameter and loop scopes
  // Items being checked, outermost first, with the use that led into each.
  std::vector<std::pair<TopLevelRef, fe::Span>> active_;
};

}  // namespace csg::sema
