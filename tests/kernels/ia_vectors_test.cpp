// The IEEE 1788 vectors (tests/data/ia-vectors) through generated code: every
// row of an op the C++ generator emits goes through the box entry points of
// a one-op kernel (tests/kernels/ia_ops.csg): box_d on the binary64 rows,
// box_f and box8_f on the binary32 rows, box8_d lane by lane. Each result
// must contain the row's expected (tightest) `out` and equal, bit for bit, the
// interval library's own function on the same inputs, so the kernels are as
// tight as the library, whose test (tests/unit/interval/test_vectors.cpp)
// holds the tightness counts. The 8-lane calls must equal the scalar ones.
//
// Ops emitted without vectors: cbrt, fract, mod, runion, smoothunion, the
// comparisons, and/or/not, select (ITF1788 has none of them; the kernel
// conformance test checks them against the interpreter). Vector ops the
// generator never emits (pos, fma, the reverse and set ops, ...) are
// skipped, as are pown rows with exponent 0 or 1 (x^0 and x^1 fold away);
// pown rows with exponent 2 and -1 go through the sqr and recip kernels,
// which is what x^2 and x^-1 compile to.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "csg/interval.hpp"
#include "csg/kernel.h"
#include "ia_vector_rows.hpp"

#define CSG_IA_KERNEL(scene, op) extern "C" const csg_kernel* csg_kernel_ia_##scene(void);
#include "ia_kernels.inc"
#undef CSG_IA_KERNEL

namespace {

namespace ia = csg::ia;
using ia_test::Arg;
template <class T> using I = ia::Interval<T>;

struct OpKernel {
  const char* scene;
  const char* op;  // the IR op it holds: `pown:N` for an integer power
  const csg_kernel* kernel;
};

const std::vector<OpKernel>& kernels() {
  static const std::vector<OpKernel> all = {
#define CSG_IA_KERNEL(scene, op) {#scene, op, csg_kernel_ia_##scene()},
#include "ia_kernels.inc"
#undef CSG_IA_KERNEL
  };
  return all;
}

const OpKernel* kernel_for_op(const std::string& op) {
  for (const OpKernel& k : kernels())
    if (op == k.op) return &k;
  return nullptr;
}

// The kernel that runs a row of vector op `op`, nullptr when the generator
// never emits that op.
const OpKernel* kernel_for_row(const std::string& op, const std::vector<Arg>& args) {
  if (op != "pown") return kernel_for_op(op);
  const long n = args.size() == 2 && args[1].is_int ? args[1].n : 0;
  if (n == 2) return kernel_for_op("sqr");
  if (n == -1) return kernel_for_op("recip");
  return kernel_for_op("pown:" + std::to_string(n));
}

// The library's function for the kernel's op, on the row's inputs.
template <class T> I<T> library(const std::string& op, const std::vector<Arg>& a) {
  const I<T> x = ia_test::to_interval<T>(a[0]);
  const I<T> y = a.size() > 1 && !a[1].is_int ? ia_test::to_interval<T>(a[1]) : I<T>::point(T(0));
  if (op.rfind("pown:", 0) == 0) return ia::pown(x, std::stol(op.substr(5)));
  if (op == "add") return ia::add(x, y);
  if (op == "sub") return ia::sub(x, y);
  if (op == "mul") return ia::mul(x, y);
  if (op == "div") return ia::div(x, y);
  if (op == "neg") return ia::neg(x);
  if (op == "recip") return ia::recip(x);
  if (op == "sqr") return ia::sqr(x);
  if (op == "sqrt") return ia::sqrt(x);
  if (op == "pow") return ia::pow(x, y);
  if (op == "exp") return ia::exp(x);
  if (op == "log") return ia::log(x);
  if (op == "sin") return ia::sin(x);
  if (op == "cos") return ia::cos(x);
  if (op == "tan") return ia::tan(x);
  if (op == "atan2") return ia::atan2(x, y);
  if (op == "abs") return ia::abs(x);
  if (op == "sign") return ia::sign(x);
  if (op == "min") return ia::min(x, y);
  if (op == "max") return ia::max(x, y);
  if (op == "floor") return ia::floor(x);
  if (op == "asin") return ia::asin(x);
  if (op == "acos") return ia::acos(x);
  if (op == "atan") return ia::atan(x);
  if (op == "sinh") return ia::sinh(x);
  if (op == "cosh") return ia::cosh(x);
  if (op == "tanh") return ia::tanh(x);
  if (op == "ceil") return ia::ceil(x);
  if (op == "trunc") return ia::trunc(x);
  if (op == "log10") return ia::log10(x);
  ADD_FAILURE() << "no library function for " << op;
  return I<T>::empty();
}

template <class T> bool same(T a, T b) {
  using U = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
  return std::bit_cast<U>(a) == std::bit_cast<U>(b);
}
template <class T> bool same_box(I<T> a, I<T> b) {
  if (a.is_empty() || b.is_empty()) return a.is_empty() && b.is_empty();
  return same(a.lo, b.lo) && same(a.hi, b.hi);
}

// One row as the kernels take it: x, y (a point 0 when unused) and z = 0.
template <class T> struct Row {
  std::string line;
  const OpKernel* k;
  I<T> in[2], want, lib;
};

struct Count {
  int rows = 0, contained = 0, tight = 0, as_library = 0;
};

// The row's op name in the counts: pown per exponent.
template <class T> std::string count_key(const Row<T>& r) {
  const std::vector<std::string> col = ia_test::columns(r.line);
  return col[0] == "pown" ? "pown:" + col[3].substr(2) : col[0];
}

template <class T> std::vector<Row<T>> read_rows(const std::string& file, std::map<std::string, Count>& counts) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << "cannot open " << file << " (the vendored tests/data/ia-vectors)";
  std::vector<Row<T>> rows;
  bool header = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    const std::vector<std::string> col = ia_test::columns(line);
    std::vector<Arg> args;
    Arg out;
    if (col.empty() || !ia_test::parse_row(col, args, out)) continue;  // ops we never emit take other encodings
    const OpKernel* k = kernel_for_row(col[0], args);
    if (k == nullptr) continue;
    Row<T> r{line, k, {}, ia_test::to_interval<T>(out), library<T>(k->op, args)};
    r.in[0] = ia_test::to_interval<T>(args[0]);
    r.in[1] = args.size() > 1 && !args[1].is_int ? ia_test::to_interval<T>(args[1]) : I<T>::point(T(0));
    ++counts[count_key(r)].rows;
    rows.push_back(r);
  }
  return rows;
}

