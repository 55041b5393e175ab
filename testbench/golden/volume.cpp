#include "golden/volume.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "golden/error.h"

namespace ppconv {

namespace {
// A folder, a FIFO or a device is not a volume file: refused before it is opened (opening a FIFO
// blocks until a writer comes, reading a device may never end).
void require_regular_file(const std::string& path, const std::string& scene_file) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec) return;  // absent: the open below names it
  if (std::filesystem::is_directory(st))
    throw InputError(scene_file, "volume.path", "'" + path + "' is a folder, not a volume file");
  if (!std::filesystem::is_regular_file(st))
    throw InputError(scene_file, "volume.path", "'" + path + "' is not a regular file (a FIFO or a device?)");
}
}  // namespace

Volume load_raw(const std::string& path, std::array<int, 3> dims, int bits, const std::string& scene_file) {
  for (int d : dims)
    if (d < 1 || d > 1024) throw InputError(scene_file, "volume.dims", "each dimension must be in 1..1024");
  require_regular_file(path, scene_file);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(scene_file, "volume.path", "cannot open raw volume '" + path + "'");
  const auto size = static_cast<uint64_t>(in.tellg());
  const uint64_t n = uint64_t(dims[0]) * dims[1] * dims[2];
  const uint64_t expect = n * (bits / 8);
  if (size != expect)
    throw InputError(scene_file, "volume.dims",
                     "raw file '" + path + "' has " + std::to_string(size) + " bytes, dims x type need " +
                         std::to_string(expect));
  in.seekg(0);
  Volume v(dims[0], dims[1], dims[2], bits);
  if (bits == 8) {
    std::vector<uint8_t> buf(n);
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(n));
    std::copy(buf.begin(), buf.end(), v.data.begin());
  } else {  // little-endian uint16
    std::vector<uint8_t> buf(2 * n);
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(2 * n));
    for (uint64_t i = 0; i < n; ++i) v.data[i] = static_cast<uint16_t>(buf[2 * i] | (buf[2 * i + 1] << 8));
  }
  if (!in) throw InputError(scene_file, "volume.path", "read failed on '" + path + "'");
  return v;
}

// VolPack .den: a 62-byte header of int16 (version 1, orig/extr/map min, max, len, warps) and an
// int32 map_length, in the writer's byte order (version 0x0100 means swapped), then uint8 data.
Volume load_den(const std::string& path, const std::string& scene_file) {
  require_regular_file(path, scene_file);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(scene_file, "volume.path", "cannot open .den volume '" + path + "'");
  const auto size = static_cast<uint64_t>(in.tellg());
  in.seekg(0);
  unsigned char h[62];
  if (size < sizeof h || !in.read(reinterpret_cast<char*>(h), sizeof h))
    throw InputError(scene_file, "volume.path", "'" + path + "' is too short for a .den header");
  bool swap;
  if (h[0] == 1 && h[1] == 0) swap = false;
  else if (h[0] == 0 && h[1] == 1) swap = true;
  else throw InputError(scene_file, "volume.path", "'" + path + "' is not a VolPack .den file (bad version)");
  auto s16 = [&](int off) { return swap ? int(int16_t(h[off] << 8 | h[off + 1])) : int(int16_t(h[off] | h[off + 1] << 8)); };
  const int len[3] = {s16(2 + 2 * 24), s16(2 + 2 * 25), s16(2 + 2 * 26)};
  const uint32_t b0 = h[58], b1 = h[59], b2 = h[60], b3 = h[61];
  const uint32_t map_length = swap ? (b0 << 24 | b1 << 16 | b2 << 8 | b3) : (b3 << 24 | b2 << 16 | b1 << 8 | b0);
  for (int d : len)
    if (d < 1 || d > 1024) throw InputError(scene_file, "volume.path", "'" + path + "' has dimensions outside 1..1024 in its header");
  const uint64_t n = uint64_t(len[0]) * len[1] * len[2];
  if (map_length != n) throw InputError(scene_file, "volume.path", "'" + path + "' has an inconsistent header");
  if (size != sizeof h + n)
    throw InputError(scene_file, "volume.path",
                     "'" + path + "' has " + std::to_string(size - sizeof h) + " data bytes, header says " + std::to_string(n));
  Volume v(len[0], len[1], len[2], 8);
  std::vector<uint8_t> buf(n);
  in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(n));
  std::copy(buf.begin(), buf.end(), v.data.begin());
  return v;
}

