// Writes the vector-folder harness's seeds into the folder given: small folders in the form
// `ppconv vectors` writes (2 and 4 banks, a few cycles), each joined into one input
// (fuzz/vector_blob.h) and checked first to read back through read_vector_folder. Generated in the
// fuzz tree's build, not kept in git.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "fuzz/vector_blob.h"
#include "golden/error.h"
#include "levels/vector_folder.h"

namespace {

std::string hexline(unsigned long long v, int digits) {
  char b[80];
  std::snprintf(b, sizeof b, "%0*llx", digits, v);
  return b;
}

// The files of a folder with `banks` banks of `words` voxels and `cycles` edges.
std::vector<std::string> folder(int banks, int words, int cycles) {
  std::vector<std::string> files;
  files.push_back("-GN_P=" + std::to_string(banks) + " -GM=2 -GV_MAX=32 -GVOXEL_W=8\n");
  files.push_back("scene builtin:fuzz\nconfiguration np" + std::to_string(banks) + "_m2_v32\ncycles " +
                  std::to_string(cycles) + "\nbanks " + std::to_string(banks) + "\nbank_words " + std::to_string(words) +
                  "\nbase_w 4\nbase_h 3\nbase_words 12\n");
  std::string stim, expect;
  for (int k = 0; k < cycles; ++k) {
    // reset low on the first edge, then register writes, then frame_start
    const unsigned top = k == 0 ? 0 : k + 1 < cycles ? 0xc : 0xa;
    stim += hexline(top, 1) + hexline(unsigned(k), 8) + hexline(0x1234ull * unsigned(k), 16) + "\n";
    expect += hexline(unsigned(k) * 7u, 40) + "\n";
  }
  files.push_back(stim);
  files.push_back(expect);
  for (int n = 0; n < banks; ++n) {
    std::string b;
    for (int i = 0; i < words; ++i) b += hexline(unsigned((n * words + i) * 37 % 256), 2) + "\n";
    files.push_back(b);
  }
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const fs::path out(argv[1]);
  fs::create_directories(out);
  int seed = 0;
  for (auto [banks, words, cycles] : {std::tuple{2, 8, 4}, std::tuple{4, 16, 6}}) {
    const auto files = folder(banks, words, cycles);
    const fs::path dir = out / ("folder" + std::to_string(seed));
    fs::create_directories(dir);
    std::string blob;
    for (size_t i = 0; i < files.size(); ++i) {
      std::ofstream(dir / ppconv::fuzz::vector_file_name(i), std::ios::binary) << files[i];
      blob += (i ? std::string(1, '\0') : std::string()) + files[i];
    }
    try {
      (void)ppconv::read_vector_folder(dir.string());
    } catch (const ppconv::InputError& e) {
      std::fprintf(stderr, "vectors_seed: the seed does not read: %s\n", e.what());
      return 1;
    }
    fs::remove_all(dir);
    std::ofstream(out / ("folder" + std::to_string(seed) + ".bin"), std::ios::binary) << blob;
    ++seed;
  }
  return 0;
}
