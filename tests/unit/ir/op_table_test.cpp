#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "compiler/ir/ir.hpp"

namespace csg::ir {
namespace {

TEST(OpTable, EveryOpIsConsistent) {
  std::set<std::string> names;
  for (int i = 0; i < kOpCount; ++i) {
    const Op op = static_cast<Op>(i);
    const OpInfo& info = op_info(op);
    ASSERT_NE(info.name, nullptr);
    EXPECT_GT(std::strlen(info.name), 0u);
    EXPECT_TRUE(names.insert(info.name).second) << "duplicate name " << info.name;
    EXPECT_EQ(op_from_name(info.name), op) << info.name;
    EXPECT_EQ(static_cast<std::size_t>(info.arity), std::strlen(info.operands)) << info.name;
    for (const char* c = info.operands; *c; ++c) EXPECT_TRUE(*c == 'F' || *c == 'B') << info.name;
    EXPECT_GT(std::strlen(info.meaning), 0u) << info.name;
  }
  EXPECT_EQ(op_from_name("no_such_op"), std::nullopt);
  EXPECT_EQ(op_from_name(""), std::nullopt);
}

TEST(OpTable, FactColumnsAreConsistent) {
  for (int i = 0; i < kOpCount; ++i) {
    const OpInfo& info = op_info(static_cast<Op>(i));
    // Only a binary op over like operands can swap them.
    if (info.commutes) {
      EXPECT_EQ(info.arity, 2) << info.name;
      EXPECT_EQ(info.operands[0], info.operands[1]) << info.name;
    }
    // An infix spelling names every operand, and only those.
    const std::string infix = info.infix;
    if (infix.empty()) continue;
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(infix.find("$" + std::to_string(k)) != std::string::npos, k < info.arity) << info.name;
  }
  // cse relies on these; min/max must not swap (their tie picks the first: -0/+0).
  EXPECT_TRUE(op_info(Op::Add).commutes);
  EXPECT_TRUE(op_info(Op::And).commutes);
  EXPECT_FALSE(op_info(Op::Sub).commutes);
  EXPECT_FALSE(op_info(Op::Min).commutes);
  EXPECT_FALSE(op_info(Op::Max).commutes);
  EXPECT_STREQ(op_info(Op::Select).infix, "$0 ? $1 : $2");
  EXPECT_STREQ(op_info(Op::Sqrt).infix, "");
}

TEST(OpTable, OpNumbersAreStable) {
  // Saved .csgir files and tapes rely on these; append new ops at the end.
  EXPECT_EQ(static_cast<int>(Op::Const), 0);
  EXPECT_EQ(static_cast<int>(Op::Pown), 13);
  EXPECT_EQ(static_cast<int>(Op::Select), 40);
}

TEST(OpTable, EveryOpIsDocumented) {
  std::ifstream in(CSG_DOCS_IR_MD);
  ASSERT_TRUE(in) << "cannot read " << CSG_DOCS_IR_MD;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  for (int i = 0; i < kOpCount; ++i) {
    const OpInfo& info = op_info(static_cast<Op>(i));
    // The op table in docs/ir.md has one row per op: "| `name` | arity | ..."
    EXPECT_NE(doc.find(std::string("| `") + info.name + "` |"), std::string::npos)
        << "op '" << info.name << "' missing from docs/ir.md";
  }
}

}  // namespace
}  // namespace csg::ir
