#include <gtest/gtest.h>

#include <limits>

#include "compiler/ir/builder.hpp"
#include "compiler/support/internal_error.hpp"

namespace csg::ir {
namespace {

TEST(Builder, HashConsesIdenticalRequests) {
  Function fn;
  Builder b(fn);
  const ValueId x = b.coord(Op::X);
  EXPECT_EQ(b.coord(Op::X), x);
  const ValueId c = b.constant(1.5);
  EXPECT_EQ(b.constant(1.5), c);
  const ValueId s = b.op(Op::Add, x, c);
  EXPECT_EQ(b.op(Op::Add, x, c), s);
  EXPECT_NE(b.op(Op::Add, c, x), s);  // no reordering in the builder (cse does that)
  EXPECT_EQ(b.pown(x, 3), b.pown(x, 3));
  EXPECT_NE(b.pown(x, 3), b.pown(x, 4));
  EXPECT_EQ(b.param(0), b.param(0));
  EXPECT_NE(b.param(0), b.param(1));
  EXPECT_EQ(b.bconst(true), b.bconst(true));
  EXPECT_NE(b.bconst(true), b.bconst(false));
  EXPECT_EQ(fn.instrs.size(), 10u);
}

TEST(Builder, SignedZerosAreDistinct) {
  Function fn;
  Builder b(fn);
  EXPECT_NE(b.constant(0.0), b.constant(-0.0));
  EXPECT_EQ(b.constant(-0.0), b.constant(-0.0));
}

TEST(Builder, RejectsBadRequests) {
  Function fn;
  Builder b(fn);
  const ValueId x = b.coord(Op::X);
  EXPECT_THROW(b.constant(std::numeric_limits<double>::quiet_NaN()), InternalError);
  EXPECT_THROW(b.op(Op::Add, x), InternalError);          // arity
  EXPECT_THROW(b.op(Op::Neg, x, x), InternalError);
  EXPECT_THROW(b.op(Op::Neg, 99), InternalError);         // undefined operand
  EXPECT_THROW(b.coord(Op::Add), InternalError);
  EXPECT_THROW(b.op(Op::Pown, x), InternalError);         // needs the exponent
  const ValueId lt = b.op(Op::Lt, x, x);
  EXPECT_THROW(b.op(Op::Neg, lt), InternalError);         // bool where a number is wanted
  EXPECT_THROW(b.op(Op::Select, x, x, x), InternalError); // number where a bool is wanted
  EXPECT_NO_THROW(b.op(Op::Select, lt, x, x));
}

TEST(Builder, SeedsFromAnExistingFunction) {
  Function fn;
  { Builder b(fn); b.op(Op::Sqr, b.coord(Op::Y)); }
  Builder b2(fn);
  EXPECT_EQ(b2.op(Op::Sqr, b2.coord(Op::Y)), 1u);
  EXPECT_EQ(fn.instrs.size(), 2u);
}

}  // namespace
}  // namespace csg::ir
