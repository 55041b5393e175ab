// The vector-folder harness's input: a folder's files joined by NUL bytes, in the order
// vector_folder_files() gives (params.txt, meta.txt, stimulus.hex, expected.hex), then bank0.hex,
// bank1.hex, ... A part past the last is absent; a file the input does not reach is missing.
#pragma once
#include <string>
#include <vector>

#include "levels/vector_folder.h"

namespace ppconv::fuzz {

inline std::string vector_file_name(size_t i) {
  const auto& f = vector_folder_files();
  return i < f.size() ? f[i] : "bank" + std::to_string(i - f.size()) + ".hex";
}

inline std::vector<std::string> split_blob(const std::string& all) {
  std::vector<std::string> parts;
  for (size_t a = 0;;) {
    const size_t b = all.find('\0', a);
    parts.push_back(all.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  return parts;
}

}  // namespace ppconv::fuzz
