// Whole programs: IR size with the full stdlib imported, and every example.
#include <sstream>

#include "compiler/frontend/loader.hpp"
#include "tests/support/example_files.hpp"
#include "tests/unit/lower/lower_helpers.hpp"

namespace csg::test {
namespace {

std::string all_stdlib_imports() {
  std::string s;
  for (const std::string& m : fe::stdlib_module_names()) s += "import " + m + ";\n";
  return s;
}

TEST(LowerSize, OneSphereFromTheWholeStdlib) {
  auto l = lower_text(all_stdlib_imports() + "scene main = sphere();");
  ASSERT_TRUE(l.ok()) << describe(*l.checked);
  // x y z, three powers, two adds, a constant and a sub, the material: 11.
  EXPECT_LT(l.scene().instrs.size(), 12u);
  EXPECT_TRUE(l.module->materials.size() == 1u);  // materials.csg's lets are not used
  EXPECT_TRUE(l.module->params.empty());
}

TEST(LowerSize, RepeatedUseIsShared) {
  auto l = lower_text(all_stdlib_imports() + "let s: shape = sphere();\nscene main = s | s & (s \\ -s);");
  ASSERT_TRUE(l.ok()) << describe(*l.checked);
  // The sphere (11 with its material), then neg, neg, max, max, min: min(s, s) is not folded here.
  EXPECT_LE(l.scene().instrs.size(), 16u);
}

TEST(LowerExamples, EveryExampleLowers) {
  const std::vector<std::string> files = example_files();
  ASSERT_GE(files.size(), 30u);
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    fe::SourceManager sources;
    fe::DiagEngine diags(sources);
    std::optional<fe::Program> program = fe::load_program(source_path(file), sources, diags);
    ASSERT_TRUE(program.has_value());
    std::ostringstream printed;
    if (!diags.has_errors()) {
      EXPECT_TRUE(fe::check_program(*program, diags));
    }
    std::optional<ir::Module> m;
    if (!diags.has_errors()) {
      EXPECT_NO_THROW(m = lower::lower_program(*program, diags));
    }
    diags.print(printed);
    EXPECT_FALSE(diags.has_errors()) << printed.str();
    if (!m) continue;
    EXPECT_FALSE(m->scenes.empty());
    // Every scene evaluates to a number (NaN allowed only off the surface).
    for (const ir::Function& f : m->scenes) {
      std::vector<double> params = ir::default_params(*m);
      EXPECT_NO_THROW(ir::eval_point<double>(f, 0.1, 0.2, 0.3, 0.0, params)) << f.name;
    }
  }
}

}  // namespace
}  // namespace csg::test
