// The vector-folder harness's input: a folder's files joined by NUL bytes, in the order
// vector_folder_files() gives (params.txt, meta.txt, stimulus.hex, expected.hex), then bank0.hex,
// bank1.hex, ... A part past the last is absent; a file the input does not reach is missing.
#pragma once
#include <string>
#include <vector>

#include "fuzz/nul_split.h"  // split_blob
#include "levels/vector_folder.h"

namespace ppconv::fuzz {

inline std::string vector_file_name(size_t i) {
  const auto& f = vector_folder_files();
  return i < f.size() ? f[i] : "bank" + std::to_string(i - f.size()) + ".hex";
}

}  // namespace ppconv::fuzz
