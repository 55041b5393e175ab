// ppconv — golden-fixed's classification and compositing (ARCHITECTURE.md "Fixed-point formats",
// steps 5 and 6). The core's rendering pipelines have their own (modules/rendering_pipeline).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "golden/dda.h"
#include "golden/format.h"
#include "golden/image.h"
#include "golden/transfer.h"

namespace ppconv {

// The transfer-function table (format step 5): entry idx holds r, g, b, alpha as unsigned Q1.L,
// rounded to nearest from the transfer function at scalar idx << (voxel_bits - lut_index). The
// frame's input: the driver writes it into the core's LUT.
inline std::vector<std::array<int64_t, 4>> fixed_lut(const Formats& fm, const TransferFunction& tf) {
  const int shift = fm.voxel_bits - fm.lut_index();
  std::vector<std::array<int64_t, 4>> lut(size_t(1) << fm.lut_index());
  const double one = std::ldexp(1.0, fm.lut_bits);
  for (size_t idx = 0; idx < lut.size(); ++idx) {
    const double s = double(idx << shift);
    const auto c = tf.color_at(s);
    for (int ch = 0; ch < 3; ++ch) lut[idx][ch] = std::llround(std::clamp(c[ch], 0.0, 1.0) * one);
    lut[idx][3] = std::llround(std::clamp(tf.alpha_at(s), 0.0, 1.0) * one);
  }
  return lut;
}

class FixedCompositor {
 public:
  FixedCompositor(const Formats& fm, const TransferFunction& tf, int base_w, int base_h)
      : fm_(fm), w_(base_w), h_(base_h), acc_a_(size_t(base_w) * base_h, 0), acc_c_(size_t(base_w) * base_h, {0, 0, 0}) {
    shift_ = fm.voxel_bits - fm.lut_index();
    lut_ = fixed_lut(fm, tf);
  }
  // Composites sample s (already clamped to the voxel range) behind what ray (u, w) holds.
  void composite(int u, int w, int s) {
    const auto& e = lut_[size_t(s >> shift_)];
    const size_t p = size_t(w) * w_ + u;
    const int L = fm_.lut_bits, CA = fm_.alpha_bits, CC = fm_.color_bits;
    const int64_t oneA = int64_t(1) << CA, oneC = int64_t(1) << CC;
    const int64_t t = round_shift((oneA - acc_a_[p]) * e[3], L, fm_.rounding);
    acc_a_[p] = std::min(acc_a_[p] + t, oneA);
    for (int ch = 0; ch < 3; ++ch)
      acc_c_[p][ch] = std::min(acc_c_[p][ch] + round_shift(t * e[ch], CA + L - CC, fm_.rounding), oneC);
  }
  Image image() const {
    Image img(w_, h_);
    for (size_t p = 0; p < img.px.size(); ++p) {
      for (int ch = 0; ch < 3; ++ch) img.px[p][ch] = float(std::ldexp(double(acc_c_[p][ch]), -fm_.color_bits));
      img.px[p][3] = float(std::ldexp(double(acc_a_[p]), -fm_.alpha_bits));
    }
    return img;
  }
  int width() const { return w_; }
  int64_t alpha_acc(int u, int w) const { return acc_a_[size_t(w) * w_ + u]; }
  const std::array<int64_t, 3>& color_acc(int u, int w) const { return acc_c_[size_t(w) * w_ + u]; }
  int height() const { return h_; }

 private:
  Formats fm_;
  int w_, h_, shift_ = 0;
  std::vector<std::array<int64_t, 4>> lut_;
  std::vector<int64_t> acc_a_;
  std::vector<std::array<int64_t, 3>> acc_c_;
};

}  // namespace ppconv
