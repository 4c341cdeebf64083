#include "compiler/backend/glsl/pown.hpp"

#include <cctype>
#include <sstream>

#include "compiler/support/internal_error.hpp"

namespace csg::backend::glsl {
namespace {

constexpr std::int64_t kMaxExponent = 0x3fffffff;
constexpr const char* kPrefix = "ipown_";

// The chain of |x|^n by square-and-multiply over n's bits, low bit first,
// each product rounded by ia_pow_round (the same steps as ia_pow_bit had).
void emit_chain(std::ostream& os, std::int64_t n) {
  os << "float ia_pow_chain_" << n << "(float x, bool up) {\n"
     << "  if (x == 0.0 || x == 1.0 || isinf(x)) return x;\n"
     << "  float b = x;\n";
  bool have = false;
  for (int i = 0; (n >> i) != 0; ++i) {
    if (((n >> i) & 1) != 0) {
      if (!have) {
        os << "  float acc = b;\n";
      } else {
        os << "  precise float p" << i << " = acc * b;\n"
           << "  acc = ia_pow_round(p" << i << ", up);\n";
      }
      have = true;
    }
    if ((n >> (i + 1)) != 0) {
      os << "  precise float s" << i << " = b * b;\n"
         << "  b = ia_pow_round(s" << i << ", up);\n";
    }
  }
  os << "  return acc;\n}\n";
}

}  // namespace

std::string pown_function_name(std::int64_t n) {
  if (n < 0 || n > kMaxExponent) internal_error("glsl: no ipown for exponent " + std::to_string(n));
  return kPrefix + std::to_string(n);
}

std::string pown_function(std::int64_t n) {
  const std::string name = pown_function_name(n);
  std::ostringstream os;
  if (n >= 2) emit_chain(os, n);
  os << "vec2 " << name << "(vec2 x) {\n"
     << "  x = ia_ftz(x);\n"
     << "  if (ia_empty(x)) return x;\n";
  if (n == 0) {
    os << "  return vec2(1.0);\n}\n";
    return os.str();
  }
  if (n == 1) {
    os << "  return x;\n}\n";
    return os.str();
  }
  const std::string chain = "ia_pow_chain_" + std::to_string(n);
  if (n % 2 != 0) {
    // Increasing: each bound's own power, its magnitude's chain rounded away from 0.
    os << "  bool nl = x.x < 0.0, nh = x.y < 0.0;\n"
       << "  float lo = " << chain << "(nl ? -x.x : x.x, nl);\n"
       << "  float hi = " << chain << "(nh ? -x.y : x.y, !nh);\n"
       << "  return vec2(nl ? -lo : lo, nh ? -hi : hi);\n}\n";
  } else {
    // Even: the smallest and largest magnitude (0 when x straddles it).
    os << "  bool p = x.x >= 0.0, n = x.y <= 0.0;\n"
       << "  float m = p ? x.x : (n ? -x.y : 0.0);\n"
       << "  float M = p ? x.y : (n ? -x.x : max(-x.x, x.y));\n"
       << "  return vec2(" << chain << "(m, false), " << chain << "(M, true));\n}\n";
  }
  return os.str();
}

std::set<std::int64_t> pown_exponents(const std::set<std::string>& calls) {
  std::set<std::int64_t> out;
  const std::string prefix = kPrefix;
  for (const std::string& c : calls) {
    if (c.size() <= prefix.size() || c.compare(0, prefix.size(), prefix) != 0 || c.size() > prefix.size() + 10) continue;
    bool digits = true;
    for (std::size_t i = prefix.size(); i < c.size(); ++i) digits &= std::isdigit(static_cast<unsigned char>(c[i])) != 0;
    if (!digits) continue;
    const std::int64_t n = std::stoll(c.substr(prefix.size()));
    if (n <= kMaxExponent) out.insert(n);
  }
  return out;
}

}  // namespace csg::backend::glsl
