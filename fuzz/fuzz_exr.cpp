// libFuzzer: OpenEXR images as `ppconv compare` reads them; bad input must be an InputError.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "frontend/image_io.h"
#include "golden/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/ppconv-fuzz-exr-" + std::to_string(getpid()) + ".exr";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const ppconv::Image img = ppconv::read_exr(path);
    if (img.width < 1 || img.height < 1 || img.px.size() != size_t(img.width) * size_t(img.height)) std::abort();
  } catch (const ppconv::InputError&) {
  }
  std::remove(path.c_str());
  return 0;
}
