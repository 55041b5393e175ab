// libFuzzer: volume files. The input is written to a file and read as a VolPack .den file and as
// a raw volume (uint8 and uint16, dims from the first bytes); bad input must be an InputError.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "golden/error.h"
#include "golden/volume.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/ppconv-fuzz-volume-" + std::to_string(getpid());
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    (void)ppconv::load_den(path, "fuzz.toml");
  } catch (const ppconv::InputError&) {
  }
  if (size >= 3) {
    const std::array<int, 3> dims{1 + data[0] % 16, 1 + data[1] % 16, 1 + data[2] % 16};
    for (int bits : {8, 16}) try {
        (void)ppconv::load_raw(path, dims, bits, "fuzz.toml");
      } catch (const ppconv::InputError&) {
      }
  }
  std::remove(path.c_str());
  return 0;
}
