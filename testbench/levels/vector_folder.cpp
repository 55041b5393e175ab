#include "levels/vector_folder.h"

#include <cctype>
#include <filesystem>
#include <fstream>

#include "golden/error.h"

namespace ppconv {
namespace {

namespace fs = std::filesystem;

// The non-empty lines of FILE (a regular file: a FIFO would block, a folder reads as nothing).
std::vector<std::string> read_lines(const fs::path& f) {
  std::error_code ec;
  const fs::file_status st = fs::status(f, ec);
  if (ec || !fs::exists(st)) throw InputError(f.string(), "vectors", "is missing (a vector folder holds it)");
  if (!fs::is_regular_file(st)) throw InputError(f.string(), "vectors", "is not a regular file");
  std::ifstream in(f, std::ios::binary);
  if (!in) throw InputError(f.string(), "vectors", "cannot be read");
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) v.push_back(l);
  if (in.bad()) throw InputError(f.string(), "vectors", "cannot be read");
  return v;
}

bool all_hex(const std::string& s) {
  for (char c : s)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  return !s.empty();
}

// A decimal count in [lo, hi], else an InputError naming the key.
uint64_t count(const std::string& file, const std::string& key, const std::string& text, uint64_t lo, uint64_t hi) {
  uint64_t v = 0;
  bool ok = !text.empty() && text.size() <= 19;
  for (char c : text) {
    if (c < '0' || c > '9') {
      ok = false;
      break;
    }
    v = v * 10 + uint64_t(c - '0');
  }
  if (!ok || v < lo || v > hi)
    throw InputError(file, key, "'" + text + "' is not a whole number in " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

}  // namespace

const std::vector<std::string>& vector_folder_files() {
  static const std::vector<std::string> files = {"params.txt", "meta.txt", "stimulus.hex", "expected.hex"};
  return files;
}

VectorFolder read_vector_folder(const std::string& dir) {
  const fs::path d(dir);
  std::error_code ec;
  if (!fs::is_directory(d, ec)) throw InputError(dir, "--check", "is not a folder (a vector folder: ppconv vectors SCENE --out DIR)");
  VectorFolder v;
  v.dir = dir;
  const std::string pfile = (d / "params.txt").string(), mfile = (d / "meta.txt").string();
  const auto params = read_lines(d / "params.txt");
  if (params.size() != 1) throw InputError(pfile, "params", "holds " + std::to_string(params.size()) + " lines, not one");
  v.params = params.front();

  const auto meta = read_lines(d / "meta.txt");
  auto get = [&](const std::string& key) -> std::string {
    for (const auto& l : meta)
      if (l.rfind(key + " ", 0) == 0) return l.substr(key.size() + 1);
    throw InputError(mfile, key, "missing");
  };
  v.scene = get("scene");
  v.configuration = get("configuration");
  v.cycles = count(mfile, "cycles", get("cycles"), 1, uint64_t(1) << 40);
  v.banks = int(count(mfile, "banks", get("banks"), 1, 64));
  v.bank_words = count(mfile, "bank_words", get("bank_words"), 1, uint64_t(1) << 32);
  v.base_w = int(count(mfile, "base_w", get("base_w"), 1, 65536));
  v.base_h = int(count(mfile, "base_h", get("base_h"), 1, 65536));
  v.base_words = count(mfile, "base_words", get("base_words"), 1, uint64_t(1) << 32);
  if (v.base_words != uint64_t(v.base_w) * uint64_t(v.base_h))
    throw InputError(mfile, "base_words", std::to_string(v.base_words) + " is not base_w x base_h (" +
                                              std::to_string(v.base_w) + " x " + std::to_string(v.base_h) + ")");

  const std::string sfile = (d / "stimulus.hex").string(), efile = (d / "expected.hex").string();
  v.stimulus = read_lines(d / "stimulus.hex");
  v.expected = read_lines(d / "expected.hex");
  if (v.stimulus.size() != v.cycles)
    throw InputError(sfile, "cycles", "holds " + std::to_string(v.stimulus.size()) + " lines; meta.txt says " +
                                          std::to_string(v.cycles));
  if (v.expected.size() != v.cycles)
    throw InputError(efile, "cycles", "holds " + std::to_string(v.expected.size()) + " lines; meta.txt says " +
                                          std::to_string(v.cycles));
  for (size_t k = 0; k < v.stimulus.size(); ++k)
    if (v.stimulus[k].size() != 25 || !all_hex(v.stimulus[k]))
      throw InputError(sfile, "line " + std::to_string(k + 1), "is not 25 hex digits ({rst_ni, reg_we_i, frame_start_i, 0, reg_addr_i, reg_wdata_i})");
  for (size_t k = 0; k < v.expected.size(); ++k)
    if (v.expected[k].size() != v.expected.front().size() || !all_hex(v.expected[k]))
      throw InputError(efile, "line " + std::to_string(k + 1),
                       "is not " + std::to_string(v.expected.front().size()) + " hex digits as line 1 is");

  for (int n = 0; n < v.banks; ++n) {
    const fs::path bf = d / ("bank" + std::to_string(n) + ".hex");
    const auto lines = read_lines(bf);
    if (lines.size() != v.bank_words)
      throw InputError(bf.string(), "bank_words", "holds " + std::to_string(lines.size()) + " words; meta.txt says " +
                                                      std::to_string(v.bank_words));
    std::vector<uint16_t> words(lines.size());
    for (size_t i = 0; i < lines.size(); ++i) {
      const std::string& l = lines[i];
      if (l.size() > 4 || !all_hex(l))
        throw InputError(bf.string(), "line " + std::to_string(i + 1), "is not a voxel word (1 to 4 hex digits)");
      words[i] = uint16_t(std::stoul(l, nullptr, 16));
    }
    v.bank_data.push_back(std::move(words));
  }
  return v;
}

}  // namespace ppconv
