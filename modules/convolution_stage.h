// ppconv — one multiply-add stage of a 1D convolution group (Fig. 6(d)), with its tap path: the
// lateral input L_s (the voxel or partial result that came s pipelines over the ring), the folding
// delays (one register each) and the left-folding delay (ROW_CYCLES) on it, and the folding
// selector that picks the aligned copy (Fig. 8(c)): A - f folding delays, after the left-folding
// delay when the tap crosses the row's wrap (m + s >= EXT_I).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "modules/delay_line.h"
#include "modules/element.h"

namespace ppconv::hw {

enum class TapPath : uint8_t { direct, folded, left_folded };

class ConvolutionStage {
 public:
  // Stage s of a group: A folding delays are built per tap, and a left-folding delay of
  // `left_capacity`.
  ConvolutionStage(const std::string& name, int s, int A, long left_capacity)
      : s_(s), A_(A), left_(name + ".left_folding_delay", left_capacity) {
    size_t n = 1;
    while (n < size_t(A) + 1) n <<= 1;
    fold_.assign(n, Tap{});
    left_fold_.assign(n, Tap{});
    fmask_ = lmask_ = n - 1;
  }
  // Programs the frame: the pipeline's position p in the stream's row (of N_p: the tap crosses
  // f = (p + s) / N_p folds), the row's length EXT_I (where the wrap lies), the left-folding
  // delay's length and whether the selectors are swapped (a fault). False if the length does not fit.
  bool start_frame(int p, int Np, int ext_i, long left_length, bool swap) {
    const int f = (p + s_) / Np;
    x_ = size_t(A_ - f);
    folded_ = f != 0;
    wrap_ = ext_i - s_;
    swap_ = swap;
    for (auto& e : fold_) e = Tap{};
    for (auto& e : left_fold_) e = Tap{};
    pos_ = 0;
    return left_.set_length(left_length);
  }
  // One clock: takes this cycle's lateral input L_s and returns the tap aligned for the chain
  // whose own element has skew index m (the selector); `path` reports the choice. The reference
  // holds until the next clock.
  const Tap& tap(const Tap& lateral, int m, TapPath* path) {
    // histories (power-of-two rings from pos_): fold(x) = L_s(t - x), after the left-folding
    // delay left(x) = L_s(t - ROW_CYCLES - x)
    ++pos_;
    fold_[pos_ & fmask_] = lateral;
    Tap& l = left_fold_[pos_ & lmask_];
    left_.step(lateral, &l);
    bool wrapped = m >= wrap_;  // m + s >= EXT_I: the tap crosses the row's wrap
    if (swap_ && (wrapped || folded_)) wrapped = !wrapped;
    if (wrapped) {
      *path = TapPath::left_folded;
      return left_fold_[(pos_ - x_) & lmask_];
    }
    *path = folded_ ? TapPath::folded : TapPath::direct;
    return fold_[(pos_ - x_) & fmask_];
  }
  const TapDelayLine& left_folding_delay() const { return left_; }
  // The folding delay registers: fold(x) is L_s delayed by x (x = 0 .. A), one cycle apart.
  const Tap& fold(int x) const { return fold_[(pos_ - size_t(x)) & fmask_]; }
  int index() const { return s_; }

 private:
  int s_, A_, wrap_ = 1 << 30;
  size_t x_ = 0;         // A - f: the folding delays the aligned copy has passed
  bool folded_ = false;  // f > 0
  bool swap_ = false;
  std::vector<Tap> fold_;           // the folding delays, 1 cycle each: L_s(t - x) at pos - x
  TapDelayLine left_;               // the left-folding delay, ROW_CYCLES
  std::vector<Tap> left_fold_;      // after it, the folding delays of the left-folded path
  size_t fmask_ = 0, lmask_ = 0, pos_ = 0;
};

}  // namespace ppconv::hw
