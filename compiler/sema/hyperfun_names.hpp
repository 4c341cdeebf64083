#pragma once
// HyperFun library spellings (hfSphere, hfCylinderX, ...) and the csgc names
// of the same functions, for hints on unknown names.
#include <string>
#include <string_view>

namespace csg::sema {

// The csgc stdlib name for a HyperFun library name ("hfSphere" -> "sphere"),
// or "" when `name` is not one csgc mirrors.
std::string csgc_name_for_hyperfun(std::string_view name);

}  // namespace csg::sema