Volume make_phantom(const std::string& name, std::array<int, 3> d, int period) {
  Volume v(d[0], d[1], d[2], 8);
  const double cx = (d[0] - 1) / 2.0, cy = (d[1] - 1) / 2.0, cz = (d[2] - 1) / 2.0;
  const double side = std::min({d[0], d[1], d[2]});
  // the phantom's name, once (not per voxel)
  enum { cube, checker, sphere, blobs, engine, other } kind = name == "cube"      ? cube
                                                              : name == "checker" ? checker
                                                              : name == "sphere"  ? sphere
                                                              : name == "blobs"   ? blobs
                                                              : name == "engine"  ? engine
                                                                                  : other;
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x) {
        double val = 0;
        if (kind == cube) {
          val = (x > 0 && y > 0 && z > 0 && x < d[0] - 1 && y < d[1] - 1 && z < d[2] - 1) ? 255 : 0;
        } else if (kind == checker) {
          const int cell = std::max(1, period / 2);
          val = (((x / cell) + (y / cell) + (z / cell)) % 2) ? 0 : 255;
        } else if (kind == sphere) {
          const double r = std::sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz));
          const double R = 0.45 * side;
          val = r < R ? 255.0 * (1.0 - r / R) : 0;
        } else if (kind == blobs) {
          // Smooth and asymmetric: three Gaussian blobs of different sizes and peaks.
          const double u = x / double(d[0]), w = y / double(d[1]), t = z / double(d[2]);
          struct B { double x, y, z, r, peak; };
          const B blobs[] = {{0.35, 0.4, 0.45, 0.16, 255}, {0.68, 0.62, 0.4, 0.1, 180}, {0.5, 0.3, 0.72, 0.07, 220}};
          for (const B& b : blobs) {
            const double r2 = ((u - b.x) * (u - b.x) + (w - b.y) * (w - b.y) + (t - b.z) * (t - b.z)) / (b.r * b.r);
            val += b.peak * std::exp(-r2);
          }
          val = std::min(val, 255.0);
        } else if (kind == engine) {
          // A block (walls of density 200 around a core of 110) with bores along y and x of
          // different radii (empty, or filled with a 60 liner), and a ribbed top.
          const double u = x / double(d[0]), w = y / double(d[1]), t = z / double(d[2]);
          const bool in_block = u > 0.1 && u < 0.9 && w > 0.15 && w < 0.85 && t > 0.2 && t < 0.8;
          if (in_block) {
            const bool wall = u < 0.16 || u > 0.84 || w < 0.21 || w > 0.79 || t < 0.26 || t > 0.74;
            val = wall ? 200 : 110;
            for (int b = 0; b < 3; ++b) {  // three vertical bores (along y)
              const double bx = 0.3 + 0.2 * b, bz = 0.5;
              const double rr = std::hypot(u - bx, t - bz);
              if (rr < 0.07) val = 0;
              else if (rr < 0.085) val = 60;
            }
            const double rh = std::hypot(w - 0.5, t - 0.35);  // a horizontal bore (along x)
            if (rh < 0.05) val = 0;
            if (w > 0.79 && std::fmod(u * 20.0, 2.0) < 0.8) val = 240;  // ribs
          }
          if (u > 0.4 && u < 0.6 && w > 0.05 && w <= 0.15 && t > 0.4 && t < 0.6) val = 160;  // a boss
        }
        v.at(x, y, z) = static_cast<uint16_t>(std::lround(val));
      }
  return v;
}

std::vector<Volume> build_mipmaps(const Volume& v, int levels) {
  std::vector<Volume> out;
  out.push_back(v);
  for (int l = 1; l < levels; ++l) {
    const Volume& p = out.back();
    std::array<int, 3> d{std::max(1, (p.dims[0] + 1) / 2), std::max(1, (p.dims[1] + 1) / 2), std::max(1, (p.dims[2] + 1) / 2)};
    Volume q(d[0], d[1], d[2], p.bits);
    for (int z = 0; z < d[2]; ++z)
      for (int y = 0; y < d[1]; ++y)
        for (int x = 0; x < d[0]; ++x) {
          int sum = 0, n = 0;
          for (int dz = 0; dz < 2; ++dz)
            for (int dy = 0; dy < 2; ++dy)
              for (int dx = 0; dx < 2; ++dx) {
                const int X = 2 * x + dx, Y = 2 * y + dy, Z = 2 * z + dz;
                if (X < p.dims[0] && Y < p.dims[1] && Z < p.dims[2]) {
                  sum += p.at(X, Y, Z);
                  ++n;
                }
              }
          q.at(x, y, z) = static_cast<uint16_t>((sum + n / 2) / n);
        }
    out.push_back(std::move(q));
  }
  return out;
}

}  // namespace ppconv
