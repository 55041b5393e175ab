// ppconv — a linear float RGBA image (premultiplied colour, as compositing produces it).
#pragma once
#include <array>
#include <cstddef>
#include <vector>

namespace ppconv {

struct Image {
  int width = 0, height = 0;
  std::vector<std::array<float, 4>> px;  // row-major, row 0 at the top

  Image() = default;
  Image(int w, int h) : width(w), height(h), px(static_cast<size_t>(w) * h, {0, 0, 0, 0}) {}
  std::array<float, 4>& at(int x, int y) { return px[static_cast<size_t>(y) * width + x]; }
  const std::array<float, 4>& at(int x, int y) const { return px[static_cast<size_t>(y) * width + x]; }
};

// Error between two images of the same size over the RGBA channels. PSNR uses a peak of 1.
struct ImageError {
  double max_abs = 0, rmse = 0, psnr_db = 0;  // psnr_db is +inf for identical images
};
ImageError compare_images(const Image& a, const Image& b);

}  // namespace ppconv
