#include "compiler/ir/printer.hpp"

#include <charconv>
#include <cmath>
#include <ostream>
#include <sstream>

namespace csg::ir {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

namespace {

bool valid_op(Op op) { return static_cast<int>(op) < kOpCount; }

void print_string(std::ostream& os, const std::string& s) {
  os << '"';
  for (char c : s) {
    if (c == '"' || c == '\\') os << '\\' << c;
    else if (c == '\n') os << "\\n";
    else os << c;
  }
  os << '"';
}

void print_instr(std::ostream& os, const Module& m, const Instr& in, std::size_t index) {
  os << "  %" << index << " = ";
  if (!valid_op(in.op)) {
    os << "<op " << static_cast<int>(in.op) << ">\n";
    return;
  }
  const OpInfo& info = op_info(in.op);
  os << info.name;
  // The ops with an immediate print it; all others print their operands.
  if (in.op == Op::Const) {
    os << ' ' << format_number(in.imm);
    if (in.inexact()) os << " [" << format_number(in.lo) << ", " << format_number(in.hi) << ']';
  } else if (in.op == Op::Param) {
    os << ' ' << in.iimm;
    if (in.iimm >= 0 && static_cast<std::uint64_t>(in.iimm) < m.params.size())
      os << "  # " << m.params[static_cast<std::size_t>(in.iimm)].name;
  } else if (in.op == Op::BConst) {
    os << ' ' << in.iimm;
  } else if (in.op == Op::Pown) {
    os << " %" << in.args[0] << ", " << in.iimm;
  } else {
    for (int i = 0; i < info.arity; ++i)
      os << (i == 0 ? " %" : ", %") << in.args[static_cast<std::size_t>(i)];
  }
  os << '\n';
}

}  // namespace

namespace {

// A scene's instance lines (docs/ir.md): shape index, translation, the
// row-major rotation, scale and material (-1: the shape's own).
void print_instances(std::ostream& os, const Function& fn) {
  for (const render::Placement& pl : fn.instances) {
    os << "  instance " << pl.shape << " at(";
    for (int i = 0; i < 3; ++i) os << (i ? ", " : "") << format_number(pl.translation[i]);
    os << ") rotate(";
    for (int i = 0; i < 9; ++i) os << (i ? ", " : "") << format_number(pl.rotation[i]);
    os << ") scale " << format_number(pl.scale) << " material " << pl.material << '\n';
  }
}

void print_body(std::ostream& os, const Module& m, const Function& fn) {
  os << " {\n";
  for (std::size_t i = 0; i < fn.instrs.size(); ++i) print_instr(os, m, fn.instrs[i], i);
  os << "  field %" << fn.field << "\n  material %" << fn.material << "\n";
  if (fn.surface != fn.field) os << "  surface %" << fn.surface << "\n";  // only where it differs
  if (fn.colour) {
    const auto& c = *fn.colour;
    os << "  colour %" << c[0] << ", %" << c[1] << ", %" << c[2] << ", %" << c[3] << "\n";
  }
  print_instances(os, fn);
  os << "}\n";
}

}  // namespace

void print_function(std::ostream& os, const Module& m, const Function& fn) {
  os << "scene " << fn.name;
  if (fn.bounds_declared) {
    os << " bounds(";
    for (int i = 0; i < 3; ++i) os << format_number(fn.bounds_lo[i]) << ", ";
    for (int i = 0; i < 3; ++i) os << format_number(fn.bounds_hi[i]) << (i < 2 ? ", " : "");
    os << ")";
  }
  print_body(os, m, fn);
}

void print_module(std::ostream& os, const Module& m) {
  os << "csgir 1\n";
  for (const ParamInfo& p : m.params)
    os << "param " << p.name << " = " << format_number(p.default_value) << " in ["
       << format_number(p.lo) << ", " << format_number(p.hi) << "]\n";
  for (std::size_t i = 0; i < m.materials.size(); ++i) {
    const MaterialInfo& mat = m.materials[i];
    os << "material " << i << ' ';
    print_string(os, mat.name);
    os << " color(" << format_number(mat.color[0]) << ", " << format_number(mat.color[1]) << ", "
       << format_number(mat.color[2]) << ") specular " << format_number(mat.specular)
       << " shininess " << format_number(mat.shininess) << " reflect " << format_number(mat.reflect)
       << " transparency " << format_number(mat.transparency) << '\n';
  }
  for (const Function& fn : m.scenes) {
    os << '\n';
    print_function(os, m, fn);
  }
  for (const Function& fn : m.shapes) {  // the shapes that scenes' instances place, by index
    os << "\nshape ";
    print_string(os, fn.name);
    print_body(os, m, fn);
  }
}

std::string print_module(const Module& m) {
  std::ostringstream os;
  print_module(os, m);
  return os.str();
}

}  // namespace csg::ir
