#pragma once
// The GLSL prelude: real .glsl files (prelude/*.glsl) embedded at build time,
// split into sections by `//@ fn NAME requires A B ...` lines. The backend
// emits a section only when the generated code calls it or an emitted
// section requires it.
#include <set>
#include <string>
#include <vector>

namespace csg::backend::glsl {

struct PreludeSection {
  std::string name;
  std::vector<std::string> requires_;  // in the order written
  std::string file;                    // e.g. "ia_core.glsl"
  std::string text;                    // the body, without the header line
};

// Every section of every embedded file, in file order. Throws
// InternalError on a malformed header, a duplicate or an unknown requirement.
const std::vector<PreludeSection>& prelude_sections();
const PreludeSection* find_section(const std::string& name);

// Appends `roots` and what they require, requirements first (depth-first,
// post-order), skipping names already in `emitted`.
void collect_sections(const std::vector<std::string>& roots, std::set<std::string>& emitted,
                      std::vector<const PreludeSection*>& out);

// Identifiers followed by '(' in `code`, outside // comments: the calls it makes.
std::set<std::string> called_names(const std::string& code);

}  // namespace csg::backend::glsl
