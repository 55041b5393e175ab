// Writes the EXR harness's seed (an 8x6 RGBA gradient, as ppconv render writes its images) into
// the folder given: generated in the fuzz tree's build, not kept in git.
#include <cstdio>
#include <string>

#include "frontend/image_io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  ppconv::Image img(8, 6);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      img.at(x, y) = {x / 7.0f, y / 5.0f, 0.5f, 1.0f};
  ppconv::write_exr(img, std::string(argv[1]) + "/8x6.exr");
  return 0;
}
