#pragma once
// What lowering computes for an expression. Numbers, vectors, booleans and
// materials are IR values at the current point; a shape is a closure that can
// be sampled at any point; a condition is kept as a tree until its use says
// whether it is a boolean (if/select) or a level-set field (a scene).
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "compiler/frontend/ast.hpp"
#include "compiler/ir/ir.hpp"
#include "runtime/render/core/scene.hpp"

namespace csg::lower {

using ir::ValueId;

struct Point {
  ValueId x = 0, y = 0, z = 0;
};

struct ShapeNode;
struct CondNode;
struct Value;
struct EnvFrame;

// Local bindings, persistent: binding returns a new Env and leaves this one as
// it was, so a closure keeps what was visible where it was made. Bindings made
// one after another (a block's lets, a call's parameters, the blocks nested in
// them) share a frame indexed by name, so a lookup costs O(1) per frame, not
// one string compare per binding (quadratic in the HyperFun reader's blocks
// of thousands of lets). An Env sees its frame's first `visible_` bindings,
// then the Env that frame was opened over; the innermost binding wins.
class Env {
 public:
  Env() = default;  // no bindings
  Env bind(const std::string& name, Value value) const;
  const Value* find(const std::string& name) const;

 private:
  Env(std::shared_ptr<EnvFrame> frame, std::size_t visible) : frame_(std::move(frame)), visible_(visible) {}
  std::shared_ptr<EnvFrame> frame_;  // null: no bindings
  std::size_t visible_ = 0;
};

// Where names are looked up: local bindings, then a module's top level.
struct Scope {
  Env locals;
  std::size_t module = 0;
};

// A colour at the point: r, g, b and specular (docs/language.md, "Point
// colour"). Lowering tracks one only in scenes that have a point colour.
using Colour = std::array<ValueId, 4>;

struct Value {
  enum class Kind : unsigned char { Num, Vec, Bool, Material, Shape, Array };
  Kind kind = Kind::Num;
  std::array<ValueId, 4> c{};  // Num: c[0]; Vec: c[0..n); Material: c[0], the id as a number
  int n = 1;
  const CondNode* cond = nullptr;    // Bool
  const ShapeNode* shape = nullptr;  // Shape
  std::shared_ptr<const std::vector<Value>> items;  // Array: its elements (num, vec or shape values)
  std::optional<Colour> colour;  // Material, while colour is tracked: its colour here
  // Num: the argument a caller wrote for it, kept while functions pass it on
  // by name, so a check deep in the stdlib points at the user's argument.
  const fe::Expr* written = nullptr;

  static Value number(ValueId v);
  static Value vector(const ValueId* comps, int n);
  static Value condition(const CondNode* c);
  static Value material(ValueId id, std::optional<Colour> colour);
  static Value of_shape(const ShapeNode* s);
  static Value array(std::vector<Value> items);
};

// A field value and the material id there (and its colour, while tracked).
struct Sample {
  ValueId field = 0;
  ValueId material = 0;
  std::optional<Colour> colour;
};

struct ShapeNode {
  enum class Kind : unsigned char {
    Expr,        // an expression re-evaluated at each point it is sampled at
    Fixed,       // already sampled (s(q)): the same everywhere
    Union, Intersect, Difference, Complement,
    Paint,       // a's field, one material
    Select,      // a where cond holds, else b (cond fixed where it was evaluated)
    Place,       // a placed instance of a (placement)
  };
  Kind kind = Kind::Expr;
  const fe::Expr* expr = nullptr;  // Expr; Place: the shape argument of place(...), for warnings
  Scope scope;                     // Expr
  Sample fixed;                    // Fixed
  const ShapeNode* a = nullptr;
  const ShapeNode* b = nullptr;
  ValueId material = 0;  // Paint: the id, evaluated where paint(...) was
  const fe::Expr* material_expr = nullptr;  // Paint: re-evaluated where sampled, for a tracked colour
  ValueId cond = 0;      // Select: a boolean IR value
  render::Placement placement;  // Place (its shape index is set per scene)
};

struct CondNode {
  enum class Kind : unsigned char {
    Const,    // value
    Compare,  // lhs op rhs
    Level,    // `level in F`: lhs = level, rhs = F, with F's material
    And, Or, Not,
    Select,   // a if cond else b
  };
  Kind kind = Kind::Const;
  bool value = false;
  ir::Op op = ir::Op::Lt;  // Compare: Lt, Le, Gt, Ge, Eq or Ne
  ValueId lhs = 0, rhs = 0;
  ValueId material = 0;  // Level
  std::optional<Colour> colour;  // Level, while colour is tracked
  ValueId cond = 0;      // Select
  const CondNode* a = nullptr;
  const CondNode* b = nullptr;
};

}  // namespace csg::lower
