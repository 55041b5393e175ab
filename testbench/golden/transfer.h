// ppconv — the transfer function: piecewise-linear opacity and colour over the scalar range.
#pragma once
#include <algorithm>
#include <array>
#include <vector>

namespace ppconv {

struct TransferFunction {
  std::vector<std::pair<double, double>> opacity;             // (scalar, alpha), ascending
  std::vector<std::pair<double, std::array<double, 3>>> color;  // (scalar, rgb), ascending

  // Exact piecewise-linear evaluation (clamped at both ends).
  double alpha_at(double s) const;
  std::array<double, 3> color_at(double s) const;
};

// A dense table of the transfer function at every integer scalar 0..max_value, used by the
// float path (with linear interpolation between entries: exact for integer breakpoints) and,
// quantised, by the fixed path. Entries hold (r, g, b, alpha), colour not premultiplied.
struct ClassTable {
  int max_value = 255;
  std::vector<std::array<float, 4>> rgba;
  static ClassTable build(const TransferFunction& tf, int max_value);
  // Scalar s is clamped to [0, max_value] first. (Inline: golden-float calls it per sample.)
  std::array<float, 4> lookup(float s) const {
    s = std::clamp(s, 0.0f, float(max_value));
    const int i = static_cast<int>(s);
    const float f = s - i;
    const auto& a = rgba[size_t(i)];
    const auto& b = rgba[size_t(i) + 1];
    return {a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f, a[3] + (b[3] - a[3]) * f};
  }
};

}  // namespace ppconv
