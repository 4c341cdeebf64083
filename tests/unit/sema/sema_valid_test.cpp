// Valid programs covering every construct check without diagnostics, and
// every expression gets a type.
#include <gtest/gtest.h>

#include "tests/unit/sema/check_helpers.hpp"

namespace csg::test {
namespace {

using fe::Type;

// Visits every expression of a module.
void for_each_expr(const fe::Expr& e, const std::function<void(const fe::Expr&)>& f) {
  f(e);
  switch (e.kind) {
    case fe::ExprKind::Number:
    case fe::ExprKind::Bool:
    case fe::ExprKind::Name: break;
    case fe::ExprKind::Unary: for_each_expr(*static_cast<const fe::UnaryExpr&>(e).operand, f); break;
    case fe::ExprKind::Binary: {
      const auto& b = static_cast<const fe::BinaryExpr&>(e);
      for_each_expr(*b.lhs, f);
      for_each_expr(*b.rhs, f);
      break;
    }
    case fe::ExprKind::Call: {
      const auto& c = static_cast<const fe::CallExpr&>(e);
      for (const auto& a : c.args) for_each_expr(*a.value, f);
      break;
    }
    case fe::ExprKind::Member: for_each_expr(*static_cast<const fe::MemberExpr&>(e).object, f); break;
    case fe::ExprKind::If: {
      const auto& i = static_cast<const fe::IfExpr&>(e);
      for_each_expr(*i.cond, f);
      for_each_expr(*i.then_expr, f);
      for_each_expr(*i.else_expr, f);
      break;
    }
    case fe::ExprKind::Block: {
      const auto& b = static_cast<const fe::BlockExpr&>(e);
      for (const auto& l : b.lets) for_each_expr(*l.value, f);
      for_each_expr(*b.result, f);
      break;
    }
    case fe::ExprKind::ShapeLit: for_each_expr(*static_cast<const fe::ShapeLitExpr&>(e).body, f); break;
    case fe::ExprKind::ArrayLit:
      for (const auto& el : static_cast<const fe::ArrayLitExpr&>(e).elements) for_each_expr(*el, f);
      break;
    case fe::ExprKind::Index: {
      const auto& i = static_cast<const fe::IndexExpr&>(e);
      for_each_expr(*i.object, f);
      for_each_expr(*i.index, f);
      break;
    }
    case fe::ExprKind::Comprehension: {
      const auto& c = static_cast<const fe::ComprehensionExpr&>(e);
      for (const auto& clause : c.clauses)
        for (const auto* part : {clause.lo.get(), clause.hi.get(), clause.array.get()})
          if (part) for_each_expr(*part, f);
      for_each_expr(*c.element, f);
      break;
    }
  }
}

void for_each_expr(const fe::Module& m, const std::function<void(const fe::Expr&)>& f) {
  auto visit = [&](const fe::ExprPtr& e) {
    if (e) for_each_expr(*e, f);
  };
  for (const fe::Item& item : m.items) {
    if (auto* p = std::get_if<fe::ParamItem>(&item)) {
      visit(p->default_value);
      visit(p->lo);
      visit(p->hi);
    } else if (auto* l = std::get_if<fe::LetDecl>(&item)) {
      visit(l->value);
    } else if (auto* fn = std::get_if<fe::FnItem>(&item)) {
      for (const auto& prm : fn->params) visit(prm.default_value);
      visit(fn->body);
    } else if (auto* s = std::get_if<fe::SceneItem>(&item)) {
      visit(s->bounds_lo);
      visit(s->bounds_hi);
      visit(s->value);
    }
  }
}

const char* const kEveryConstruct = R"csg(
import primitives;
import operators;
import transforms;
import materials;

param radius = 1.2 in [0.5, 2.0];
param speed = 0 in [-1, 1];

let gold2 = material(color: vec3(1.0, 0.8, 0.2), specular: 0.6);
let steel2 = material(color: vec3(0.6, 0.6, 0.7));
let ring = x^2 + y^2 - 1;
let tau = (1 + sqrt(5)) / 2;
let shell: shape = sphere(2) \ sphere(1);

fn rounded(s: shape, k: num = 0.1) -> shape = shape { s - k };
fn moved(s: shape, v: vec3) = shape { s(p - v) };
fn inferred(a: num, b: num = a * 2) = a + b;
fn pick(c: bool, a: shape, b: shape) -> shape = if c then a else b;
fn block_body(a: num) -> num {
  let b = a * 2;
  let v: vec3 = vec3(b, a, 1);
  v.x + v.yz.y + dot(v, v) + length(v.xy) + normalize(v).z + cross(v, p).x
}
fn cond_fn(s: shape) -> bool = (s < 0) and (0 in s);

scene main = paint(pseudo_cube(), steel2) | paint(sphere(r: radius), gold2);
scene holes bounds(vec3(-2), vec3(2)) = pseudo_cube() \ sphere(r: radius);
scene ops = union(ring, sphere()) & intersection(x, y) | difference(x, y) | complement(z) | -sphere();
scene minmax = min(sphere(), x) | max(x, y) + clamp(x, 0, 1) + select(x < 0, 1, 2);
scene math = sin(x) + cos(y) + tan(z) + exp(x) + log(abs(y) + 1) + sign(x) + floor(y) + fract(z)
  + cbrt(x) + atan2(y, x) + pow(abs(x) + 1, 0.5) + mod(x, 2) + x^3 + x^tau + t * speed
  + asin(x / 3) + acos(y / 3) + atan(z) + sinh(x) + cosh(y) + tanh(z) + ceil(x) + trunc(y) + log10(abs(z) + 1);
scene closures = moved(x - 1, vec3(1, 0, 0)) | rounded(shell) | moved(ring, vec3(0, 0, 1));
scene sampled = sphere()(p * 2) + sphere()(vec3(x, y, 0)) * 0;
scene blocks = { let a = x * 2; let s: shape = sphere(); a + s } | shape { let q = p * 2; q.x - 1 };
scene conditions = ((shell > 0) and (0 in sphere())) or ((sphere() < 0) and (0.5 in x)) or not (x < 0);
scene conditions2 = cond_fn(sphere()) and not not (y >= 1) and (x == 0 or y != 1) and true or false;
scene branches = pick(x < 0, sphere(), x) | (if y > 0 then x else sphere()) | inferred(1) + inferred(2, b: 3) + block_body(x);
)csg";

TEST(SemaValid, EveryConstructChecksWithoutErrors) {
  auto c = check_text(kEveryConstruct);
  ASSERT_TRUE(c->parsed) << describe(*c);
  EXPECT_TRUE(c->checked) << describe(*c);
  EXPECT_EQ(c->diags.error_count(), 0u) << describe(*c);
}

TEST(SemaValid, EveryExpressionIsTyped) {
  auto c = check_text(kEveryConstruct);
  ASSERT_TRUE(c->checked) << describe(*c);
  for (const fe::Module& m : c->program->modules) {
    for_each_expr(m, [&](const fe::Expr& e) {
      fe::LineCol lc = c->sources.file(e.span.file).line_col(e.span.begin);
      EXPECT_NE(e.type, Type::Error) << c->sources.file(e.span.file).name() << ":" << lc.line << ":" << lc.col;
    });
  }
}

Type scene_type(const Checked& c, const std::string& name) {
  for (const fe::Item& item : c.program->modules.back().items)
    if (auto* s = std::get_if<fe::SceneItem>(&item); s && s->name == name) return s->value->type;
  return Type::Error;
}

TEST(SemaValid, TypesOfScenes) {
  auto c = check_text(kEveryConstruct);
  ASSERT_TRUE(c->checked) << describe(*c);
  EXPECT_EQ(scene_type(*c, "main"), Type::Shape);
  EXPECT_EQ(scene_type(*c, "math"), Type::Num);
  EXPECT_EQ(scene_type(*c, "conditions"), Type::Bool);
  EXPECT_EQ(scene_type(*c, "sampled"), Type::Num);  // shape + num: arithmetic on the field
  EXPECT_EQ(scene_type(*c, "minmax"), Type::Shape);
}

TEST(SemaValid, ShadowingIsAllowedAcrossScopes) {
  // A local may reuse a top-level name, a parameter an imported function's.
  auto c = check_text("import primitives;\nlet a = 1;\nfn f(a: num, sphere: num) = { let b = a; b + sphere };\n"
                      "fn torus(k: num) = x - k;\nscene main = x - f(2, 3) + torus(1);");
  EXPECT_TRUE(c->checked) << describe(*c);
}

TEST(SemaValid, ItemsMayBeUsedBeforeTheirDefinition) {
  auto c = check_text("scene main = f(1);\nfn f(a: num) = g() * a;\nfn g() = x - later;\nlet later = 2;");
  EXPECT_TRUE(c->checked) << describe(*c);
}

TEST(SemaValid, ConstantFoldingAcceptsDerivedConstants) {
  auto c = check_text("let k = 2 * (1 + 1);\nparam r = k / 4 in [0, sqrt(k)];\n"
                      "let m = material(color: vec3(k / 8), specular: min(k, 0.5));\n"
                      "scene main bounds(vec3(-k), vec3(k).xyz) = paint(x - r, m);");
  EXPECT_TRUE(c->checked) << describe(*c);
}

TEST(SemaValid, MaterialFieldsFromFunctionParametersAreLeftToLowering) {
  auto c = check_text("fn tint(c: num) = material(color: vec3(c, 0, 0));\nscene main = paint(x, tint(0.5));");
  EXPECT_TRUE(c->checked) << describe(*c);
}

TEST(SemaValid, StdlibChecks) {
  auto c = check_text("import primitives;\nimport operators;\nimport transforms;\nimport materials;\nscene main = x;");
  EXPECT_TRUE(c->checked) << describe(*c);
}

}  // namespace
}  // namespace csg::test
