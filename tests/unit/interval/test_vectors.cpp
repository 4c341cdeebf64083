// IEEE 1788 (ITF1788) vectors: for every row of an op we implement, our
// result must contain the expected (tightest) `out`, in binary64 and binary32.
// Prints how many rows are also tight and asserts those counts never drop
// (kTight*). A missing vector directory, or a row of one of our ops that does
// not parse, fails.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ia_test_support.hpp"
#include "ia_vector_rows.hpp"

#ifndef CSG_IA_VECTORS_DIR
#error "CSG_IA_VECTORS_DIR must name the tests/data/ia-vectors directory"
#endif

namespace {

namespace ia = csg::ia;
using ia_test::str;

using ia_test::Arg;
using ia_test::to_interval;

template <class T> using I = ia::Interval<T>;
template <class T> using Fn = std::function<I<T>(const std::vector<Arg>&)>;

template <class T> std::map<std::string, Fn<T>> ops() {
  using V = const std::vector<Arg>&;
  auto x = [](V a, std::size_t i) { return to_interval<T>(a[i]); };
  std::map<std::string, Fn<T>> m;
  m["pos"] = [=](V a) { return x(a, 0); };
  m["neg"] = [=](V a) { return ia::neg(x(a, 0)); };
  m["add"] = [=](V a) { return ia::add(x(a, 0), x(a, 1)); };
  m["sub"] = [=](V a) { return ia::sub(x(a, 0), x(a, 1)); };
  m["mul"] = [=](V a) { return ia::mul(x(a, 0), x(a, 1)); };
  m["div"] = [=](V a) { return ia::div(x(a, 0), x(a, 1)); };
  m["recip"] = [=](V a) { return ia::recip(x(a, 0)); };
  m["sqr"] = [=](V a) { return ia::sqr(x(a, 0)); };
  m["sqrt"] = [=](V a) { return ia::sqrt(x(a, 0)); };
  m["pown"] = [=](V a) { return ia::pown(x(a, 0), a[1].n); };
  m["pow"] = [=](V a) { return ia::pow(x(a, 0), x(a, 1)); };
  m["exp"] = [=](V a) { return ia::exp(x(a, 0)); };
  m["log"] = [=](V a) { return ia::log(x(a, 0)); };
  m["sin"] = [=](V a) { return ia::sin(x(a, 0)); };
  m["cos"] = [=](V a) { return ia::cos(x(a, 0)); };
  m["tan"] = [=](V a) { return ia::tan(x(a, 0)); };
  m["atan2"] = [=](V a) { return ia::atan2(x(a, 0), x(a, 1)); };
  m["abs"] = [=](V a) { return ia::abs(x(a, 0)); };
  m["sign"] = [=](V a) { return ia::sign(x(a, 0)); };
  m["min"] = [=](V a) { return ia::min(x(a, 0), x(a, 1)); };
  m["max"] = [=](V a) { return ia::max(x(a, 0), x(a, 1)); };
  m["floor"] = [=](V a) { return ia::floor(x(a, 0)); };
  m["ceil"] = [=](V a) { return ia::ceil(x(a, 0)); };
  m["asin"] = [=](V a) { return ia::asin(x(a, 0)); };
  m["acos"] = [=](V a) { return ia::acos(x(a, 0)); };
  m["atan"] = [=](V a) { return ia::atan(x(a, 0)); };
  m["sinh"] = [=](V a) { return ia::sinh(x(a, 0)); };
  m["cosh"] = [=](V a) { return ia::cosh(x(a, 0)); };
  m["tanh"] = [=](V a) { return ia::tanh(x(a, 0)); };
  m["trunc"] = [=](V a) { return ia::trunc(x(a, 0)); };
  m["log10"] = [=](V a) { return ia::log10(x(a, 0)); };
  m["intersection"] = [=](V a) { return ia::intersect(x(a, 0), x(a, 1)); };
  m["convexHull"] = [=](V a) { return ia::hull(x(a, 0), x(a, 1)); };
  return m;
}

struct Count {
  int rows = 0, contained = 0, tight = 0;
};

template <class T> std::map<std::string, Count> run_file(const std::string& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << "cannot open " << file << " (the vendored tests/data/ia-vectors)";
  const auto table = ops<T>();
  std::map<std::string, Count> counts;
  std::string line;
  bool header = false;
  int failures = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      EXPECT_EQ(line.rfind("op\tnin\tin1", 0), 0u) << "unexpected header: " << line;
      continue;
    }
    const std::vector<std::string> col = ia_test::columns(line);
    const auto it = col.empty() ? table.end() : table.find(col[0]);
    if (it == table.end()) continue;  // an op we do not implement
    std::vector<Arg> args;
    Arg out;
    if (!ia_test::parse_row(col, args, out)) {
      ADD_FAILURE() << file << ": a row of " << col[0] << " that does not parse: " << line;
      continue;
    }
    const I<T> want = to_interval<T>(out);
    const I<T> got = it->second(args);
    Count& c = counts[col[0]];
    ++c.rows;
    if (ia::subset(want, got)) {
      ++c.contained;
    } else if (failures++ < 20) {
      ADD_FAILURE() << file << ": " << line << "\n  got " << str(got) << " want " << str(want);
    }
    if (want == got) ++c.tight;
  }
  return counts;
}

