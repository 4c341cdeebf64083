#pragma once
// The IR: one SSA DAG of scalar ops per scene, over x, y, z, t and params.
// A scene function has two results: the field (f < 0 inside) and the
// material id at the point (a number; material ids index Module::materials);
// a scene whose colour depends on the point also has a colour result.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runtime/render/core/scene.hpp"

namespace csg::ir {

enum class Op : std::uint8_t {
#define OP(id, name, arity, result, operands, commutes, infix, interval, meaning) id,
#include "compiler/ir/Ops.def"
#undef OP
};
inline constexpr int kOpCount = 0
#define OP(id, name, arity, result, operands, commutes, infix, interval, meaning) +1
#include "compiler/ir/Ops.def"
#undef OP
    ;

enum class ValueType : std::uint8_t { F, B };

struct OpInfo {
  const char* name;
  int arity;
  ValueType result;
  const char* operands;  // one of 'F'/'B' per operand
  bool commutes;         // a op b == b op a exactly (Ops.def)
  const char* infix;     // C-family operator spelling, "" where the op is a call
  const char* meaning;
};
const OpInfo& op_info(Op op);
std::optional<Op> op_from_name(const std::string& name);

using ValueId = std::uint32_t;  // index into Function::instrs

struct Instr {
  Op op;
  std::uint32_t args[3] = {0, 0, 0};  // ValueIds of the operands (arity of them)
  double imm = 0;                     // Const: the value (inexact: a double in [lo, hi])
  std::int64_t iimm = 0;              // Pown exponent, Param index, BConst value
  // Const only: a constant denotes a real number; when that is not exactly
  // the double imm, [lo, hi] (lo < hi) encloses it. lo = hi = 0 marks an
  // exact constant (docs/ir.md, "Constants").
  double lo = 0, hi = 0;

  bool inexact() const { return lo < hi; }
};

struct ParamInfo {
  std::string name;
  double default_value = 0;
  double lo = 0, hi = 0;
};

// The renderers' material record (runtime/render/core/scene.hpp): one
// definition on both sides of the runtime wall.
using MaterialInfo = render::Material;

// A byte range of a source file (fe::Span's fields: the IR does not depend on
// the front end), for diagnostics about an IR function.
struct SourceRange {
  std::uint32_t file = 0;
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
};

struct Function {
  std::string name;  // the scene name
  double bounds_lo[3] = {-2, -2, -2};
  double bounds_hi[3] = {2, 2, 2};
  // The source gave the bounds; without them the driver proves a box
  // (compiler/ir/bounds.hpp) and the IR text prints none.
  bool bounds_declared = false;
  // Operands precede their users (instrs are in a topological order).
  std::vector<Instr> instrs;
  ValueId field = 0;
  ValueId material = 0;
  // The field whose gradient gives the shading normal at a hit: `field`
  // itself, except in condition scenes, where `field` is the non-negative
  // h and this is the field of the level set that holds there.
  ValueId surface = 0;
  // A scene of placed instances (docs/language.md, "Placed instances"):
  // each placement of one of Module::shapes. The field above is then their
  // flattened union, which renderers that do not walk instances cast.
  std::vector<render::Placement> instances;
  // The colour result (docs/ir.md, "Point colour"): r, g, b and specular at
  // the point, only in scenes with a material whose colour depends on the
  // point; renderers then shade with it instead of the table's colour.
  std::optional<std::array<ValueId, 4>> colour;
  // A shape of Module::shapes: its shape argument in the place(...) call that
  // placed it first, where the driver's warnings about it point and the text
  // they name it by. Not part of the IR text.
  std::optional<SourceRange> placed_as;

  // Every result, for code that renumbers values.
  std::vector<ValueId*> results() {
    std::vector<ValueId*> r{&field, &material, &surface};
    if (colour)
      for (ValueId& c : *colour) r.push_back(&c);
    return r;
  }
  std::vector<ValueId> results() const {
    std::vector<ValueId> r{field, material, surface};
    if (colour) r.insert(r.end(), colour->begin(), colour->end());
    return r;
  }
};

struct Module {
  std::vector<ParamInfo> params;        // Param iimm indexes this
  std::vector<MaterialInfo> materials;  // [0] is the default material
  std::vector<Function> scenes;
  // The distinct shapes that the scenes' instances place, each compiled once
  // in its own coordinates (named SCENE.shapeK; bounds proven by the driver).
  std::vector<Function> shapes;
  const Function* find_scene(const std::string& name) const;
};

}  // namespace csg::ir
