// The loader under a sandbox (ReadOptions::sandbox_dir) and the file checks
// that hold with or without one: regular files only, a size limit.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sys/stat.h>

#include "compiler/frontend/loader.hpp"
#include "tests/unit/frontend/test_util.hpp"

namespace csg::fe {
namespace {

namespace fs = std::filesystem;

// What a refused file holds; no diagnostic may quote it.
constexpr const char* kSecret = "TOPSECRET_first_token";

class SandboxTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("csg_sandbox_test_" + std::to_string(rd()));
    box_ = dir_ / "box";
    fs::create_directories(box_);
    write(dir_ / "secret.csg", std::string(kSecret) + " = 1;\n");
    write(dir_ / "outside/x.csg", std::string(kSecret) + "\n");
    options_.sandbox_dir = box_.string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  static void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
  }
  void write_main(const std::string& text) { write(box_ / "main.csg", text); }
  std::optional<Program> load(const fs::path& main) {
    return load_program(main.string(), sources_, diags_, options_);
  }
  std::optional<Program> load_main() { return load(box_ / "main.csg"); }
  std::string errors() const { return test::printed(diags_); }
  std::vector<DiagKind> kinds() const { return test::kinds_of(diags_); }
  void expect_refused(DiagKind kind) {
    EXPECT_EQ(kinds(), std::vector<DiagKind>{kind}) << errors();
    EXPECT_EQ(errors().find(kSecret), std::string::npos) << errors();
  }

  fs::path dir_, box_;
  ReadOptions options_;
  SourceManager sources_;
  DiagEngine diags_{sources_};
};

TEST_F(SandboxTest, FilesInsideLoad) {
  write_main("import \"lib/a.csg\";\nimport primitives;\nscene main = 1;\n");
  write(box_ / "lib/a.csg", "import \"../b.csg\";\nlet a = 1;\n");
  write(box_ / "b.csg", "let b = 2;\n");
  auto p = load_main();
  ASSERT_TRUE(p.has_value());
  EXPECT_FALSE(diags_.has_errors()) << errors();
  EXPECT_GE(p->modules.size(), 4u);  // b, a, primitives (and what it imports), main
}

TEST_F(SandboxTest, MainFileOutsideIsRefused) {
  auto p = load(dir_ / "secret.csg");
  EXPECT_FALSE(p.has_value());
  expect_refused(DiagKind::OutsideSandbox);
  std::string main = (dir_ / "secret.csg").string();
  EXPECT_EQ(errors().rfind(main + ":1:1: error: cannot open file '" + main +
                               "': it resolves outside the sandbox directory [outside-sandbox]",
                           0),
            0u)
      << errors();
}

TEST_F(SandboxTest, DotDotOutIsRefused) {
  write_main("import \"../secret.csg\";\nscene main = 1;\n");
  load_main();
  expect_refused(DiagKind::OutsideSandbox);
  EXPECT_NE(errors().find("main.csg:1:8: error: cannot open imported file '../secret.csg'"), std::string::npos)
      << errors();
}

TEST_F(SandboxTest, DotDotThatStaysInsideLoads) {
  write_main("import \"sub/../lib.csg\";\nscene main = 1;\n");
  fs::create_directories(box_ / "sub");
  write(box_ / "lib.csg", "let a = 1;\n");
  load_main();
  EXPECT_FALSE(diags_.has_errors()) << errors();
}

TEST_F(SandboxTest, AbsoluteImports) {
  write(box_ / "lib.csg", "let a = 1;\n");
  write_main("import \"" + (box_ / "lib.csg").string() + "\";\nimport \"" + (dir_ / "secret.csg").string() +
             "\";\nscene main = 1;\n");
  load_main();
  expect_refused(DiagKind::OutsideSandbox);  // only the second
  EXPECT_NE(errors().find("main.csg:2:8:"), std::string::npos) << errors();
}

TEST_F(SandboxTest, SymlinkPointingOutIsRefused) {
  fs::create_symlink(dir_ / "secret.csg", box_ / "link.csg");
  write_main("import \"link.csg\";\nscene main = 1;\n");
  load_main();
  expect_refused(DiagKind::OutsideSandbox);
}

TEST_F(SandboxTest, SymlinkedDirectoryPointingOutIsRefused) {
  fs::create_directory_symlink(dir_ / "outside", box_ / "d");
  write_main("import \"d/x.csg\";\nscene main = 1;\n");
  load_main();
  expect_refused(DiagKind::OutsideSandbox);
}

TEST_F(SandboxTest, RelativeSymlinkOutIsRefused) {
  fs::create_directories(box_ / "sub");
  fs::create_symlink("../../secret.csg", box_ / "sub/link.csg");
  write_main("import \"sub/link.csg\";\nscene main = 1;\n");
  load_main();
  expect_refused(DiagKind::OutsideSandbox);
}

TEST_F(SandboxTest, SymlinkInsideLoads) {
  write(box_ / "lib/real.csg", "let a = 1;\n");
  fs::create_symlink("lib/real.csg", box_ / "alias.csg");
  write_main("import \"alias.csg\";\nimport \"lib/real.csg\";\nscene main = 1;\n");
  auto p = load_main();
  ASSERT_TRUE(p.has_value());
  EXPECT_FALSE(diags_.has_errors()) << errors();
  EXPECT_EQ(p->modules.size(), 2u);  // one file under two names loads once
}

TEST_F(SandboxTest, SymlinkedSandboxDirectory) {
  write_main("import \"lib.csg\";\nscene main = 1;\n");
  write(box_ / "lib.csg", "let a = 1;\n");
  fs::create_directory_symlink(box_, dir_ / "box_link");
  options_.sandbox_dir = (dir_ / "box_link").string();
  load(dir_ / "box_link/main.csg");
  load(box_ / "main.csg");  // the real path is inside too
  EXPECT_FALSE(diags_.has_errors()) << errors();
  load(dir_ / "box_link/../secret.csg");  // .. of the symlink's target: dir_/secret.csg
  expect_refused(DiagKind::OutsideSandbox);
}

