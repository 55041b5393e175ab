#include "support/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <regex>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "support/interrupt.h"

namespace ppconv {

std::string temp_name(const std::string& path) {
  const auto p = std::filesystem::path(path);
  const std::string t = (p.parent_path() / ("." + p.filename().string() + ".tmp" + std::to_string(::getpid()))).string();
  register_temporary(t);
  return t;
}

void commit(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    unregister_temporary(tmp);
    throw std::runtime_error("cannot write " + path);
  }
  unregister_temporary(tmp);
}

void write_text_atomic(const std::string& path, const std::string& content) {
  commit(write_text_staged(path, content), path);
}

std::string write_text_staged(const std::string& path, const std::string& content) {
  const std::string tmp = temp_name(path);
  {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + path);
    }
  }
  return tmp;
}

int remove_stale_temporaries(const std::string& dir) {
  static const std::regex atomic_tmp(R"(^\..+\.tmp([0-9]+)$)"), wave_tmp(R"(^.+\.tmp-([0-9]+)-[0-9]+(\.hier)?$)");
  std::error_code ec;
  int removed = 0;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::smatch m;
    if (!std::regex_match(name, m, atomic_tmp) && !std::regex_match(name, m, wave_tmp)) continue;
    const long pid = std::stol(m[1].str());
    if (pid == long(::getpid()) || pid <= 0) continue;
    if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // its process still runs
    std::error_code ec2;
    if (it->is_regular_file(ec2) && std::filesystem::remove(it->path(), ec2)) ++removed;
  }
  return removed;
}

}  // namespace ppconv
