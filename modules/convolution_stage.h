// ppconv — one multiply-add stage of a 1D convolution group (Fig. 6(d)), with its tap path:
// the lateral input L_s (the voxel or partial result that came s pipelines over the ring), the
// folding delays (1 each) and the left-folding delay (V/N_p) on it, and the folding selector that
// picks the aligned copy (Fig. 8(c)): A - f folding delays, after the left-folding delay when the
// tap crosses the row's wrap (m + s >= V).
#pragma once
#include <string>
#include <vector>

#include "modules/arch.h"
#include "modules/delay_line.h"

namespace ppconv::arch {

enum class TapPath : uint8_t { direct, folded, left_folded };

class ConvolutionStage {
 public:
  // Stage s of a group in pipeline p of N_p, rows of V voxels: its tap crosses f = (p + s) / N_p
  // folds, fixed by the wiring.
  ConvolutionStage(const std::string& name, int s, int A, int left_fold_len, int p, int Np, int V)
      : s_(s), A_(A), wrap_(V - s), x_(size_t(A - (p + s) / Np)), folded_((p + s) / Np != 0), fold_(size_t(A) + 1),
        left_(name + ".left_folding_delay", left_fold_len), left_fold_(size_t(A > 0 ? A : 1)), nfold_(fold_.size()),
        nleft_(left_fold_.size()) {}
  // One clock: takes this cycle's lateral input L_s and returns the tap aligned for the chain
  // whose own element has skew index m (the selector); `path` reports the choice. The reference
  // holds until the next clock.
  const Element& tap(const Element& lateral, int m, TapPath* path) {
    // histories (rings): fold(x) = L_s(t - x), left(x) = L_s(t - V/N_p - x)
    head_ = head_ == 0 ? nfold_ - 1 : head_ - 1;
    fold_[head_] = lateral;
    lhead_ = lhead_ == 0 ? nleft_ - 1 : lhead_ - 1;
    left_.step(lateral, &left_fold_[lhead_]);
    if (m >= wrap_) {  // m + s >= V: the tap crosses the row's wrap
      *path = TapPath::left_folded;
      size_t at = lhead_ + x_;
      if (at >= nleft_) at -= nleft_;
      return left_fold_[at];
    }
    *path = folded_ ? TapPath::folded : TapPath::direct;
    return fold(int(x_));
  }
  const DelayLine& left_folding_delay() const { return left_; }
  // The folding delay registers: fold(x) is L_s delayed by x (x = 0 .. A), one cycle apart.
  const Element& fold(int x) const {
    size_t at = head_ + size_t(x);
    if (at >= nfold_) at -= nfold_;
    return fold_[at];
  }
  int index() const { return s_; }

 private:
  int s_, A_, wrap_;
  size_t x_;     // A - f: the folding delays the aligned copy has passed
  bool folded_;  // f > 0
  std::vector<Element> fold_;       // the folding delays, 1 cycle each (a ring from head_)
  DelayLine left_;                  // the left-folding delay, V/N_p
  std::vector<Element> left_fold_;  // after it, up to A - 1 folding delays (a ring from lhead_)
  size_t nfold_, nleft_;            // their lengths
  size_t head_ = 0, lhead_ = 0;
};

}  // namespace ppconv::arch
