// The harnesses' inputs: parts joined by NUL bytes (a scene's TOML text, then its --set
// overrides; a vector folder's files). Split back, a part past the last NUL included.
#pragma once
#include <string>
#include <vector>

namespace ppconv::fuzz {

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