TEST_F(SandboxTest, DanglingSymlinksDoNotRevealWhatExistsOutside) {
  fs::create_symlink(dir_ / "no/such/file.csg", box_ / "ghost.csg");
  fs::create_symlink(box_ / "missing.csg", box_ / "ghost_inside.csg");
  write_main("import \"ghost.csg\";\nimport \"ghost_inside.csg\";\nscene main = 1;\n");
  load_main();
  EXPECT_EQ(kinds(), (std::vector<DiagKind>{DiagKind::OutsideSandbox, DiagKind::FileNotFound})) << errors();
}

TEST_F(SandboxTest, VanishedFile) {
  write(box_ / "lib.csg", "let a = 1;\n");
  write_main("import \"lib.csg\";\nscene main = 1;\n");
  fs::remove(box_ / "lib.csg");
  load_main();
  EXPECT_EQ(kinds(), std::vector<DiagKind>{DiagKind::FileNotFound}) << errors();
  EXPECT_NE(errors().find("no such file"), std::string::npos) << errors();
}

TEST_F(SandboxTest, SymlinkLoop) {
  fs::create_symlink(box_ / "b.csg", box_ / "a.csg");
  fs::create_symlink(box_ / "a.csg", box_ / "b.csg");
  write_main("import \"a.csg\";\nscene main = 1;\n");
  load_main();
  EXPECT_EQ(kinds(), std::vector<DiagKind>{DiagKind::FileNotFound}) << errors();
  EXPECT_NE(errors().find("too many levels of symbolic links"), std::string::npos) << errors();
}

TEST_F(SandboxTest, DirectoryNamedAsFile) {
  fs::create_directories(box_ / "d.csg");
  write_main("import \"d.csg\";\nscene main = 1;\n");
  load_main();
  EXPECT_EQ(kinds(), std::vector<DiagKind>{DiagKind::NotARegularFile}) << errors();
  EXPECT_NE(errors().find("it is a directory"), std::string::npos) << errors();
}

TEST_F(SandboxTest, DevZeroIsRefusedWithAndWithoutSandbox) {
  fs::create_symlink("/dev/zero", box_ / "zero.csg");
  write_main("import \"zero.csg\";\nscene main = 1;\n");
  load_main();
  EXPECT_EQ(kinds(), std::vector<DiagKind>{DiagKind::OutsideSandbox}) << errors();
  SourceManager sources;
  DiagEngine diags{sources};
  EXPECT_FALSE(load_program("/dev/zero", sources, diags).has_value());
  ASSERT_EQ(diags.diagnostics().size(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].kind, DiagKind::NotARegularFile);
}

TEST_F(SandboxTest, FifoDoesNotHang) {
  ASSERT_EQ(::mkfifo((box_ / "pipe.csg").c_str(), 0600), 0);
  write_main("import \"pipe.csg\";\nscene main = 1;\n");
  auto start = std::chrono::steady_clock::now();
  load_main();  // no writer: a blocking open would wait forever
  EXPECT_EQ(kinds(), std::vector<DiagKind>{DiagKind::NotARegularFile}) << errors();
  SourceManager sources;
  DiagEngine diags{sources};
  EXPECT_FALSE(load_program((box_ / "pipe.csg").string(), sources, diags).has_value());
  ASSERT_EQ(diags.diagnostics().size(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].kind, DiagKind::NotARegularFile);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

TEST_F(SandboxTest, SizeLimit) {
  options_.max_bytes = 100;
  write(box_ / "exact.csg", std::string(99, ' ') + "\n");
  write(box_ / "over.csg", std::string(100, ' ') + "\n");
  write_main("import \"exact.csg\";\nimport \"over.csg\";\nscene main = 1;\n");
  load_main();
  EXPECT_EQ(kinds(), std::vector<DiagKind>{DiagKind::FileTooLarge}) << errors();
  EXPECT_NE(errors().find("main.csg:2:8:"), std::string::npos) << errors();
  EXPECT_NE(errors().find("larger than the limit of 100 bytes"), std::string::npos) << errors();
}

TEST_F(SandboxTest, DefaultSizeLimitWithoutSandbox) {
  fs::path big = dir_ / "big.csg";
  write(big, "");
  fs::resize_file(big, kDefaultMaxSourceBytes + 1);  // sparse: nothing is written or read
  SourceManager sources;
  DiagEngine diags{sources};
  EXPECT_FALSE(load_program(big.string(), sources, diags).has_value());
  ASSERT_EQ(diags.diagnostics().size(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].kind, DiagKind::FileTooLarge);
  EXPECT_NE(diags.diagnostics()[0].message.find("64 MiB"), std::string::npos);
}

TEST_F(SandboxTest, MainTextImportsAreSandboxedToo) {
  load_program_text((box_ / "m.csg").string(), "import \"../secret.csg\";\n", sources_, diags_, options_);
  expect_refused(DiagKind::OutsideSandbox);
}

TEST_F(SandboxTest, MissingSandboxDirectory) {
  write_main("scene main = 1;\n");
  options_.sandbox_dir = (dir_ / "no_such_dir").string();
  EXPECT_FALSE(load_main().has_value());
  EXPECT_EQ(kinds(), std::vector<DiagKind>{DiagKind::OutsideSandbox}) << errors();
  EXPECT_NE(errors().find("is not a directory"), std::string::npos) << errors();
}

}  // namespace
}  // namespace csg::fe
