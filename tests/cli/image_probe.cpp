// What cli_test.py asks of a rendered file: its size, its channels (EXR:
// the names in the header; PNG: "R G B A" as the reader decodes it), the
// number of hit pixels (EXR: a material; PNG: alpha above zero) and, per
// `I J` pair, that pixel's depth and material.
//   csg_image_probe FILE [I J]...
#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "runtime/image/io.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc % 2 != 0) {
    std::fprintf(stderr, "usage: csg_image_probe FILE [I J]...\n");
    return 2;
  }
  const std::string path = argv[1];
  const bool exr = path.size() > 4 && path.substr(path.size() - 4) == ".exr";
  const csg::image::ReadResult r = csg::image::read_image(path);
  if (!r.ok()) {
    std::fprintf(stderr, "%s\n", r.error.c_str());
    return 1;
  }
  const csg::image::Image& img = *r.image;
  std::printf("size %dx%d\nchannels", img.width, img.height);
  if (exr) {
    Imf::InputFile file(path.c_str());
    for (auto c = file.header().channels().begin(); c != file.header().channels().end(); ++c)
      std::printf(" %s", c.name());
  } else {
    std::printf(" R G B A");
  }
  int hits = 0;
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < img.width; ++i)
      hits += exr ? img.hit(i, j) : img.rgba[4 * img.index(i, j) + 3] > 0.0f;
  std::printf("\nhits %d\n", hits);
  for (int k = 2; k + 1 < argc; k += 2) {
    const int i = std::atoi(argv[k]), j = std::atoi(argv[k + 1]);
    if (i < 0 || j < 0 || i >= img.width || j >= img.height) {
      std::fprintf(stderr, "pixel %d %d is outside the image\n", i, j);
      return 1;
    }
    const std::size_t n = img.index(i, j);
    std::printf("pixel %d %d depth %.9g material %u\n", i, j, static_cast<double>(img.depth[n]), img.material[n]);
  }
  return 0;
}
