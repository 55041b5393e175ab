// ppconv — the transfer function: piecewise-linear opacity and colour over the scalar range.
#pragma once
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
  // Scalar s is clamped to [0, max_value] first.
  std::array<float, 4> lookup(float s) const;
};

}  // namespace ppconv
