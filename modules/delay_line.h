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
  DelayLineT(std::string name, long capacity)
      : name_(std::move(name)), cap_(capacity), buf_(size_t(capacity) + 2, T{}) {}  // + the fault's spare word, + the wire
  const std::string& name() const { return name_; }
  long capacity() const { return cap_; }
  long length() const { return long(n_); }
  // Programs the length (at frame start): 0 .. capacity + 1; the line's contents are cleared.
  bool set_length(long n) {
    if (n < 0 || n > cap_ + 1) return false;
    n_ = size_t(n);
    pos_ = 0;
    std::fill(buf_.begin(), buf_.begin() + long(n_) + 1, T{});
    return true;
  }
  // One clock: the line takes `in` and *out is the element that entered length() cycles ago (in
  // and out are distinct registers; length 0 is a wire). The ring holds length() + 1 words, so a
  // line uses only the memory its programmed length needs.
  void step(const T& in, T* out) {
    buf_[pos_] = in;
    pos_ = pos_ == n_ ? 0 : pos_ + 1;  // the oldest word, written length() cycles ago
    *out = buf_[pos_];
  }

 private:
  std::string name_;
  long cap_ = 0;
  std::vector<T> buf_;  // a ring of length() + 1 words: written at pos, read length() behind it
  size_t n_ = 0, pos_ = 0;
};

// The stage delays (j-, k-delay) and the folding delay on the own element carry chains; the
// left-folding delay carries taps.
using DelayLine = DelayLineT<Element>;
using TapDelayLine = DelayLineT<Tap>;

}  // namespace ppconv::hw
