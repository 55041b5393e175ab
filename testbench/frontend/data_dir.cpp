#include "frontend/data_dir.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace ppconv {

std::string find_data_dir(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> places;
  if (const char* d = std::getenv("PPCONV_DATA_DIR"); d && *d) places.push_back(fs::path(d) / name);
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) places.push_back(exe.parent_path().parent_path() / "share" / "ppconv" / name);
#ifdef PPCONV_SOURCE_DIR
  places.push_back(fs::path(PPCONV_SOURCE_DIR) / name);
#endif
  for (const auto& p : places)
    if (fs::is_directory(p, ec)) return p.string();
  return "";
}

}  // namespace ppconv
