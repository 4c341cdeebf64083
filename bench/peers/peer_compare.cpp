// bench/peers/run.sh's check that csgc and fidget drew the same thing.
//   peer_compare 2d CSGC.png FIDGET.pgm
//     masks: prints "agree F differ N" (F the fraction of equal pixels)
//   peer_compare 3d CSGC.exr FIDGET.pgm EYE_Z
//     heightmaps looking down -z over [-1, 1]^3: csgc's depth t along the
//     ray from z = EYE_Z is the surface at z = EYE_Z - t, which falls in
//     fidget's voxel column as depth d = floor((z + 1) D / 2 + 1/2) (voxel
//     k's centre is z = -1 + (2k + 1)/D; d - 1 is the topmost voxel inside;
//     0: empty). Prints "within1 F mask F maxdiff N" over the pixels fidget
//     does not mark saturated (solid up to z = 1), and their count.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "runtime/image/io.hpp"

namespace {

struct Pgm {
  int w = 0, h = 0, maxval = 0;
  std::vector<unsigned> v;
};

bool read_pgm(const std::string& path, Pgm& p) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  if (!(in >> magic >> p.w >> p.h >> p.maxval) || magic != "P5" || p.w <= 0 || p.h <= 0) return false;
  in.get();
  const std::size_t n = static_cast<std::size_t>(p.w) * static_cast<std::size_t>(p.h);
  p.v.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    unsigned char b[2] = {0, 0};
    if (p.maxval < 256) {
      if (!in.read(reinterpret_cast<char*>(b), 1)) return false;
      p.v[k] = b[0];
    } else {
      if (!in.read(reinterpret_cast<char*>(b), 2)) return false;
      p.v[k] = (static_cast<unsigned>(b[0]) << 8) | b[1];
    }
  }
  return true;
}

int fail(const std::string& why) {
  std::fprintf(stderr, "peer_compare: %s\n", why.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) return fail("usage: peer_compare 2d CSGC.png FIDGET.pgm | 3d CSGC.exr FIDGET.pgm EYE_Z");
  const std::string mode = argv[1];
  const auto ours = csg::image::read_image(argv[2]);
  if (!ours.ok()) return fail(ours.error);
  Pgm theirs;
  if (!read_pgm(argv[3], theirs)) return fail(std::string(argv[3]) + ": not a binary PGM");
  const csg::image::Image& img = *ours.image;
  if (img.width != theirs.w || img.height != theirs.h) return fail("the images differ in size");
  const std::size_t n = theirs.v.size();
  if (mode == "2d") {
    std::size_t differ = 0;
    for (std::size_t k = 0; k < n; ++k) differ += (img.rgba[4 * k] > 0.5f) != (theirs.v[k] > 127);
    std::printf("agree %.6f differ %zu\n", 1.0 - static_cast<double>(differ) / static_cast<double>(n), differ);
    return 0;
  }
  if (mode != "3d" || argc != 5) return fail("3d needs EYE_Z");
  const double eye_z = std::atof(argv[4]);
  const double d_voxels = theirs.w;  // fidget's depth resolution is the image size
  std::size_t within = 0, mask_same = 0, saturated = 0;
  long maxdiff = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const float t = img.depth[k];
    long ours_d = 0;
    if (std::isfinite(t)) {
      const double z = eye_z - static_cast<double>(t);
      ours_d = std::lround(std::floor((z + 1.0) * d_voxels / 2.0 + 0.5));
      ours_d = std::max(1L, std::min(ours_d, static_cast<long>(d_voxels)));
    }
    const long their_d = static_cast<long>(theirs.v[k]);
    // fidget marks a column whose top voxel is inside as saturated (depth
    // D): the solid reaches the face z = 1, where csgc's ray starts inside
    // and answers the first zero of f below it (docs/rendering.md); apart.
    if (their_d == static_cast<long>(d_voxels)) {
      ++saturated;
      continue;
    }
    mask_same += (ours_d > 0) == (their_d > 0);
    const long diff = std::labs(ours_d - their_d);
    within += diff <= 1;
    maxdiff = std::max(maxdiff, diff);
  }
  const double rest = static_cast<double>(n - saturated);
  std::printf("within1 %.6f mask %.6f maxdiff %ld (of %zu pixels; %zu saturated apart)\n",
              static_cast<double>(within) / rest, static_cast<double>(mask_same) / rest, maxdiff, n - saturated,
              saturated);
  return 0;
}
