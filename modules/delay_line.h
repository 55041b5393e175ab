// ppconv — delay lines (Table 3): the j-delay (V/N_p), the k-delay (V^2/N_p), the
// left-folding delay (V/N_p) and the folding delay (1). A delay line of length n gives at its
// output what entered n cycles before (n = 0: a wire).
#pragma once
#include <string>
#include <vector>

#include "modules/arch.h"

namespace ppconv::arch {

class DelayLine {
 public:
  DelayLine() = default;
  DelayLine(std::string name, int length) : name_(std::move(name)), buf_(size_t(length)), n_(size_t(length)) {}
  int length() const { return int(buf_.size()); }
  const std::string& name() const { return name_; }
  // One clock: *out = the element that entered length() cycles ago; the line takes `in`
  // (in and out are distinct registers).
  void step(const Element& in, Element* out) {
    if (n_ == 0) {
      *out = in;
    } else {
      Element& cell = buf_[pos_];
      *out = cell;
      cell = in;
      if (++pos_ == n_) pos_ = 0;
    }
  }
  size_t bits(int value_bits) const { return buf_.size() * size_t(value_bits); }

 private:
  std::string name_;
  std::vector<Element> buf_;
  size_t n_ = 0, pos_ = 0;
};

}  // namespace ppconv::arch
