#pragma once
// The syntax tree the parser builds and the typechecker annotates. Nodes own
// their children; every node has the Span it came from. Sema fills Expr::type.
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "compiler/frontend/source.hpp"

namespace csg::fe {

enum class Type : unsigned char {
  Error, Num, Bool, Vec2, Vec3, Vec4, Shape, Material,
  // Arrays (their length is known once calls are inlined, not in the type).
  NumArray, Vec2Array, Vec3Array, Vec4Array, ShapeArray,
};
const char* type_name(Type t);  // "num", "vec3", "vec3[]", ... ("<error>" for Error)
bool is_array(Type t);
Type array_of(Type element);    // Error for bool, material and arrays
Type element_type(Type array);  // Error for a non-array

enum class UnaryOp : unsigned char { Neg, Not };
enum class BinaryOp : unsigned char {
  Add, Sub, Mul, Div, Pow,          // arithmetic
  Lt, Le, Gt, Ge, Eq, Ne, In,       // comparisons; `a in F` is the level set F = a
  And, Or,                          // logic
  Xor,                              // logic: exactly one of two conditions
  Union, Intersect, Difference,     // | & '\'
};
const char* unary_op_spelling(UnaryOp op);    // "-", "not"
const char* binary_op_spelling(BinaryOp op);  // "+", "in", "|", ...

enum class ExprKind : unsigned char {
  Number, Bool, Name, Unary, Binary, Call, Member, If, Block, ShapeLit,
  ArrayLit, Index, Comprehension,
};

struct Expr {
  ExprKind kind;
  Span span;
  Type type = Type::Error;  // set by sema
  explicit Expr(ExprKind k, Span s) : kind(k), span(s) {}
  virtual ~Expr() = default;
  Expr(const Expr&) = delete;
  Expr& operator=(const Expr&) = delete;
};
using ExprPtr = std::unique_ptr<Expr>;

// A literal denotes a real number: value is the nearest double, [lo, hi]
// the doubles around it (lo == hi == value when it is a double).
struct NumberExpr : Expr {
  double value, lo, hi;
  NumberExpr(Span s, double v) : Expr(ExprKind::Number, s), value(v), lo(v), hi(v) {}
  NumberExpr(Span s, double v, double l, double h) : Expr(ExprKind::Number, s), value(v), lo(l), hi(h) {}
};
struct BoolExpr : Expr {
  bool value;
  BoolExpr(Span s, bool v) : Expr(ExprKind::Bool, s), value(v) {}
};
struct NameExpr : Expr {
  std::string name;
  NameExpr(Span s, std::string n) : Expr(ExprKind::Name, s), name(std::move(n)) {}
};
struct UnaryExpr : Expr {
  UnaryOp op;
  ExprPtr operand;
  UnaryExpr(Span s, UnaryOp o, ExprPtr e) : Expr(ExprKind::Unary, s), op(o), operand(std::move(e)) {}
};
struct BinaryExpr : Expr {
  BinaryOp op;
  Span op_span;
  ExprPtr lhs, rhs;
  BinaryExpr(Span s, BinaryOp o, Span os, ExprPtr l, ExprPtr r)
      : Expr(ExprKind::Binary, s), op(o), op_span(os), lhs(std::move(l)), rhs(std::move(r)) {}
};
struct Arg {
  std::optional<std::string> name;  // set for `name: expr`
  Span name_span;
  ExprPtr value;
};
struct CallExpr : Expr {
  ExprPtr callee;  // a NameExpr for functions and built-ins; any shape expr for sampling s(q)
  std::vector<Arg> args;
  CallExpr(Span s, ExprPtr c, std::vector<Arg> a)
      : Expr(ExprKind::Call, s), callee(std::move(c)), args(std::move(a)) {}
};
struct MemberExpr : Expr {
  ExprPtr object;
  std::string field;  // a component or swizzle: x, xy, zyx, ...
  Span field_span;
  MemberExpr(Span s, ExprPtr o, std::string f, Span fs)
      : Expr(ExprKind::Member, s), object(std::move(o)), field(std::move(f)), field_span(fs) {}
};
struct IfExpr : Expr {
  ExprPtr cond, then_expr, else_expr;
  IfExpr(Span s, ExprPtr c, ExprPtr t, ExprPtr e)
      : Expr(ExprKind::If, s), cond(std::move(c)), then_expr(std::move(t)), else_expr(std::move(e)) {}
};

// `[a, b, c]`: at least one element.
struct ArrayLitExpr : Expr {
  std::vector<ExprPtr> elements;
  ArrayLitExpr(Span s, std::vector<ExprPtr> e) : Expr(ExprKind::ArrayLit, s), elements(std::move(e)) {}
};
// `a[i]`: i a constant once calls are inlined and loops unrolled.
struct IndexExpr : Expr {
  ExprPtr object, index;
  IndexExpr(Span s, ExprPtr o, ExprPtr i) : Expr(ExprKind::Index, s), object(std::move(o)), index(std::move(i)) {}
};
// `for NAME in LO..HI` (lo set, array null) or `for NAME in ARRAY` (array set).
struct ForClause {
  std::string name;
  Span name_span;
  Span span;  // from 'for' to the end of the range or array
  ExprPtr lo, hi, array;
};
// `[element for i in 0..n for j in 0..m]`: unrolled by lowering into an
// array, the last clause varying fastest.
struct ComprehensionExpr : Expr {
  ExprPtr element;
  std::vector<ForClause> clauses;
  ComprehensionExpr(Span s, ExprPtr e, std::vector<ForClause> c)
      : Expr(ExprKind::Comprehension, s), element(std::move(e)), clauses(std::move(c)) {}
};

struct LetDecl {
  std::string name;
  Span name_span;
  Span span;                  // the whole `let ... ;`
  std::optional<Type> annotated;
  Span type_span;
  ExprPtr value;
};

struct BlockExpr : Expr {
  std::vector<LetDecl> lets;
  ExprPtr result;
  BlockExpr(Span s, std::vector<LetDecl> l, ExprPtr r)
      : Expr(ExprKind::Block, s), lets(std::move(l)), result(std::move(r)) {}
};
// `shape { ... }`: body is a BlockExpr evaluated at the sampled point.
struct ShapeLitExpr : Expr {
  ExprPtr body;
  ShapeLitExpr(Span s, ExprPtr b) : Expr(ExprKind::ShapeLit, s), body(std::move(b)) {}
};

// ---- items ----

struct ImportItem {
  Span span;
  std::string module;  // "primitives" or "a.b" for `import a.b;`; empty when path is set
  std::string path;    // for `import "file.csg";`
  Span target_span;
};
struct ParamItem {
  Span span;
  std::string name;
  Span name_span;
  ExprPtr default_value, lo, hi;
};
struct FnParam {
  std::string name;
  Span name_span;
  Type type = Type::Error;
  Span type_span;
  ExprPtr default_value;  // may be null
};
struct FnItem {
  Span span;
  std::string name;
  Span name_span;
  std::vector<FnParam> params;
  std::optional<Type> return_type;
  Span return_type_span;
  ExprPtr body;  // `= expr;` or a BlockExpr
};
struct SceneItem {
  Span span;
  std::string name;
  Span name_span;
  ExprPtr bounds_lo, bounds_hi;  // both null when absent
  ExprPtr value;
};

// A top-level item; the variant index is its kind.
using Item = std::variant<ImportItem, ParamItem, LetDecl, FnItem, SceneItem>;

// One parsed file. Imported modules are separate Modules (see loader.hpp).
struct Module {
  FileId file = 0;
  std::vector<Item> items;
};

}  // namespace csg::fe
