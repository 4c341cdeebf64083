#include <gtest/gtest.h>

#include <limits>

#include "compiler/ir/builder.hpp"
#include "compiler/ir/verifier.hpp"
#include "compiler/support/internal_error.hpp"

namespace csg::ir {
namespace {

// A valid module: field = x - param0, material = const 0.
Module good() {
  Module m;
  m.params = {{"r", 1, 0, 2}};
  m.materials.resize(2);
  Function fn;
  fn.name = "main";
  Builder b(fn);
  const ValueId x = b.coord(Op::X);
  const ValueId r = b.param(0);
  fn.field = b.op(Op::Sub, x, r);
  fn.material = b.constant(0);
  m.scenes.push_back(fn);
  return m;
}

std::string problems(const Module& m) {
  std::string s;
  for (const Problem& p : verify_module(m)) s += format_problem(p) + "\n";
  return s;
}

TEST(Verifier, AcceptsAValidModule) { EXPECT_EQ(problems(good()), ""); }

struct Case {
  const char* name;
  void (*mutate)(Module&);
  const char* expect;
};

TEST(Verifier, CatchesEachKindOfMalformedFunction) {
  const Case cases[] = {
      {"use before def", [](Module& m) { m.scenes[0].instrs[2].args[0] = 2; }, "not defined before use"},
      {"forward ref", [](Module& m) { m.scenes[0].instrs[2].args[1] = 3; }, "not defined before use"},
      {"bad op", [](Module& m) { m.scenes[0].instrs[0].op = static_cast<Op>(200); }, "unknown op number 200"},
      {"param range", [](Module& m) { m.scenes[0].instrs[1].iimm = 1; }, "param index 1 out of range"},
      {"param negative", [](Module& m) { m.scenes[0].instrs[1].iimm = -1; }, "param index -1"},
      {"operand type", [](Module& m) {
         Instr lt{Op::Lt}; lt.args[0] = 0; lt.args[1] = 0;
         m.scenes[0].instrs.push_back(lt);
         m.scenes[0].instrs[2].args[1] = 0;
         Instr neg{Op::Neg}; neg.args[0] = 4;
         m.scenes[0].instrs.push_back(neg);
       }, "operand 0 of 'neg' must be a number"},
      {"bool where number", [](Module& m) {
         Instr lt{Op::Lt}; lt.args[0] = 0; lt.args[1] = 0;
         m.scenes[0].instrs.push_back(lt);
         m.scenes[0].field = 4;
       }, "field result must be a number"},
      {"field range", [](Module& m) { m.scenes[0].field = 99; }, "field result %99 is not defined"},
      {"material range", [](Module& m) { m.scenes[0].material = 99; }, "material result %99"},
      {"material id", [](Module& m) { m.scenes[0].instrs[3].imm = 2; }, "material id 2"},
      {"material id fraction", [](Module& m) { m.scenes[0].instrs[3].imm = 0.5; }, "material id 0.5"},
      {"enclosure", [](Module& m) { m.scenes[0].instrs[3].lo = 1; m.scenes[0].instrs[3].hi = 2; }, "not an interval around"},
      {"inexact material id", [](Module& m) { m.scenes[0].instrs[3].lo = -0.5; m.scenes[0].instrs[3].hi = 0.5; }, "material id must be an exact constant"},
      {"nan const", [](Module& m) { m.scenes[0].instrs[3].imm = std::numeric_limits<double>::quiet_NaN(); }, "NaN constant"},
      {"pown via imm", [](Module& m) { m.scenes[0].instrs[2].iimm = 3; }, "stray iimm"},
      {"stray imm", [](Module& m) { m.scenes[0].instrs[0].imm = 3; }, "stray imm"},
      {"stray operand", [](Module& m) { m.scenes[0].instrs[0].args[1] = 1; }, "stray operand"},
      {"bconst", [](Module& m) { Instr b{Op::BConst}; b.iimm = 2; m.scenes[0].instrs.push_back(b); }, "bconst must be 0 or 1"},
      {"bounds", [](Module& m) { m.scenes[0].bounds_lo[1] = 5; }, "lo must be < hi on axis y"},
      {"bounds nan", [](Module& m) { m.scenes[0].bounds_hi[2] = std::numeric_limits<double>::quiet_NaN(); }, "axis z"},
      {"duplicate scene", [](Module& m) { m.scenes.push_back(m.scenes[0]); }, "duplicate scene 'main'"},
      {"no materials", [](Module& m) { m.materials.clear(); }, "no materials"},
      {"param default", [](Module& m) { m.params[0].default_value = 7; }, "default not in [lo, hi]"},
      {"empty function", [](Module& m) { m.scenes[0].instrs.clear(); }, "field result %2 is not defined"},
  };
  for (const Case& c : cases) {
    Module m = good();
    c.mutate(m);
    const std::string got = problems(m);
    EXPECT_NE(got.find(c.expect), std::string::npos) << c.name << ": got\n" << got;
  }
}

TEST(Verifier, ThrowsInternalErrorForThePipeline) {
  Module m = good();
  EXPECT_NO_THROW(verify_or_throw(m, "test"));
  m.scenes[0].field = 42;
  EXPECT_THROW(verify_or_throw(m, "test"), InternalError);
}

}  // namespace
}  // namespace csg::ir
