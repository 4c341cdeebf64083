// The kernel build machinery (compiler/kernel_build) on the hand-written
// fixture, compiled as C++ by the system compiler into a private cache.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "compiler/kernel_build/kernel_cache.hpp"
#include "compiler/support/internal_error.hpp"
#include "runtime/render/kernel/kernel_field.hpp"

namespace csg::kbuild {
namespace {
namespace fs = std::filesystem;

// The C fixture as a C++ translation unit: its entry points keep C names.
KernelSource fixture_source() {
  return {"kernel.hpp", "// no declarations\n",
          "#include \"kernel.hpp\"\n#include \"csg/kernel.h\"\n"
          "extern \"C\" const csg_kernel* csg_kernel_entry(void);\n"
          "extern \"C\" const csg_kernel* csg_kernel_fixture_sphere(void);\n"
          "#include \"" CSG_FIXTURE_C "\"\n"};
}

class KernelBuild : public ::testing::Test {
 protected:
  void SetUp() override {
    cache_ = fs::temp_directory_path() / ("csg kernel'build " + std::to_string(::getpid()));
    fs::remove_all(cache_);
  }
  void TearDown() override { fs::remove_all(cache_); }
  fs::path cache_;
};

TEST_F(KernelBuild, CompilesOnceThenHitsTheCache) {
  const Toolchain tc = find_toolchain();
  const CachedKernel first = build_cached(fixture_source(), OutputKind::SharedObject, tc, cache_.string());
  EXPECT_TRUE(first.compiled);
  auto k = render::Kernel::load(first.path);
  EXPECT_EQ(render::kernel_field(k)->point(1, 1, 1), 2);
  const CachedKernel second = build_cached(fixture_source(), OutputKind::SharedObject, tc, cache_.string());
  EXPECT_FALSE(second.compiled);
  EXPECT_EQ(second.path, first.path);
  // Another source, kind or compiler identity is another entry.
  KernelSource other = fixture_source();
  other.source += "// changed\n";
  EXPECT_TRUE(build_cached(other, OutputKind::SharedObject, tc, cache_.string()).compiled);
  EXPECT_TRUE(build_cached(fixture_source(), OutputKind::Object, tc, cache_.string()).compiled);
  Toolchain renamed = tc;
  renamed.identity += " another version";
  EXPECT_TRUE(build_cached(fixture_source(), OutputKind::SharedObject, renamed, cache_.string()).compiled);
}

TEST_F(KernelBuild, ArchiveAndAtomicCopy) {
  Toolchain tc = find_toolchain();
  tc.ar = find_ar();
  const CachedKernel a = build_cached(fixture_source(), OutputKind::Archive, tc, cache_.string());
  std::ifstream in(a.path, std::ios::binary);
  std::string magic(8, '\0');
  in.read(magic.data(), 8);
  EXPECT_EQ(magic, "!<arch>\n");
  const fs::path out = cache_ / "out dir \"q\"" / "k.a";
  fs::create_directories(out.parent_path());
  copy_atomically(a.path, out.string());
  EXPECT_EQ(fs::file_size(out), fs::file_size(a.path));
  EXPECT_THROW(copy_atomically(a.path, (cache_ / "missing" / "k.a").string()), BuildError);
}

TEST_F(KernelBuild, CompilerFailureIsAnInternalErrorWithALog) {
  const Toolchain tc = find_toolchain();
  KernelSource bad = fixture_source();
  bad.source = "int broken( {\n";
  try {
    build_cached(bad, OutputKind::SharedObject, tc, cache_.string());
    FAIL() << "a broken source built";
  } catch (const InternalError& e) {
    const std::string msg = e.what();
    const std::string marker = "its output is in ";
    const auto at = msg.find(marker);
    ASSERT_NE(at, std::string::npos) << msg;
    std::ifstream log(msg.substr(at + marker.size()));
    std::stringstream text;
    text << log.rdbuf();
    EXPECT_NE(text.str().find("error"), std::string::npos) << text.str();
  }
}

TEST(KernelToolchain, MissingCompilerNamesWhatItLookedFor) {
  const char* old = std::getenv("CXX");
  const std::string saved = old ? old : "";
  ::setenv("CXX", "no-such-compiler-xyz", 1);
  try {
    find_toolchain();
    ADD_FAILURE() << "found a compiler that does not exist";
  } catch (const BuildError& e) {
    EXPECT_NE(std::string(e.what()).find("CXX='no-such-compiler-xyz'"), std::string::npos) << e.what();
  }
  if (old) ::setenv("CXX", saved.c_str(), 1);
  else ::unsetenv("CXX");
}

TEST(KernelToolchain, OutputKindBySuffix) {
  EXPECT_EQ(output_kind("a/k.so"), OutputKind::SharedObject);
  EXPECT_EQ(output_kind("k.o"), OutputKind::Object);
  EXPECT_EQ(output_kind("k.a"), OutputKind::Archive);
  EXPECT_FALSE(output_kind("k.dylib"));
  EXPECT_FALSE(output_kind("k"));
  EXPECT_FALSE(output_kind(".so"));
}

}  // namespace
}  // namespace csg::kbuild
