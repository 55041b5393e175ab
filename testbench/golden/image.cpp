#include "golden/image.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ppconv {

ImageError compare_images(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("images differ in size");
  ImageError e;
  double sq = 0;
  for (size_t i = 0; i < a.px.size(); ++i)
    for (int c = 0; c < 4; ++c) {
      const double d = double(a.px[i][c]) - double(b.px[i][c]);
      e.max_abs = std::max(e.max_abs, std::fabs(d));
      sq += d * d;
    }
  const double n = double(a.px.size()) * 4;
  e.rmse = n > 0 ? std::sqrt(sq / n) : 0;
  e.psnr_db = e.rmse > 0 ? 20 * std::log10(1.0 / e.rmse) : std::numeric_limits<double>::infinity();
  return e;
}

}  // namespace ppconv
