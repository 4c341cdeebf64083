#include "compiler/ir/ir.hpp"

#include <array>

namespace csg::ir {
namespace {

constexpr ValueType vt_F = ValueType::F;
constexpr ValueType vt_B = ValueType::B;

constexpr std::array<OpInfo, kOpCount> kOpTable = {{
#define OP(id, name, arity, result, operands, commutes, infix, interval, meaning) \
  {name, arity, vt_##result, operands, commutes != 0, infix, meaning},
#include "compiler/ir/Ops.def"
#undef OP
}};

}  // namespace

const OpInfo& op_info(Op op) { return kOpTable[static_cast<std::size_t>(op)]; }

std::optional<Op> op_from_name(const std::string& name) {
  for (std::size_t i = 0; i < kOpTable.size(); ++i)
    if (name == kOpTable[i].name) return static_cast<Op>(i);
  return std::nullopt;
}

const Function* Module::find_scene(const std::string& name) const {
  for (const Function& f : scenes)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace csg::ir