void report(const char* title, const std::map<std::string, Count>& c) {
  std::printf("\n%s\n| op | rows | contained | tight |\n|---|---:|---:|---:|\n", title);
  Count total;
  for (const auto& [op, n] : c) {
    std::printf("| %s | %d | %d | %d (%.0f%%) |\n", op.c_str(), n.rows, n.contained, n.tight,
                100.0 * n.tight / (n.rows > 0 ? n.rows : 1));
    total.rows += n.rows;
    total.contained += n.contained;
    total.tight += n.tight;
  }
  std::printf("| **all** | %d | %d | %d (%.0f%%) |\n", total.rows, total.contained, total.tight,
              100.0 * total.tight / (total.rows > 0 ? total.rows : 1));
}

// Rows and tight results per op, as measured when this table was last
// updated: rows must match (a lost row is a lost check) and tight results
// may only grow. Raise the numbers when an op gets tighter.
using Expected = std::map<std::string, std::pair<int, int>>;
const Expected kTight64 = {
    {"abs", {20, 20}},    {"add", {36, 16}},        {"atan2", {376, 221}},     {"ceil", {29, 29}},
    {"convexHull", {10, 10}}, {"cos", {55, 18}},    {"div", {346, 288}},       {"exp", {21, 7}},
    {"floor", {25, 25}},  {"intersection", {10, 10}}, {"log", {24, 10}},       {"max", {19, 19}},
    {"min", {19, 19}},    {"mul", {121, 85}},       {"neg", {14, 14}},         {"pos", {14, 14}},
    {"pow", {1428, 1106}}, {"pown", {174, 116}},    {"recip", {26, 19}},       {"sign", {18, 18}},
    {"sin", {55, 26}},    {"sqr", {16, 5}},         {"sqrt", {17, 6}},         {"sub", {36, 16}},
    {"tan", {66, 46}},
    {"asin", {23, 15}},   {"acos", {23, 9}},        {"atan", {15, 11}},        {"sinh", {16, 11}},
    {"cosh", {16, 11}},   {"tanh", {16, 11}},       {"trunc", {25, 25}},       {"log10", {22, 10}}};
const Expected kTight32 = {
    {"abs", {4, 4}},      {"add", {25, 15}},        {"atan2", {275, 191}},     {"ceil", {4, 4}},
    {"convexHull", {6, 6}}, {"cos", {12, 12}},      {"div", {343, 282}},       {"exp", {7, 7}},
    {"floor", {4, 4}},    {"intersection", {8, 8}}, {"log", {10, 10}},         {"max", {19, 19}},
    {"min", {19, 19}},    {"mul", {115, 81}},       {"neg", {14, 14}},         {"pos", {14, 14}},
    {"pow", {662, 649}},  {"pown", {97, 95}},       {"recip", {25, 19}},       {"sign", {18, 18}},
    {"sin", {12, 12}},    {"sqr", {10, 2}},         {"sqrt", {13, 4}},         {"sub", {25, 15}},
    {"tan", {16, 16}},
    {"asin", {17, 17}},   {"acos", {17, 17}},       {"atan", {11, 11}},        {"sinh", {11, 11}},
    {"cosh", {11, 11}},   {"tanh", {11, 11}},       {"trunc", {4, 4}},         {"log10", {10, 10}}};

template <class T> void run(const char* file, const char* title, const Expected& expected) {
  const std::string path = std::string(CSG_IA_VECTORS_DIR) + "/" + file;
  const auto counts = run_file<T>(path);
  report(title, counts);
  for (const auto& [op, n] : counts) {
    EXPECT_EQ(n.contained, n.rows) << op;
    EXPECT_TRUE(expected.count(op)) << op << ": not in the expected table";
  }
  for (const auto& [op, want] : expected) {
    const auto it = counts.find(op);
    const Count n = it == counts.end() ? Count{} : it->second;
    EXPECT_EQ(n.rows, want.first) << op << ": rows";
    EXPECT_GE(n.tight, want.second) << op << ": fewer tight results than before";
    if (n.tight > want.second) std::printf("note: %s is tight on %d rows now (table says %d)\n", op.c_str(), n.tight, want.second);
  }
}

TEST(Ieee1788Vectors, Binary64) { run<double>("binary64.tsv", "binary64 (Intervald)", kTight64); }
TEST(Ieee1788Vectors, Binary32) { run<float>("binary32.tsv", "binary32 (Intervalf)", kTight32); }

}  // namespace