std::string str(double lo, double hi) {
  if (!(lo <= hi)) return "empty";
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%a, %a]", lo, hi);
  return buf;
}

template <class T> void tally(std::map<std::string, Count>& counts, const Row<T>& r, I<T> got, int& failures) {
  Count& c = counts[count_key(r)];
  const bool contained = ia::subset(r.want, got), as_lib = same_box(got, r.lib);
  c.contained += contained;
  c.as_library += as_lib;
  c.tight += r.want == got;
  if ((!contained || !as_lib) && failures++ < 20)
    ADD_FAILURE() << r.k->scene << ": " << r.line << "\n  kernel " << str(got.lo, got.hi) << " want "
                  << str(r.want.lo, r.want.hi) << " library " << str(r.lib.lo, r.lib.hi);
}

void report(const char* title, const std::map<std::string, Count>& counts) {
  std::printf("\n%s\n| op | rows | contained | tight | as the library |\n|---|---:|---:|---:|---:|\n", title);
  for (const auto& [op, n] : counts) {
    std::printf("| %s | %d | %d | %d | %d |\n", op.c_str(), n.rows, n.contained, n.tight, n.as_library);
    EXPECT_EQ(n.contained, n.rows) << op;
    EXPECT_EQ(n.as_library, n.rows) << op;
  }
}

// Every kernel is its op alone: x (and y) and the op.
TEST(KernelIeee1788, EachKernelHoldsOneOp) {
  for (const OpKernel& k : kernels()) {
    ASSERT_NE(k.kernel, nullptr) << k.scene;
    EXPECT_EQ(k.kernel->abi_version, CSG_KERNEL_ABI_VERSION);
    EXPECT_STREQ(k.kernel->scene_name, k.scene);
    const std::string op = k.op;
    const bool binary = op == "add" || op == "sub" || op == "mul" || op == "div" || op == "pow" || op == "atan2" ||
                        op == "min" || op == "max";
    EXPECT_EQ(k.kernel->op_count, binary ? 3u : 2u) << k.scene;
  }
}

TEST(KernelIeee1788, Binary64ThroughBoxD) {
  std::map<std::string, Count> counts;
  const auto rows = read_rows<double>(std::string(CSG_IA_VECTORS_DIR) + "/binary64.tsv", counts);
  ASSERT_GT(rows.size(), 2000u);
  int failures = 0;
  const csg_interval_d zero{0, 0};
  for (const Row<double>& r : rows) {
    const csg_interval_d got = r.k->kernel->box_d({r.in[0].lo, r.in[0].hi}, {r.in[1].lo, r.in[1].hi}, zero, 0,
                                                  nullptr);
    tally(counts, r, I<double>{got.lo, got.hi}, failures);
  }
  report("binary64 rows through box_d", counts);
}

