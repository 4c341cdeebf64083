// The shared C-like printer with a toy target: statements in IR order, only
// live values, placeholders expanded.
#include <gtest/gtest.h>

#include <sstream>

#include "compiler/backend/c_like/c_like_printer.hpp"

namespace csg::backend::c_like {
namespace {

class Toy final : public Target {
 public:
  std::string type_name(ir::ValueType t, Mode m) const override {
    return std::string(m == Mode::Point ? "p" : "i") + (t == ir::ValueType::F ? "num" : "bool");
  }
  std::string pattern(const ir::Instr& in, Mode) const override {
    const std::string infix = c_point_infix(in.op);
    if (!infix.empty()) return infix;
    if (in.op == ir::Op::Const) return "$c";
    if (in.op == ir::Op::Param) return "$p";
    if (in.op == ir::Op::Pown) return "pw($0, $n)";
    if (ir::op_info(in.op).arity == 0) return ir::op_info(in.op).name;
    return std::string(ir::op_info(in.op).name) + "($0)";
  }
  std::string constant(const ir::Instr& in, Mode) const override { return "C" + std::to_string(static_cast<int>(in.imm)); }
  std::string bool_constant(bool v, Mode) const override { return v ? "T" : "F"; }
  std::string param(std::int64_t i, Mode) const override { return "P" + std::to_string(i); }
};

ir::Function toy_function() {
  ir::Function f;
  f.instrs = {
      {ir::Op::X, {}, 0, 0},           // v0
      {ir::Op::Const, {}, 2, 0},       // v1
      {ir::Op::Param, {}, 0, 1},       // v2
      {ir::Op::Add, {0, 1}, 0, 0},     // v3
      {ir::Op::Pown, {3}, 0, 5},       // v4
      {ir::Op::Sin, {0}, 0, 0},        // v5: dead
      {ir::Op::Lt, {4, 2}, 0, 0},      // v6
      {ir::Op::Select, {6, 4, 1}, 0, 0},  // v7
  };
  f.field = f.surface = f.material = 7;
  return f;
}

TEST(CLikePrinter, PrintsLiveStatementsInOrder) {
  const ir::Function f = toy_function();
  const ir::ValueId roots[] = {7};
  const auto live = live_values(f, roots);
  EXPECT_FALSE(live[5]);
  std::ostringstream os;
  print_statements(os, f, live, Toy{}, Mode::Point, "  ");
  EXPECT_EQ(os.str(),
            "  pnum v0 = x;\n"
            "  pnum v1 = C2;\n"
            "  pnum v2 = P1;\n"
            "  pnum v3 = v0 + v1;\n"
            "  pnum v4 = pw(v3, 5);\n"
            "  pbool v6 = v4 < v2;\n"
            "  pnum v7 = v6 ? v4 : v1;\n");
}

TEST(CLikePrinter, UsageQueries) {
  const ir::Function f = toy_function();
  const ir::ValueId roots[] = {7};
  const auto live = live_values(f, roots);
  const auto ops = ops_used(f, live);
  EXPECT_TRUE(ops[static_cast<std::size_t>(ir::Op::Pown)]);
  EXPECT_FALSE(ops[static_cast<std::size_t>(ir::Op::Sin)]);
  EXPECT_FALSE(reads_time(f, live));
  EXPECT_EQ(params_read(f, live), std::vector<std::int64_t>{1});
}

}  // namespace
}  // namespace csg::backend::c_like
