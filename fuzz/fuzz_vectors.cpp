// libFuzzer: vector folders (ppconv vectors --check DIR reads them before it elaborates anything).
// The input is the folder's files joined by NUL bytes (fuzz/vector_blob.h), written into a scratch
// folder and read by read_vector_folder. Bad input must be an InputError (nothing else may
// escape); a folder that reads must hold what its meta.txt says.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz/vector_blob.h"
#include "golden/error.h"
#include "levels/vector_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  static const fs::path dir = fs::temp_directory_path() / ("ppconv-fuzz-vectors-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto parts = ppconv::fuzz::split_blob(std::string(reinterpret_cast<const char*>(data), size));
  for (size_t i = 0; i < parts.size() && i < 80; ++i) {
    std::ofstream f(dir / ppconv::fuzz::vector_file_name(i), std::ios::binary);
    f << parts[i];
  }
  try {
    const ppconv::VectorFolder v = ppconv::read_vector_folder(dir.string());
    // what it read is what meta.txt promised
    if (v.stimulus.size() != v.cycles || v.expected.size() != v.cycles || v.bank_data.size() != size_t(v.banks) ||
        v.base_words != size_t(v.base_w) * size_t(v.base_h))
      std::abort();
    for (const auto& b : v.bank_data)
      if (b.size() != v.bank_words) std::abort();
    for (const auto& s : v.stimulus)
      if (s.size() != 25) std::abort();
  } catch (const ppconv::InputError&) {
  }
  fs::remove_all(dir);
  return 0;
}
