#pragma once
// The AST -> IR evaluator behind lower_program (internal to csg_lower).
// Everything is inlined: a call evaluates the callee's body with its
// parameters bound; a shape is a closure sampled at points. Evaluation is
// memoized per (closure, point) and per (top-level let, point), so sharing in
// the source stays sharing in the work (the builder hash-conses the IR).
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <unordered_map>

#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/loader.hpp"
#include "compiler/lower/emitter.hpp"
#include "compiler/lower/values.hpp"
#include "compiler/sema/builtins.hpp"
#include "compiler/sema/scope.hpp"

namespace csg::lower {

struct Ctx {
  Scope scope;
  Point point;
};

class Lowerer {
 public:
  Lowerer(const fe::Program& program, fe::DiagEngine& diags);
  std::optional<ir::Module> run();

 private:
  // ---- module level (lower.cpp) ----
  void lower_scene(const fe::SceneItem& scene, std::size_t module);
  std::int64_t param_index(sema::TopLevelRef ref);
  // Evaluates a top-level constant (param parts, bounds) in a scratch function.
  std::optional<std::array<double, 4>> constant_value(const fe::Expr& e, std::size_t module, int size,
                                                      const std::string& what);
  Value material_value(const fe::CallExpr& call, const Ctx& ctx);
  ir::Function lower_function(const fe::SceneItem& scene, std::size_t module);

  // ---- expressions (eval_expr.cpp) ----
  Value eval(const fe::Expr& e, const Ctx& ctx);
  // `e` converted to `want` (num <-> shape; a num becomes a closure over e).
  Value eval_as(const fe::Expr& e, const Ctx& ctx, fe::Type want);
  ValueId eval_num(const fe::Expr& e, const Ctx& ctx);        // num (a shape sampled here)
  Value eval_numeric(const fe::Expr& e, const Ctx& ctx);      // num or vector
  const ShapeNode* eval_shape(const fe::Expr& e, const Ctx& ctx);
  const CondNode* eval_cond(const fe::Expr& e, const Ctx& ctx);
  Value eval_name(const fe::NameExpr& e, const Ctx& ctx);
  Value eval_top_level(sema::TopLevelRef ref, const Ctx& ctx);
  Value eval_unary(const fe::UnaryExpr& e, const Ctx& ctx);
  Value eval_binary(const fe::BinaryExpr& e, const Ctx& ctx);
  Value eval_member(const fe::MemberExpr& e, const Ctx& ctx);
  Value eval_block(const fe::BlockExpr& e, const Ctx& ctx);
  Value select_value(ValueId cond, const fe::Expr& a, const fe::Expr& b, fe::Type type, const Ctx& ctx);
  Value componentwise(ir::Op op, const Value& a, const Value& b);
  Value map_components(ir::Op op, const Value& a);

  // ---- calls (calls.cpp) ----
  Value eval_call(const fe::CallExpr& e, const Ctx& ctx);
  Value call_function(const fe::CallExpr& e, sema::TopLevelRef fn_ref, const Ctx& ctx);
  enum class Divisor { BlendWidth, BlendScale, RAlpha };  // > 0; nonzero; not -1 (kRules' order)
  void check_divisor(const Value& v, const fe::Expr& here, Divisor need);
  Value sample_call(const fe::CallExpr& e, const Ctx& ctx);
  Value call_builtin(const fe::CallExpr& e, sema::Builtin id, const Ctx& ctx);
  Value vector_constructor(const fe::CallExpr& e, int n, const Ctx& ctx);

  // ---- placed instances (placement.cpp) ----
  Value place_shape(const fe::CallExpr& e, const Ctx& ctx);
  std::optional<double> placement_number(const fe::Expr& e, ValueId v, const std::string& what);
  Sample sample_placed(const ShapeNode& s, Point q);
  // When the scene's shape is a union of places: fn's instance list, and each
  // distinct placed shape (sampled at `world`, the identity) into Module::shapes.
  void collect_instances(const ShapeNode* root, const Point& world, ir::Function& fn);

