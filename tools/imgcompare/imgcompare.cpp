// csg-imgcompare A B [--max-KEY VALUE]... [--diff OUT.png]
// Exit 0: every stat within its threshold; 1: some outside (or a file could
// not be read/written); 2: usage.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "runtime/image/compare.hpp"
#include "runtime/image/io.hpp"

namespace {

using csg::image::CompareStats;

struct Threshold {
  const char* flag;
  double CompareStats::*stat;
  double limit = -1;  // < 0: not checked
};

int usage(const char* why) {
  std::fprintf(stderr,
               "csg-imgcompare: %s\n"
               "usage: csg-imgcompare A B [--max-mask-mismatch F] [--max-depth-rms D] [--max-depth-max D]\n"
               "         [--max-normal-mean DEG] [--max-normal-max DEG] [--max-material-mismatch F]\n"
               "         [--max-color-rmse C] [--diff OUT.png]\n"
               "A and B are .exr (all channels) or .png (color only).\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<Threshold> limits = {
      {"--max-mask-mismatch", &CompareStats::mask_mismatch},
      {"--max-depth-rms", &CompareStats::depth_rms},
      {"--max-depth-max", &CompareStats::depth_max},
      {"--max-normal-mean", &CompareStats::normal_mean_deg},
      {"--max-normal-max", &CompareStats::normal_max_deg},
      {"--max-material-mismatch", &CompareStats::material_mismatch},
      {"--max-color-rmse", &CompareStats::color_rmse},
  };
  std::vector<std::string> files;
  std::string diff_path;
  for (int k = 1; k < argc; ++k) {
    std::string arg = argv[k];
    if (arg == "-h" || arg == "--help") return usage("help");
    if (arg.rfind("--", 0) != 0) {
      files.push_back(arg);
      continue;
    }
    if (k + 1 >= argc) return usage(("missing value after " + arg).c_str());
    std::string value = argv[++k];
    if (arg == "--diff") {
      diff_path = value;
      continue;
    }
    bool known = false;
    for (Threshold& t : limits) {
      if (arg != t.flag) continue;
      char* end = nullptr;
      t.limit = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(t.limit >= 0)) return usage(("bad value for " + arg).c_str());
      known = true;
    }
    if (!known) return usage(("unknown option " + arg).c_str());
  }
  if (files.size() != 2) return usage("expected two image files");

  csg::image::ReadResult a = csg::image::read_image(files[0]), b = csg::image::read_image(files[1]);
  for (const auto* r : {&a, &b})
    if (!r->ok()) {
      std::fprintf(stderr, "csg-imgcompare: %s\n", r->error.c_str());
      return 1;
    }
  csg::image::CompareResult result = csg::image::compare(*a.image, *b.image);
  if (!result.ok()) {
    std::fprintf(stderr, "csg-imgcompare: %s\n", result.error.c_str());
    return 1;
  }
  const CompareStats& s = result.stats;
  std::printf("pixels %zu, hit in both %zu, mask mismatches %zu\n", s.pixels, s.both_hit, s.mask_mismatches);
  bool pass = true;
  for (const Threshold& t : limits) {
    const double v = s.*t.stat;
    const bool bad = t.limit >= 0 && !(v <= t.limit);
    pass = pass && !bad;
    std::printf("%-22s %.6g%s\n", t.flag + 6, v, t.limit < 0 ? "" : bad ? "  FAIL" : "  ok");
  }
  if (!diff_path.empty()) {
    csg::image::WriteResult w = csg::image::write_image(diff_path, result.diff);
    if (!w.ok()) {
      std::fprintf(stderr, "csg-imgcompare: %s\n", w.error.c_str());
      return 1;
    }
  }
  return pass ? 0 : 1;
}
