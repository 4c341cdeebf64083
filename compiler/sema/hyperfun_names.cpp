#include "compiler/sema/hyperfun_names.hpp"

#include <cctype>

#include "compiler/frontend/loader.hpp"

namespace csg::sema {
namespace {

// Where the csgc name is not the HyperFun one in snake case.
struct Renamed {
  std::string_view hyperfun, csgc;
};
constexpr Renamed kRenamed[] = {
    {"hfEllCylX", "ellcylinder_x"}, {"hfEllCylY", "ellcylinder_y"}, {"hfEllCylZ", "ellcylinder_z"},
    {"hfEllConeX", "ellcone_x"},    {"hfEllConeY", "ellcone_y"},    {"hfEllConeZ", "ellcone_z"},
    {"hfSuperell", "superellipsoid"}, {"hfBlobby", "blobby_ab"},    {"hfNoiseG", "gardner_noise"},
    {"hfConvTriangle", "conv_triangle"}, {"hfDBlendUni", "fillet_union"}, {"hfDBlendInt", "fillet_intersection"},
    {"hfStretch3D", "stretch"},     {"hfSpaceMapExp", "space_map_exp"}, {"hfSpaceMapCubic", "space_map_cubic"},
    {"hfBlendUni", "blend_union"},  {"hfBlendInt", "blend_intersection"}, {"hfFMapBlob", "fmap_blob"},
    {"hfDUni", "sardef_union"},     {"hfDInt", "sardef_intersection"}, {"hfDSub", "sardef_difference"},
    {"hfConvLineR", "conv_lines_r"},
};

// hfConvLine -> conv_line, hfTorusX -> torus_x.
std::string snake(std::string_view camel) {
  std::string out;
  for (char c : camel) {
    if (std::isupper(static_cast<unsigned char>(c)) && !out.empty()) out += '_';
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

}  // namespace

std::string csgc_name_for_hyperfun(std::string_view name) {
  if (name.size() < 3 || name.substr(0, 2) != "hf" || !std::isupper(static_cast<unsigned char>(name[2]))) return "";
  for (const Renamed& r : kRenamed)
    if (r.hyperfun == name) return std::string(r.csgc);
  std::string candidate = snake(name.substr(2));
  // Only a name the stdlib defines is a hint worth giving.
  return fe::stdlib_modules_defining(candidate).empty() ? std::string() : candidate;
}

}  // namespace csg::sema
