// ppconv — the scenes of the border-slot tests: volumes that fill their box (an opaque cube, a
// 0/255 checkerboard) seen along every principal axis from either side, and the same volume
// padded with empty voxels along the two resampled axes, whose base plane must hold the same
// image moved by whole pixels.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "frontend/render.h"
#include "golden/image.h"

namespace ppconv::border_test {

struct View {
  double yaw, pitch;
};

// Principal axis z, x and y, each from both sides (both slice orders).
inline const std::vector<View>& axis_views() {
  static const std::vector<View> v = {{25, 15}, {205, -15}, {70, 10}, {-110, -10}, {10, 70}, {-10, -70}};
  return v;
}

constexpr int kSide = 28;  // the filled volume's side
constexpr int kPad = 2;    // empty voxels on each side of the padded copy (more than any tap reach)

// The filled volume's voxel at cube coordinates (x, y, z): 255 (the cube) or a checkerboard of
// 2-voxel cells.
inline uint16_t pattern(bool checker, int x, int y, int z) {
  if (!checker) return 255;
  return (((x >> 1) + (y >> 1) + (z >> 1)) & 1) ? 255 : 0;
}

struct Case {
  std::string kernel = "lagrange2";
  View view{25, 15};
  bool perspective = false;
  bool checker = false;
};

// The scene keys of `c` for a volume of `dims` (the phantom's data is replaced by fill()): the eye
// at the same place whatever the padding (the distance is in units of the largest side:
// 4 x 28 = 3.5 x 32 = 112 voxels).
inline std::vector<std::string> sets(const Case& c, bool border, std::array<int, 3> dims = {kSide, kSide, kSide}) {
  const bool padded = std::max({dims[0], dims[1], dims[2]}) > kSide;
  std::vector<std::string> s = {
      "volume.name=cube", "volume.size=[" + std::to_string(dims[0]) + "," + std::to_string(dims[1]) + "," +
                              std::to_string(dims[2]) + "]",
      "kernel.name=" + c.kernel, "view.yaw=" + std::to_string(c.view.yaw), "view.pitch=" + std::to_string(c.view.pitch),
      "view.image=[64,64]", "transfer.opacity=[[0,0.0],[255,0.7]]", "transfer.color=[[0,[1,1,1]],[255,[1,0.6,0.3]]]",
      std::string("hardware.border_slots=") + (border ? "true" : "false"),
      // the same DDA width for both (its automatic width follows the volume's side)
      "format.dda_frac_bits=22"};
  if (c.perspective) {
    s.push_back("view.projection=perspective");
    s.push_back(padded ? "view.distance=3.5" : "view.distance=4");
  }
  return s;
}

// Fills p's volume: the cube of side kSide at offset lo, empty voxels around it.
inline void fill(Prepared& p, bool checker, std::array<int, 3> lo = {0, 0, 0}) {
  const auto& d = p.volume.dims;
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x) {
        const int cx = x - lo[0], cy = y - lo[1], cz = z - lo[2];
        const bool in = cx >= 0 && cy >= 0 && cz >= 0 && cx < kSide && cy < kSide && cz < kSide;
        p.volume.at(x, y, z) = in ? pattern(checker, cx, cy, cz) : 0;
      }
}

// The scene of `c`: the filled cube of side kSide, or (pad_axes given) the same cube inside a
// volume kPad voxels larger on each side along those axes.
inline Prepared scene(const Case& c, bool border, std::array<int, 2> pad_axes = {-1, -1},
                      const std::vector<std::string>& extra = {}) {
  std::array<int, 3> dims{kSide, kSide, kSide}, lo{0, 0, 0};
  for (int a : pad_axes)
    if (a >= 0) dims[size_t(a)] += 2 * kPad, lo[size_t(a)] = kPad;
  std::vector<std::string> s = sets(c, border, dims);
  s.insert(s.end(), extra.begin(), extra.end());
  Prepared p = prepare(load_scene("builtin:sphere256", s));
  fill(p, c.checker, lo);
  return p;
}

// The padded scene of `c` for the unpadded `p`: padded along p's i and j axes.
inline Prepared padded_scene(const Case& c, const Prepared& p, bool border = false,
                             const std::vector<std::string>& extra = {}) {
  return scene(c, border, {p.fz.axis_i, p.fz.axis_j}, extra);
}

struct Difference {
  double inside = 0;   // max |a - b| over a's pixels and the padded pixels they map to
  double outside = 0;  // max value of the padded base plane's pixels no pixel of a maps to
  bool aligned = true; // a's pixel grid maps onto the padded one by whole pixels
};

// a: the base plane of the filled volume (factorisation fa); b: of the padded one (fb).
inline Difference compare_shifted(const Image& a, const Factorization& fa, const Image& b, const Factorization& fb) {
  Difference d;
  const double su = fb.Ti - fa.Ti + kPad, sw = fb.Tj - fa.Tj + kPad;
  // (whole numbers up to the rounding of the two offsets' sums)
  if (std::fabs(su - std::round(su)) > 1e-9 || std::fabs(sw - std::round(sw)) > 1e-9 || fa.axis_k != fb.axis_k ||
      fa.mirror_k != fb.mirror_k) {
    d.aligned = false;
    return d;
  }
  const int du = int(std::lround(su)), dw = int(std::lround(sw));
  std::vector<uint8_t> hit(size_t(b.width) * size_t(b.height), 0);
  for (int w = 0; w < a.height; ++w)
    for (int u = 0; u < a.width; ++u) {
      const int ub = u + du, wb = w + dw;
      const bool in = ub >= 0 && wb >= 0 && ub < b.width && wb < b.height;
      for (int ch = 0; ch < 4; ++ch) {
        const double vb = in ? b.at(ub, wb)[size_t(ch)] : 0.0;
        d.inside = std::max(d.inside, std::fabs(double(a.at(u, w)[size_t(ch)]) - vb));
      }
      if (in) hit[size_t(wb) * size_t(b.width) + size_t(ub)] = 1;
    }
  for (int w = 0; w < b.height; ++w)
    for (int u = 0; u < b.width; ++u)
      if (!hit[size_t(w) * size_t(b.width) + size_t(u)])
        for (int ch = 0; ch < 4; ++ch) d.outside = std::max(d.outside, double(std::fabs(b.at(u, w)[size_t(ch)])));
  return d;
}

}  // namespace ppconv::border_test
