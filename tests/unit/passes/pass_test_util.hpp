#pragma once
// Shared by the pass tests: scenes from instruction lines, the text of the
// instruction that defines the field, and value comparisons that keep the
// zero sign and NaN-ness apart.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include "compiler/ir/printer.hpp"
#include "tests/unit/ir/ir_test_util.hpp"

namespace csg::passes::test {

// A module with one scene whose body is `body` (instr lines, field, material).
inline ir::Module scene(const std::string& body) {
  return ir::test::parse_ok("csgir 1\nparam p = 1 in [0, 2]\nmaterial 0 \"d\" color(0, 0, 0) specular 0 shininess 0 "
                            "reflect 0 transparency 0\nscene s {\n" + body + "}\n");
}

// The right-hand side of the instruction that defines the field, as printed
// ("neg %0", "x", "const 1"), comments dropped.
inline std::string field_def(const ir::Module& m) {
  const std::string text = ir::print_module(m);
  const auto f = text.find("  field %");
  if (f == std::string::npos) return "<no field>";
  const auto f_end = text.find('\n', f);
  const std::string id = text.substr(f + 8, f_end - f - 8);  // "%N"
  const auto d = text.find("  " + id + " = ");
  if (d == std::string::npos) return "<no def of " + id + ">";
  const auto start = d + 2 + id.size() + 3;
  std::string rhs = text.substr(start, text.find('\n', start) - start);
  if (const auto hash = rhs.find("  #"); hash != std::string::npos) rhs.resize(hash);
  return rhs;
}

// Bit-equal, or both NaN (any payload): -0 and +0 differ.
inline bool same_value(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace csg::passes::test