TEST(KernelIeee1788, Binary32ThroughBoxF) {
  std::map<std::string, Count> counts;
  const auto rows = read_rows<float>(std::string(CSG_IA_VECTORS_DIR) + "/binary32.tsv", counts);
  ASSERT_GT(rows.size(), 1000u);
  int failures = 0;
  const csg_interval_f zero{0, 0};
  for (const Row<float>& r : rows) {
    const csg_interval_f got = r.k->kernel->box_f({r.in[0].lo, r.in[0].hi}, {r.in[1].lo, r.in[1].hi}, zero, 0,
                                                  nullptr);
    tally(counts, r, I<float>{got.lo, got.hi}, failures);
  }
  report("binary32 rows through box_f", counts);
}

// The 8-lane calls, 8 rows of one kernel at a time (a short last group
// repeats its first row), lane by lane against the scalar call.
template <class T, class Call8, class Call1>
void lanes(const std::vector<Row<T>>& rows, Call8 call8, Call1 call1) {
  constexpr int kLanes = CSG_KERNEL_LANES;
  std::map<const OpKernel*, std::vector<const Row<T>*>> by_kernel;
  for (const Row<T>& r : rows) by_kernel[r.k].push_back(&r);
  int failures = 0, checked = 0;
  for (const auto& [k, list] : by_kernel) {
    for (std::size_t at = 0; at < list.size(); at += kLanes) {
      std::array<T, kLanes> xl{}, xh{}, yl{}, yh{}, zl{}, zh{}, lo{}, hi{};
      std::array<const Row<T>*, kLanes> lane{};
      for (int i = 0; i < kLanes; ++i) {
        const std::size_t j = at + static_cast<std::size_t>(i) < list.size() ? at + static_cast<std::size_t>(i) : at;
        lane[static_cast<std::size_t>(i)] = list[j];
        xl[static_cast<std::size_t>(i)] = list[j]->in[0].lo, xh[static_cast<std::size_t>(i)] = list[j]->in[0].hi;
        yl[static_cast<std::size_t>(i)] = list[j]->in[1].lo, yh[static_cast<std::size_t>(i)] = list[j]->in[1].hi;
      }
      call8(k->kernel, xl.data(), xh.data(), yl.data(), yh.data(), zl.data(), zh.data(), lo.data(), hi.data());
      for (std::size_t i = 0; i < kLanes; ++i) {
        const Row<T>& r = *lane[i];
        const I<T> one = call1(k->kernel, r), eight{lo[i], hi[i]};
        ++checked;
        const bool ok = same_box(one, eight) && ia::subset(r.want, eight);
        if (!ok && failures++ < 20)
          ADD_FAILURE() << k->scene << " lane " << i << ": " << r.line << "\n  8 lanes " << str(eight.lo, eight.hi)
                        << " scalar " << str(one.lo, one.hi);
      }
    }
  }
  EXPECT_EQ(failures, 0) << "of " << checked << " lanes";
}

TEST(KernelIeee1788, Binary64ThroughBox8D) {
  std::map<std::string, Count> counts;
  const auto rows = read_rows<double>(std::string(CSG_IA_VECTORS_DIR) + "/binary64.tsv", counts);
  lanes(
      rows,
      [](const csg_kernel* k, const double* xl, const double* xh, const double* yl, const double* yh, const double* zl,
         const double* zh, double* lo, double* hi) { k->box8_d(xl, xh, yl, yh, zl, zh, 0, nullptr, lo, hi); },
      [](const csg_kernel* k, const Row<double>& r) {
        const csg_interval_d g = k->box_d({r.in[0].lo, r.in[0].hi}, {r.in[1].lo, r.in[1].hi}, {0, 0}, 0, nullptr);
        return I<double>{g.lo, g.hi};
      });
}

TEST(KernelIeee1788, Binary32ThroughBox8F) {
  std::map<std::string, Count> counts;
  const auto rows = read_rows<float>(std::string(CSG_IA_VECTORS_DIR) + "/binary32.tsv", counts);
  lanes(
      rows,
      [](const csg_kernel* k, const float* xl, const float* xh, const float* yl, const float* yh, const float* zl,
         const float* zh, float* lo, float* hi) { k->box8_f(xl, xh, yl, yh, zl, zh, 0, nullptr, lo, hi); },
      [](const csg_kernel* k, const Row<float>& r) {
        const csg_interval_f g = k->box_f({r.in[0].lo, r.in[0].hi}, {r.in[1].lo, r.in[1].hi}, {0, 0}, 0, nullptr);
        return I<float>{g.lo, g.hi};
      });
}

}  // namespace
