// ppconv — a delay line (Table 3): a memory of `capacity` words read and written once a cycle,
// whose length the frame programs (the j-delay ROW_CYCLES, the k-delay SLICE_CYCLES, the
// left-folding delay ROW_CYCLES; the folding delay is one register). A line of length n gives at
// its output what entered n cycles before (n = 0: a wire). One spare word beyond the capacity
// lets the fault injection lengthen a full line by one cycle.
#pragma once
#include <algorithm>
#include <string>
#include <vector>

#include "modules/element.h"

namespace ppconv::hw {

template <class T>
class DelayLineT {
 public:
  DelayLineT() = default;
  DelayLineT(std::string name, long capacity) : name_(std::move(name)), cap_(capacity) {
    size_t n = 1;
    while (n < size_t(capacity) + 2) n <<= 1;  // the capacity, the fault's spare word, and the wire
    buf_.assign(n, T{});
    mask_ = n - 1;
  }
  const std::string& name() const { return name_; }
  long capacity() const { return cap_; }
  long length() const { return long(n_); }
  // Programs the length (at frame start): 0 .. capacity + 1; the line's contents are cleared.
  bool set_length(long n) {
    if (n < 0 || n > cap_ + 1) return false;
    n_ = size_t(n);
    pos_ = 0;
    std::fill(buf_.begin(), buf_.end(), T{});
    return true;
  }
  // One clock: the line takes `in` and *out is the element that entered length() cycles ago (in
  // and out are distinct registers; length 0 is a wire).
  void step(const T& in, T* out) {
    buf_[pos_ & mask_] = in;
    *out = buf_[(pos_ - n_) & mask_];
    ++pos_;
  }

 private:
  std::string name_;
  long cap_ = 0;
  std::vector<T> buf_;  // a ring of a power of two words: written at pos, read length() behind it
  size_t mask_ = 0, n_ = 0, pos_ = 0;
};

// The stage delays (j-, k-delay) and the folding delay on the own element carry chains; the
// left-folding delay carries taps.
using DelayLine = DelayLineT<Element>;
using TapDelayLine = DelayLineT<Tap>;

}  // namespace ppconv::hw
