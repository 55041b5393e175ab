// The 2D warp of the base-plane image to the final image (ARCHITECTURE.md §1): inverse mapping of each
// final pixel centre through the affine (parallel) or projective (perspective) warp, bilinear
// interpolation of the premultiplied base-plane image, zero outside it.
#include "golden/shearwarp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ppconv {

namespace {

// Final pixel (x, y) from `base` through the inverse warp `inv`: bilinear, zero outside it and
// for a ray that never meets the base plane's plane in front of the eye.
void warp_pixel(const Image& base, const Mat3& inv, int x, int y, std::array<float, 4>& o) {
  auto texel = [&](int u, int w) -> std::array<float, 4> {
    if (u < 0 || w < 0 || u >= base.width || w >= base.height) return {0, 0, 0, 0};
    return base.at(u, w);
  };
  const double hu = inv[0][0] * x + inv[0][1] * y + inv[0][2];
  const double hw = inv[1][0] * x + inv[1][1] * y + inv[1][2];
  const double hh = inv[2][0] * x + inv[2][1] * y + inv[2][2];
  if (!(hh > 0)) return;
  const double u = hu / hh, w = hw / hh;
  if (!(u > -1 && w > -1 && u < base.width && w < base.height)) return;
  const int u0 = static_cast<int>(std::floor(u)), w0 = static_cast<int>(std::floor(w));
  const float fu = float(u - u0), fw = float(w - w0);
  const auto a = texel(u0, w0), b = texel(u0 + 1, w0), c = texel(u0, w0 + 1), d = texel(u0 + 1, w0 + 1);
  for (int ch = 0; ch < 4; ++ch)
    o[ch] = (a[ch] * (1 - fu) + b[ch] * fu) * (1 - fw) + (c[ch] * (1 - fu) + d[ch] * fu) * fw;
}

}  // namespace

Image warp_to_final(const Image& base, const Factorization& fz, int width, int height) {
  Image out(width, height);
  const Mat3 inv = invert(fz.warp);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) warp_pixel(base, inv, x, y, out.at(x, y));
  return out;
}

Image warp_parts_to_final(const std::vector<Image>& bases, const std::vector<Factorization>& parts, int width,
                          int height) {
  if (bases.size() != parts.size()) throw std::logic_error("warp_parts_to_final: one base plane per part");
  if (parts.size() == 1) return warp_to_final(bases[0], parts[0], width, height);
  // every pixel from the part that owns its ray (the apron beyond each seam gives the pixels
  // next to it whole footprints)
  std::vector<Mat3> inv;
  for (const Factorization& f : parts) inv.push_back(invert(f.warp));
  Image out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int n = ray_part(parts, x, y);
      if (n >= 0) warp_pixel(bases[size_t(n)], inv[size_t(n)], x, y, out.at(x, y));
    }
  return out;
}

Image baseplane_mosaic(const std::vector<Image>& bases) {
  if (bases.size() == 1) return bases[0];
  int w = 0, h = 0;
  for (const Image& b : bases) w += b.width + (w ? 1 : 0), h = std::max(h, b.height);
  Image out(std::max(1, w), std::max(1, h));
  int x0 = 0;
  for (const Image& b : bases) {
    for (int y = 0; y < b.height; ++y)
      for (int x = 0; x < b.width; ++x) out.at(x0 + x, y) = b.at(x, y);
    x0 += b.width + 1;
  }
  return out;
}

}  // namespace ppconv
