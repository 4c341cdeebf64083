// The prelude sections: parsed from the embedded files, requirements known
// and earlier in emission order, and complete: a section calls only
// sections it (transitively) requires.
#include <map>

#include "compiler/backend/glsl/prelude.hpp"
#include "tests/unit/backend/glsl_test_util.hpp"

namespace csg::backend::glsl {
namespace {

std::set<std::string> closure(const std::string& name) {
  std::set<std::string> out;
  std::vector<std::string> todo = {name};
  while (!todo.empty()) {
    const std::string n = todo.back();
    todo.pop_back();
    if (!out.insert(n).second) continue;
    for (const auto& r : find_section(n)->requires_) todo.push_back(r);
  }
  return out;
}

TEST(GlslPrelude, SectionsParse) {
  const auto& all = prelude_sections();
  EXPECT_GE(all.size(), 40u);
  for (const char* s : {"base", "ia_step", "iadd", "imul", "idiv", "ipown_chain", "isin", "icos", "ray_axis"})
    EXPECT_NE(find_section(s), nullptr) << s;
}

TEST(GlslPrelude, RequirementsComeEarlier) {
  std::map<std::string, std::size_t> index;
  const auto& all = prelude_sections();
  for (std::size_t i = 0; i < all.size(); ++i) index[all[i].name] = i;
  for (const auto& s : all)
    for (const auto& r : s.requires_) EXPECT_LT(index.at(r), index.at(s.name)) << s.name << " requires " << r;
}

TEST(GlslPrelude, SectionsCallOnlyWhatTheyRequire) {
  std::set<std::string> names;
  for (const auto& s : prelude_sections()) names.insert(s.name);
  for (const auto& s : prelude_sections()) {
    const auto reach = closure(s.name);
    for (const auto& call : called_names(s.text)) {
      if (!names.count(call)) continue;
      EXPECT_TRUE(reach.count(call)) << s.name << " calls " << call << " without requiring it";
    }
  }
}

TEST(GlslPrelude, CollectPutsRequirementsFirst) {
  std::set<std::string> emitted;
  std::vector<const PreludeSection*> out;
  collect_sections({"isin"}, emitted, out);
  ASSERT_GE(out.size(), 4u);
  EXPECT_EQ(out.front()->name, "base");
  EXPECT_EQ(out.back()->name, "isin");
  std::vector<const PreludeSection*> again;
  collect_sections({"isin", "icos"}, emitted, again);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0]->name, "icos");
}

TEST(GlslPrelude, CalledNames) {
  const auto c = called_names("vec2 v3 = iadd(v1, imul (v2, X)); float q = 2.0e1; f2(x)");
  EXPECT_TRUE(c.count("iadd"));
  EXPECT_TRUE(c.count("imul"));
  EXPECT_TRUE(c.count("f2"));
  EXPECT_FALSE(c.count("v3"));
  EXPECT_FALSE(c.count("X"));
}

}  // namespace
}  // namespace csg::backend::glsl
