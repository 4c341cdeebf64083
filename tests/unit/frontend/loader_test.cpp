#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "compiler/frontend/loader.hpp"
#include "tests/unit/frontend/test_util.hpp"

namespace csg::fe {
namespace {

namespace fs = std::filesystem;

class LoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("csg_loader_test_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& rel, const std::string& text) {
    fs::path p = dir_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
  }
  std::optional<Program> load(const std::string& rel) { return load_program((dir_ / rel).string(), sources_, diags_); }
  std::string errors() const { return test::printed(diags_); }
  std::vector<DiagKind> kinds() const { return test::kinds_of(diags_); }

  fs::path dir_;
  SourceManager sources_;
  DiagEngine diags_{sources_};
};

TEST_F(LoaderTest, RelativeImportsLoadOnceInOrder) {
  write("main.csg", "import \"lib/a.csg\";\nimport \"lib/b.csg\";\nscene main = 1;\n");
  write("lib/a.csg", "import \"b.csg\";\nlet a = 1;\n");
  write("lib/b.csg", "let b = 2;\n");
  auto p = load("main.csg");
  ASSERT_TRUE(p.has_value());
  ASSERT_FALSE(diags_.has_errors()) << errors();
  ASSERT_EQ(p->modules.size(), 3u);  // b once, then a, then main
  EXPECT_EQ(sources_.file(p->modules[0].file).name(), (dir_ / "lib/b.csg").string());
  EXPECT_EQ(sources_.file(p->modules[2].file).name(), (dir_ / "main.csg").string());
  EXPECT_EQ(p->imports[0], std::vector<std::size_t>{});
  EXPECT_EQ(p->imports[1], std::vector<std::size_t>{0});
  EXPECT_EQ(p->imports[2], (std::vector<std::size_t>{1, 0}));
}

TEST_F(LoaderTest, MissingMainFile) {
  auto p = load("nope.csg");
  EXPECT_FALSE(p.has_value());
  ASSERT_EQ(kinds(), std::vector<DiagKind>{DiagKind::FileNotFound});
}

TEST_F(LoaderTest, MissingImport) {
  write("main.csg", "import \"gone.csg\";\n");
  auto p = load("main.csg");
  ASSERT_TRUE(p.has_value());
  ASSERT_EQ(kinds(), std::vector<DiagKind>{DiagKind::FileNotFound});
  EXPECT_NE(errors().find("main.csg:1:8: error: cannot open imported file 'gone.csg'"), std::string::npos) << errors();
}

TEST_F(LoaderTest, ImportingADirectory) {
  write("d/x.csg", "");
  write("main.csg", "import \"d\";\n");
  load("main.csg");
  ASSERT_EQ(kinds(), std::vector<DiagKind>{DiagKind::NotARegularFile});
}

TEST_F(LoaderTest, CycleOfTwoFiles) {
  write("a.csg", "import \"b.csg\";\nscene main = 1;\n");
  write("b.csg", "import \"a.csg\";\n");
  auto p = load("a.csg");
  ASSERT_TRUE(p.has_value());
  ASSERT_EQ(kinds(), std::vector<DiagKind>{DiagKind::ImportCycle}) << errors();
  const Diagnostic& d = diags_.diagnostics()[0];
  ASSERT_EQ(d.notes.size(), 1u);
  std::string a = (dir_ / "a.csg").string();
  std::string b = (dir_ / "b.csg").string();
  EXPECT_EQ(d.notes[0].message, "import chain: " + a + " -> " + b + " -> " + a);
}

TEST_F(LoaderTest, SelfImport) {
  write("a.csg", "import \"./a.csg\";\n");
  load("a.csg");
  ASSERT_EQ(kinds(), std::vector<DiagKind>{DiagKind::ImportCycle}) << errors();
}

TEST_F(LoaderTest, ErrorsInImportedFilesNameThatFile) {
  write("main.csg", "import \"bad.csg\";\n");
  write("bad.csg", "let = 1;\n");
  load("main.csg");
  ASSERT_EQ(diags_.error_count(), 1u);
  EXPECT_EQ(errors().rfind((dir_ / "bad.csg").string() + ":1:5: error:", 0), 0u) << errors();
}

TEST_F(LoaderTest, StdlibModules) {
  std::vector<std::string> names = stdlib_module_names();
  EXPECT_EQ(names, (std::vector<std::string>{"colour", "materials", "operators", "primitives", "repeat", "shapes2d", "transforms"}));
  auto p = load_program_text("m.csg", "import primitives;\nimport primitives;\nscene main = 1;\n", sources_, diags_);
  ASSERT_TRUE(p.has_value());
  EXPECT_FALSE(diags_.has_errors()) << errors();
  ASSERT_GE(p->modules.size(), 2u);
  EXPECT_EQ(p->imports.back().size(), 1u);  // deduplicated
  bool found = false;
  for (const Module& m : p->modules) found |= sources_.file(m.file).name() == "<stdlib>/primitives.csg";
  EXPECT_TRUE(found);
}

TEST_F(LoaderTest, UnknownModuleListsTheAvailableOnes) {
  load_program_text("m.csg", "import primitivs;\n", sources_, diags_);
  ASSERT_EQ(kinds(), std::vector<DiagKind>{DiagKind::UnknownModule});
  EXPECT_EQ(diags_.diagnostics()[0].message,
            "unknown module 'primitivs'; available modules: colour, materials, operators, primitives, repeat, shapes2d, transforms");
}

TEST_F(LoaderTest, LoadExpression) {
  auto p = load_expression("sphere(1) | x", sources_, diags_);
  ASSERT_TRUE(p.has_value());
  EXPECT_FALSE(diags_.has_errors()) << errors();
  const Module& main = p->modules.back();
  EXPECT_EQ(sources_.file(main.file).name(), "<expr>");
  std::size_t imports = 0;
  for (const Item& it : main.items) imports += std::holds_alternative<ImportItem>(it) ? 1u : 0u;
  EXPECT_EQ(imports, stdlib_module_names().size());
  ASSERT_TRUE(std::holds_alternative<SceneItem>(main.items.back()));
  EXPECT_EQ(std::get<SceneItem>(main.items.back()).name, "main");
  EXPECT_EQ(p->imports.back().size(), stdlib_module_names().size());
}

TEST_F(LoaderTest, LoadExpressionErrors) {
  load_expression("1 +", sources_, diags_);
  ASSERT_EQ(kinds(), std::vector<DiagKind>{DiagKind::ExpectedExpression});
  EXPECT_EQ(errors().rfind("<expr>:1:4: error:", 0), 0u) << errors();
}

}  // namespace
}  // namespace csg::fe