  // ---- arrays, loops and folds (arrays.cpp) ----
  // Thrown after an error that leaves no value to go on with (unroll limit, bad index).
  struct Abort {};
  // At most this many loop iterations are unrolled in a whole program.
  static constexpr std::size_t kMaxUnrolled = 65536;
  [[noreturn]] void abort_with(fe::DiagKind kind, fe::Span span, const std::string& message);
  std::shared_ptr<const std::vector<Value>> eval_array(const fe::Expr& e, const Ctx& ctx);
  Value eval_array_lit(const fe::ArrayLitExpr& e, const Ctx& ctx);
  Value eval_index(const fe::IndexExpr& e, const Ctx& ctx);
  Value eval_comprehension(const fe::ComprehensionExpr& e, const Ctx& ctx);
  void unroll(const fe::ComprehensionExpr& e, std::size_t clause, const Ctx& ctx, std::vector<Value>& out);
  // An integer that is a compile-time constant once inlined, for an index or a range bound.
  std::int64_t constant_integer(const fe::Expr& e, const Ctx& ctx, fe::DiagKind kind, const std::string& what);
  Value call_array_builtin(const fe::CallExpr& e, sema::Builtin id, const Ctx& ctx);

  // ---- shapes (closures.cpp) ----
  const ShapeNode* new_shape(ShapeNode node);
  const ShapeNode* combine(ShapeNode::Kind kind, const ShapeNode* a, const ShapeNode* b);
  Sample sample(const ShapeNode* s, Point q);
  Sample sample_uncached(const ShapeNode* s, Point q);
  ValueId pick_material(ValueId take_a, ValueId ma, ValueId mb);
  std::optional<Colour> pick_colour(ValueId take_a, const std::optional<Colour>& a, const std::optional<Colour>& b);
  Sample pick_sample(ValueId field, ValueId take_a, const Sample& a, const Sample& b);
  // blend_paint: field with a's material where w < 1/2, else b's, and the
  // colour a + (b - a) w; weight() is evaluated only where they differ.
  Sample blend_samples(ValueId field, const Sample& a, const Sample& b, const std::function<ValueId()>& weight);
  // Material id's table colour and specular, as constants.
  Colour table_colour(std::size_t id);

  // ---- conditions (conditions.cpp) ----
  const CondNode* new_cond(CondNode node);
  ValueId cond_to_bool(const CondNode* c);
  struct CondField {
    ValueId h;
    std::optional<ValueId> material;  // from the `0 in F` atoms
    ValueId surface;                  // the signed field of the atom that holds (for normals)
    std::optional<Colour> colour = std::nullopt;  // with material, while colour is tracked
  };
  CondField cond_to_field(const CondNode* c, bool negated);
  // A side's colour for a pick: its atom's, or the default material's.
  std::optional<Colour> atom_colour(const CondField& f);

  Emitter& em() { return *state_->emitter; }

  // Per IR function being built: memo keys hold that function's ValueIds.
  struct FunctionState {
    std::unique_ptr<Emitter> emitter;
    std::map<std::tuple<const ShapeNode*, ValueId, ValueId, ValueId>, Sample> samples;
    std::map<std::tuple<const void*, ValueId, ValueId, ValueId>, Value> lets;
  };
  FunctionState* state_ = nullptr;

  const fe::Program& program_;
  fe::DiagEngine& diags_;
  sema::ProgramScopes top_;
  ir::Module module_;
  std::map<std::pair<std::size_t, std::size_t>, std::int64_t> param_indexes_;
  std::deque<ShapeNode> shapes_;  // stable addresses: nodes point at each other
  std::deque<CondNode> conds_;
  std::string material_name_hint_;  // the let being evaluated, to name its material
  bool failed_ = false;
  // Point colour (docs/language.md): a scene is lowered once as before; when
  // a material there has a colour that depends on the point, once more with
  // every sample carrying its colour, so constant scenes keep their IR.
  bool track_colour_ = false;
  bool saw_point_colour_ = false;
  std::size_t unrolled_ = 0;  // loop iterations unrolled so far
};

}  // namespace csg::lower
