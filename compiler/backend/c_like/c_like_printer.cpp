#include "compiler/backend/c_like/c_like_printer.hpp"

#include <algorithm>

#include "compiler/support/internal_error.hpp"

namespace csg::backend::c_like {

std::string c_point_infix(ir::Op op) { return ir::op_info(op).infix; }

std::vector<bool> ops_used(const ir::Function& fn, const std::vector<bool>& live) {
  std::vector<bool> used(static_cast<std::size_t>(ir::kOpCount), false);
  for (std::size_t i = 0; i < fn.instrs.size(); ++i)
    if (live[i]) used[static_cast<std::size_t>(fn.instrs[i].op)] = true;
  return used;
}

bool reads_time(const ir::Function& fn, const std::vector<bool>& live) {
  return ops_used(fn, live)[static_cast<std::size_t>(ir::Op::T)];
}

std::vector<std::int64_t> params_read(const ir::Function& fn, const std::vector<bool>& live) {
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < fn.instrs.size(); ++i)
    if (live[i] && fn.instrs[i].op == ir::Op::Param) out.push_back(fn.instrs[i].iimm);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string value_name(ir::ValueId id) { return "v" + std::to_string(id); }

std::string expand(const ir::Function& fn, ir::ValueId id, const Target& target, Mode mode) {
  const ir::Instr& in = fn.instrs[id];
  const std::string pat = target.pattern(in, mode);
  const int arity = ir::op_info(in.op).arity;
  std::string out;
  for (std::size_t i = 0; i < pat.size(); ++i) {
    if (pat[i] != '$' || i + 1 == pat.size()) {
      out += pat[i];
      continue;
    }
    const char c = pat[++i];
    if (c >= '0' && c <= '2') {
      const int k = c - '0';
      if (k >= arity) throw InternalError("c_like: pattern operand beyond the op's arity");
      out += value_name(in.args[k]);
    } else if (c == 'c') {
      out += target.constant(in, mode);
    } else if (c == 'b') {
      out += target.bool_constant(in.iimm != 0, mode);
    } else if (c == 'n') {
      out += std::to_string(in.iimm);
    } else if (c == 'p') {
      out += target.param(in.iimm, mode);
    } else {
      throw InternalError("c_like: unknown pattern placeholder");
    }
  }
  return out;
}

void print_statements(std::ostream& os, const ir::Function& fn, const std::vector<bool>& live,
                      const Target& target, Mode mode, const std::string& indent) {
  for (std::size_t i = 0; i < fn.instrs.size(); ++i) {
    if (!live[i]) continue;
    const auto id = static_cast<ir::ValueId>(i);
    os << indent << target.type_name(ir::op_info(fn.instrs[i].op).result, mode) << ' ' << value_name(id)
       << " = " << expand(fn, id, target, mode) << ";\n";
  }
}

}  // namespace csg::backend::c_like
