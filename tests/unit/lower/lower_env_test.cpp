// Local bindings (values.hpp's Env): persistent, innermost first, and a frame
// extended in place never shows its later bindings to an earlier view.
#include <string>
#include <vector>

#include "compiler/lower/values.hpp"
#include "tests/unit/lower/lower_helpers.hpp"

namespace csg::test {
namespace {

using lower::Env;
using lower::Value;

ir::ValueId id_of(const Env& env, const std::string& name) {
  const Value* v = env.find(name);
  return v ? v->c[0] : 9999;
}

TEST(LowerEnv, EachViewSeesExactlyTheBindingsMadeBeforeIt) {
  // 40 bindings: past the size where a frame is scanned, not indexed.
  std::vector<Env> views{Env()};
  for (ir::ValueId i = 0; i < 40; ++i) views.push_back(views.back().bind("v" + std::to_string(i), Value::number(i)));
  for (std::size_t k = 0; k < views.size(); ++k)
    for (ir::ValueId i = 0; i < 40; ++i) {
      const Value* v = views[k].find("v" + std::to_string(i));
      if (i < k) {
        ASSERT_NE(v, nullptr) << "view " << k << " lost v" << i;
        EXPECT_EQ(v->c[0], i);
      } else {
        EXPECT_EQ(v, nullptr) << "view " << k << " sees the later v" << i;
      }
    }
  EXPECT_EQ(Env().find("v0"), nullptr);
}

TEST(LowerEnv, ShadowingAndSiblingsKeepEveryViewAsItWas) {
  Env outer;
  for (ir::ValueId i = 0; i < 20; ++i) outer = outer.bind("v" + std::to_string(i), Value::number(i));
  const Env shadowed = outer.bind("v3", Value::number(100));
  EXPECT_EQ(id_of(shadowed, "v3"), 100u);
  EXPECT_EQ(id_of(shadowed, "v4"), 4u);
  EXPECT_EQ(id_of(outer, "v3"), 3u);
  // Two bindings over one view (a loop's iterations): each sees its own.
  const Env a = outer.bind("i", Value::number(200)), b = outer.bind("i", Value::number(201));
  EXPECT_EQ(id_of(a, "i"), 200u);
  EXPECT_EQ(id_of(b, "i"), 201u);
  EXPECT_EQ(outer.find("i"), nullptr);
  // A new name over an older view after the frame grew past it.
  const Env early = outer.bind("w", Value::number(300));
  const Env later = early.bind("v19", Value::number(400));
  EXPECT_EQ(id_of(later, "v19"), 400u);
  EXPECT_EQ(id_of(early, "v19"), 19u);
  EXPECT_EQ(id_of(later, "w"), 300u);
  EXPECT_EQ(a.find("w"), nullptr);
}

TEST(LowerEnv, AClosureKeepsTheNameItSawBeforeALaterLetShadowsIt) {
  // s captures the parameter a = 2; the block's own a (20) comes after it.
  auto l = lower_text("fn g(a: num) = { let s: shape = x - a; let a = 10 * a; s + a };\nscene main = g(2);");
  ASSERT_TRUE(l.ok()) << describe(*l.checked);
  EXPECT_DOUBLE_EQ(eval_at(l, 0, 0, 0).field, 18);
  EXPECT_DOUBLE_EQ(eval_at(l, 1, 0, 0).field, 19);
}

TEST(LowerEnv, ManyLetsOfOneBlockEachSeeTheirPredecessors) {
  std::string block = "scene main = {\n  let v0 = x;\n";
  for (int i = 1; i < 300; ++i) block += "  let v" + std::to_string(i) + " = v" + std::to_string(i - 1) + " + 1;\n";
  block += "  let inner = { let v0 = 1000; v0 + v299 };\n  inner + v0\n};";
  auto l = lower_text(block);
  ASSERT_TRUE(l.ok()) << describe(*l.checked);
  EXPECT_DOUBLE_EQ(eval_at(l, 0.5, 0, 0).field, 1000 + 299.5 + 0.5);
}

}  // namespace
}  // namespace csg::test
