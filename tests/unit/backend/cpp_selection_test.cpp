// The C++ backend emits only what the scene requires, sanitizes names and
// prefixes, and stamps the source hash (docs/kernel-abi.md).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "compiler/backend/cpp/cpp_backend.hpp"
#include "compiler/driver/driver.hpp"

namespace csg::backend::cpp {
namespace {

const char* kSphere = "scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;";

CppSources emit(const std::string& csg, const CppOptions& o = {}, const std::string& scene = "") {
  auto c = driver::compile_text("test.csg", csg, driver::CompileOptions{});
  EXPECT_TRUE(c->ok());
  if (!c->ok()) return {};
  const ir::Function* f = driver::select_scene(*c, scene);
  EXPECT_NE(f, nullptr);
  if (!f) return {};
  return emit_cpp(*c->module, *f, o, "k.hpp");
}

bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

TEST(CppSelection, SphereHasOnlyArithmetic) {
  const std::string s = emit(kSphere).source;
  for (const char* absent : {"elementary.hpp", "point_ops.hpp", "csg::point::", "ia::sin", "std::sin", "ia::pown",
                             "ia::div", "ia::select", "ia::min", "params[", "kParams", "condition_box_d(",
                             "material_point_d", "simd_elementary.hpp",
                             "enclose_d(t)", "enclose_f(t)"})
    EXPECT_FALSE(contains(s, absent)) << absent;
  for (const char* present : {"#include \"k.hpp\"", "ia::sqr(", "ia::add(", "ia::sub(", "dual::sqr(",
                              "double field_point_d(double x, double y, double z, [[maybe_unused]] double t, "
                              "[[maybe_unused]] const double* params)",
                              "extern \"C\" const csg_kernel* csg_kernel_main(void) { return &kKernel; }",
                              "#ifdef CSG_KERNEL_SHARED", "csg_kernel_entry(void) { return &kKernel; }"})
    EXPECT_TRUE(contains(s, present)) << present;
}

TEST(CppSelection, TranscendentalsAndParamsOnlyWhenUsed) {
  const CppSources k = emit("param r = 1 in [0.5, 2];\nscene main = x*x + y*y + z*z - r - 0.1*sin(t);");
  for (const char* present : {"elementary.hpp", "ia::sin(", "std::sin(", "dual::sin(", "params[0]",
                              "const csg_param_info kParams[] = {", "enclose_d(t)", "enclose_f(t)"})
    EXPECT_TRUE(contains(k.source, present)) << present;
  EXPECT_FALSE(contains(k.source, "ia::cos("));
}

TEST(CppSelection, PowersAndMinMaxUsePointOps) {
  const std::string s = emit("scene main = min(x^4 + y^4 + z^4 - 1, max(x, -y));").source;
  EXPECT_TRUE(contains(s, "#include \"csg/point_ops.hpp\""));
  EXPECT_TRUE(contains(s, "csg::point::pown(v")) << s;
  EXPECT_TRUE(contains(s, "ia::pown("));
  EXPECT_TRUE(contains(s, "csg::point::min("));
  EXPECT_TRUE(contains(s, "ia::max("));
}

TEST(CppSelection, PownSceneIncludesNoLibmCode) {
  const std::string s = emit("scene main = x^500 + y^500 + z^500 - 1;").source;
  EXPECT_TRUE(contains(s, "#include \"csg/interval/pown.hpp\"")) << s;
  EXPECT_TRUE(contains(s, "#include \"csg/interval/simd_pown.hpp\""));
  EXPECT_TRUE(contains(s, "ia::pown("));
  for (const char* absent : {"elementary.hpp", "ia::sin", "ia::exp", "std::sin"}) EXPECT_FALSE(contains(s, absent)) << absent;
  const std::string t = emit("scene main = x^500 + sin(y) - 1;").source;  // a libm op brings the full set
  EXPECT_TRUE(contains(t, "#include \"csg/interval/simd_elementary.hpp\""));
  EXPECT_FALSE(contains(t, "#include \"csg/interval/pown.hpp\""));
}

TEST(CppSelection, MaterialCodeOnlyWithMaterials) {
  const std::string painted = emit("import primitives;\nlet red = material(color: vec3(1, 0, 0));\n"
                                   "scene main = paint(sphere(r: 1), red) | sphere(r: 1, center: vec3(1, 0, 0));")
                                  .source;
  EXPECT_TRUE(contains(painted, "double material_point_d("));
  EXPECT_TRUE(contains(painted, "{\"red\", {0x1p+0, 0x0p+0, 0x0p+0}"));
  EXPECT_TRUE(contains(emit(kSphere).source, "out[i] = 0x0p+0;"));
}

TEST(CppSelection, ConditionScenesHaveConditionBox) {
  const std::string cond = emit("scene main = (0 in x*x + y*y + z*z - 1) and (x < 0);").source;
  EXPECT_TRUE(contains(cond, "csg_tri condition_box_d("));
  EXPECT_TRUE(contains(cond, "surface_point_d("));
  EXPECT_FALSE(contains(emit(kSphere).source, "surface_point_d("));
}

TEST(CppSelection, PrefixAndSanitizedSymbols) {
  CppOptions o;
  o.prefix = "my_kernel2";
  const CppSources k = emit(kSphere, o);
  EXPECT_TRUE(contains(k.header, "const csg_kernel* csg_kernel_my_kernel2(void);"));
  EXPECT_TRUE(contains(k.source, "csg_kernel_my_kernel2(void) { return &kKernel; }"));
  EXPECT_FALSE(contains(k.source, "csg_kernel_main"));
  ir::Function f;
  f.name = "a-b.c";
  EXPECT_EQ(kernel_symbol(f, {}), "csg_kernel_a_b_c");
  EXPECT_EQ(kernel_symbol(f, o), "csg_kernel_my_kernel2");
}

TEST(CppSelection, SourceHashIsOverTheTextWithoutItsLine) {
  const std::string s = emit(kSphere).source;
  const std::string marker = "constexpr std::uint64_t kSourceHash = ";
  const std::size_t at = s.find(marker);
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = s.find('\n', at);
  const std::uint64_t stated = std::stoull(s.substr(at + marker.size(), end - at - marker.size()), nullptr, 16);
  std::string rest = s;
  rest.erase(at, end + 1 - at);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : rest) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  EXPECT_EQ(stated, h);
  EXPECT_NE(emit("scene main = x*x + y*y + z*z - 2;").source, s);
}

TEST(CppSelection, EmissionIsDeterministic) {
  const std::string a = emit("param r = 1 in [0.5, 2];\nscene main = x*x + y*y + z*z - r - 0.1*sin(t);").source;
  const std::string b = emit("param r = 1 in [0.5, 2];\nscene main = x*x + y*y + z*z - r - 0.1*sin(t);").source;
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace csg::backend::cpp
