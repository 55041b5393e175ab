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
      : fm_(fm), w_(base_w), h_(base_h), acc_(size_t(base_w) * base_h) {
    shift_ = fm.voxel_bits - fm.lut_index();
    lut_ = fixed_lut(fm, tf);
  }
  // Composites sample s (already clamped to the voxel range) behind what ray (u, w) holds.
  void composite(int u, int w, int s) {
    const auto& e = lut_[size_t(s >> shift_)];
    Acc& acc = acc_[size_t(w) * w_ + u];
    const int L = fm_.lut_bits, CA = fm_.alpha_bits, CC = fm_.color_bits;
    const int64_t oneA = int64_t(1) << CA, oneC = int64_t(1) << CC;
    const int64_t t = round_shift((oneA - acc.a) * e[3], L, fm_.rounding);
    acc.a = int32_t(std::min(acc.a + t, oneA));
    for (int ch = 0; ch < 3; ++ch)
      acc.c[ch] = int32_t(std::min(acc.c[ch] + round_shift(t * e[ch], CA + L - CC, fm_.rounding), oneC));
  }
  Image image() const {
    Image img(w_, h_);
    for (size_t p = 0; p < img.px.size(); ++p) {
      for (int ch = 0; ch < 3; ++ch) img.px[p][ch] = float(std::ldexp(double(acc_[p].c[ch]), -fm_.color_bits));
      img.px[p][3] = float(std::ldexp(double(acc_[p].a), -fm_.alpha_bits));
    }
    return img;
  }
  int width() const { return w_; }
  // A ray's accumulators set from outside: a base plane that holds the slices composited before
  // (a window of slices continues from it, ARCHITECTURE.md "A window of slices").
  void set_acc(int u, int w, int64_t a, const std::array<int64_t, 3>& c) {
    Acc& acc = acc_[size_t(w) * w_ + u];
    acc.a = int32_t(a);
    for (int ch = 0; ch < 3; ++ch) acc.c[ch] = int32_t(c[size_t(ch)]);
  }
  // The same from an image of this format (image(): its values are exact binary fractions).
  void load(const Image& img) {
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        const auto& px = img.px[size_t(y) * size_t(w_) + size_t(x)];
        set_acc(x, y, std::llround(std::ldexp(double(px[3]), fm_.alpha_bits)),
                {std::llround(std::ldexp(double(px[0]), fm_.color_bits)), std::llround(std::ldexp(double(px[1]), fm_.color_bits)),
                 std::llround(std::ldexp(double(px[2]), fm_.color_bits))});
      }
  }
  int64_t alpha_acc(int u, int w) const { return acc_[size_t(w) * w_ + u].a; }
  std::array<int64_t, 3> color_acc(int u, int w) const {
    const Acc& acc = acc_[size_t(w) * w_ + u];
    return {acc.c[0], acc.c[1], acc.c[2]};
  }
  int height() const { return h_; }

 private:
  Formats fm_;
  int w_, h_, shift_ = 0;
  std::vector<std::array<int64_t, 4>> lut_;
  struct Acc {  // one ray's accumulators (Q1.A, Q1.C: at most 2^24, format.cpp)
    int32_t a = 0, c[3] = {0, 0, 0};
  };
  std::vector<Acc> acc_;
};

}  // namespace ppconv
