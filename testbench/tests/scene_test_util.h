// ppconv — what the scene tests share: parsing a scene from a string, the InputError matcher
// (the file and the field named, one line), a scratch folder per test, volume files and an
// elaboration with the defaults.
#pragma once
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "golden/error.h"
#include "golden/format.h"
#include "golden/kernel.h"
#include "frontend/render.h"
#include "levels/config.h"
#include "frontend/scene.h"

namespace ppconv::scene_test {

namespace fs = std::filesystem;

inline Scene parse(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  return parse_scene_toml(toml, "test.toml", ".", overrides);
}

// Runs `body`, expecting an InputError; returns it (or fails the test with what happened).
template <class F>
inline ::testing::AssertionResult throws_input_error(F body, const std::string& field, const std::string& file) {
  try {
    body();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (e.field() != field)
      return ::testing::AssertionFailure() << "field is '" << e.field() << "', expected '" << field << "' (" << what
                                           << ")";
    if (what.find(file) == std::string::npos)
      return ::testing::AssertionFailure() << "message does not name the file '" << file << "': " << what;
    if (what.find(field) == std::string::npos)
      return ::testing::AssertionFailure() << "message does not name the field '" << field << "': " << what;
    if (what.find('\n') != std::string::npos)
      return ::testing::AssertionFailure() << "message is more than one line: " << what;
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "no error was thrown (expected one naming " << field << ")";
}

// A scratch folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("ppconv_test_scene_") + std::to_string(::getpid()) + "_" +
                       (info ? std::string(info->test_suite_name()) + "_" + info->name() : "x");
    for (char& c : name)
      if (c == '/') c = '_';
    path_ = fs::temp_directory_path() / name;
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path operator/(const std::string& n) const { return path_ / n; }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

inline void write_bytes(const fs::path& p, const std::vector<uint8_t>& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

inline void write_text(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

// A VolPack .den file: 62-byte header (int16 version and 27 int16 min/max/len fields, int16
// map_warps, int32 map_length), then the uint8 voxels, x fastest.
inline std::vector<uint8_t> den_bytes(int X, int Y, int Z, bool big_endian = false, long data_bytes = -1) {
  std::vector<uint8_t> h(62, 0);
  auto put16 = [&](int off, int v) {
    if (big_endian) {
      h[off] = uint8_t(v >> 8);
      h[off + 1] = uint8_t(v);
    } else {
      h[off] = uint8_t(v);
      h[off + 1] = uint8_t(v >> 8);
    }
  };
  put16(0, 1);
  const int lens[3] = {X, Y, Z};
  for (int i = 0; i < 3; ++i) put16(2 + 2 * (24 + i), lens[i]);  // map_len
  const uint32_t n = uint32_t(X) * Y * Z;
  for (int b = 0; b < 4; ++b) h[58 + b] = uint8_t(big_endian ? n >> (8 * (3 - b)) : n >> (8 * b));
  const long count = data_bytes < 0 ? long(n) : data_bytes;
  for (long i = 0; i < count; ++i) h.push_back(uint8_t(i * 7 + 1));
  return h;
}

inline Config elab(std::array<int, 3> dims, int pipelines, int V = 0, KernelKind kind = KernelKind::lagrange2, int M = 2,
            Formats fmt = {}) {
  Kernel k;
  k.kind = kind;
  k.M = M;
  return elaborate(dims, 8, k, fmt, pipelines, 8.0, "cfg.toml", V);
}

}  // namespace ppconv::scene_test
