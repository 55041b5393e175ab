// ppconv — volumes in object space: v(x, y, z), unit spacing, x fastest in memory.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ppconv {

struct Volume {
  std::array<int, 3> dims{0, 0, 0};  // X, Y, Z
  int bits = 8;                      // 8 or 16: the voxel range is [0, 2^bits - 1]
  std::vector<uint16_t> data;        // x fastest

  Volume() = default;
  Volume(int x, int y, int z, int b)
      : dims{x, y, z}, bits(b), data(static_cast<size_t>(x) * y * z, 0) {}
  size_t index(int x, int y, int z) const {
    return (static_cast<size_t>(z) * dims[1] + y) * dims[0] + x;
  }
  uint16_t at(int x, int y, int z) const { return data[index(x, y, z)]; }
  uint16_t& at(int x, int y, int z) { return data[index(x, y, z)]; }
  int max_value() const { return (1 << bits) - 1; }
  size_t voxels() const { return data.size(); }
};

// Loaders. Errors are InputError naming `file` (the scene) and the field.
Volume load_raw(const std::string& path, std::array<int, 3> dims, int bits,
                const std::string& scene_file);
Volume load_den(const std::string& path, const std::string& scene_file);

// Built-in phantoms (ARCHITECTURE.md §1, issue 2), all 8-bit:
//  cube:    an opaque cube filling the volume but a one-voxel empty border;
//  checker: 3D checkerboard of 255/0 cells; `period` voxels per full cycle (cell = period/2);
//  sphere:  a ball of radius 0.45 size with density ramping from 255 at the centre to 0 at
//           the surface (smooth, for the reference comparisons);
//  blobs:   three Gaussian blobs of different sizes and peaks (smooth and asymmetric, for the
//           comparisons with the ray caster, where a sphere would hide a wrong rotation);
//  engine:  a block with walls and cylindrical bores of different densities (Fig. 11 d-f).
Volume make_phantom(const std::string& name, std::array<int, 3> dims, int period);

// Mip-map pyramid (2x2x2 box averages, level 0 is the volume itself), for the ray caster.
std::vector<Volume> build_mipmaps(const Volume& v, int levels);

}  // namespace ppconv
