#pragma once
// The text form of the IR (spec: docs/ir.md). Numbers print as the shortest
// decimal that reads back to the same double (std::to_chars), so
// parse(print(m)) reproduces m bit for bit. Never fails, even on a module the
// verifier would reject (bad ops print as `<op N>`).
#include <iosfwd>
#include <string>

#include "compiler/ir/ir.hpp"

namespace csg::ir {

std::string format_number(double v);  // "1.5", "-0", "inf", "-inf", "nan"
void print_function(std::ostream& os, const Module& m, const Function& fn);
void print_module(std::ostream& os, const Module& m);
std::string print_module(const Module& m);

}  // namespace csg::ir
