// The models of tests/data/vm through the driver (read, optimized): each
// compiles, and its field agrees at random points with an evaluation of the
// .vm text line by line written here, with fidget's meaning of each opcode.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "compiler/ir/interpreter.hpp"

namespace csg::vm {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The text as (name, opcode, args) lines, then a straight-line evaluation in double.
struct Line {
  std::string name, op, a, b;
};
std::vector<Line> lines_of(const std::string& text) {
  std::vector<Line> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream ws(line);
    Line l;
    if (!(ws >> l.name) || l.name[0] == '#') continue;
    ws >> l.op >> l.a >> l.b;
    out.push_back(l);
  }
  return out;
}

double evaluate_text(const std::vector<Line>& lines, double x, double y, double z) {
  std::unordered_map<std::string, double> v;
  double last = 0;
  for (const Line& l : lines) {
    const std::string& op = l.op;
    double r = 0;
    if (op == "var-x") r = x;
    else if (op == "var-y") r = y;
    else if (op == "var-z") r = z;
    else if (op == "const") r = std::stod(l.a);
    else {
      const double p = v.at(l.a), q = l.b.empty() ? 0 : v.at(l.b);
      if (op == "add") r = p + q;
      else if (op == "sub") r = p - q;
      else if (op == "mul") r = p * q;
      else if (op == "div") r = p / q;
      else if (op == "min") r = std::fmin(p, q);
      else if (op == "max") r = std::fmax(p, q);
      else if (op == "neg") r = -p;
      else if (op == "square") r = p * p;
      else if (op == "sqrt") r = std::sqrt(p);
      else if (op == "abs") r = std::fabs(p);
      else if (op == "exp") r = std::exp(p);
      else if (op == "ln") r = std::log(p);
      else if (op == "sin") r = std::sin(p);
      else if (op == "cos") r = std::cos(p);
      else if (op == "atan2") r = std::atan2(p, q);
      else if (op == "compare") r = std::isnan(p) || std::isnan(q) ? NAN : p < q ? -1 : p > q ? 1 : 0;
      else if (op == "mod") {
        r = std::fmod(p, q);
        if (r < 0) r += std::fabs(q);
      } else ADD_FAILURE() << "opcode " << op;
    }
    v[l.name] = r;
    last = r;
  }
  return last;
}

class VmModel : public ::testing::TestWithParam<const char*> {};

TEST_P(VmModel, CompilesAndAgreesWithTheTextAtRandomPoints) {
  const std::string path = std::string(CSG_VM_DATA_DIR) + "/" + GetParam();
  auto c = driver::compile_file(path, driver::CompileOptions{});
  std::ostringstream errors;
  c->diags.print(errors);
  ASSERT_TRUE(c->ok()) << errors.str();
  const ir::Function* f = driver::select_scene(*c, "");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->name, "main");
  const std::vector<Line> text = lines_of(slurp(path));
  ir::PointEvaluator<double> ev(*f);
  ir::BoxEvaluator<double> box(*f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int inside = 0;
  for (int k = 0; k < 200; ++k) {
    // The corners first (the tanglecube is inside only there), then random points.
    const bool corner = k < 8;
    const double x = corner ? (k & 1 ? 0.99 : -0.99) : u(rng), y = corner ? (k & 2 ? 0.99 : -0.99) : u(rng),
                 z = corner ? (k & 4 ? 0.99 : -0.99) : u(rng);
    const double want = evaluate_text(text, x, y, z);
    const double got = ev.eval(x, y, z, 0, {}).field;
    EXPECT_NEAR(got, want, 1e-9 * (1 + std::fabs(want))) << GetParam() << " at " << x << "," << y << "," << z;
    inside += want < 0;
    // The enclosure over a small box around the point holds the point's value.
    using I = ia::Interval<double>;
    const I b = box.eval(I{x - 1e-3, x + 1e-3}, I{y - 1e-3, y + 1e-3}, I{z - 1e-3, z + 1e-3}, 0.0, {});
    EXPECT_TRUE(b.contains(want)) << GetParam() << " [" << b.lo << ", " << b.hi << "] misses " << want;
  }
  EXPECT_GT(inside, 0) << "some random points are inside";
  EXPECT_LT(inside, 200) << "and some outside";
}

INSTANTIATE_TEST_SUITE_P(Models, VmModel,
                         ::testing::Values("prospero.vm", "colonnade.vm", "column.vm", "tanglecube.vm", "hi.vm",
                                           "quarter.vm"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           std::string s = p.param;
                           return s.substr(0, s.size() - 3);
                         });

}  // namespace
}  // namespace csg::vm
