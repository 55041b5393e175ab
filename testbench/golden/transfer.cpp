#include "golden/transfer.h"

#include <algorithm>
#include <cmath>

namespace ppconv {
namespace {

template <class T, class F>
T piecewise(const std::vector<std::pair<double, T>>& pts, double s, F lerp, T zero) {
  if (pts.empty()) return zero;
  if (s <= pts.front().first) return pts.front().second;
  if (s >= pts.back().first) return pts.back().second;
  auto hi = std::upper_bound(pts.begin(), pts.end(), s, [](double v, const auto& p) { return v < p.first; });
  auto lo = hi - 1;
  const double t = (s - lo->first) / (hi->first - lo->first);
  return lerp(lo->second, hi->second, t);
}

}  // namespace

double TransferFunction::alpha_at(double s) const {
  return piecewise<double>(opacity, s, [](double a, double b, double t) { return a + (b - a) * t; }, 0.0);
}

std::array<double, 3> TransferFunction::color_at(double s) const {
  return piecewise<std::array<double, 3>>(
      color, s,
      [](const std::array<double, 3>& a, const std::array<double, 3>& b, double t) {
        return std::array<double, 3>{a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
      },
      std::array<double, 3>{1, 1, 1});
}

ClassTable ClassTable::build(const TransferFunction& tf, int max_value) {
  ClassTable t;
  t.max_value = max_value;
  t.rgba.resize(static_cast<size_t>(max_value) + 2);
  for (int s = 0; s <= max_value; ++s) {
    const auto c = tf.color_at(s);
    t.rgba[s] = {float(c[0]), float(c[1]), float(c[2]), float(tf.alpha_at(s))};
  }
  t.rgba[max_value + 1] = t.rgba[max_value];  // guard for interpolation at the top
  return t;
}

}  // namespace ppconv
