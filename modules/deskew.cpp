#include "modules/deskew.h"

#include <algorithm>

namespace ppconv::hw {

Deskew::Deskew(sc_core::sc_module_name name, const CoreParams& params, const RegisterFile& regs)
    : sc_module(name), P_(params), regs_(regs), lanes_(size_t(params.Np)) {
  sample_i.init(size_t(params.Np));
  smp_o.init(size_t(params.Np));
  SC_HAS_PROCESS(Deskew);
  SC_METHOD(tick);
  sensitive << clk_i.pos();
  dont_initialize();
}

void Deskew::end_of_elaboration() {
  frame_start_ = link(frame_start_i);
  sample_ = links(sample_i);
  smp_ = links(smp_o);
  last_ = link(last_o);
}

void Deskew::tick() {
  if (frame_start_->read()) {
    shift_ = regs_.fault() == FAULT_DESKEW_LANE ? 1 : 0;
    seen_last_ = false;
  }
  const int Np = P_.Np;
  std::fill(lanes_.begin(), lanes_.end(), nullptr);
  bool last = false;
  for (int n = 0; n < Np; ++n) {
    const Element& e = sample_[size_t(n)]->read();
    if (e.has(kLast) && e.live() && !seen_last_) last = true;
    constexpr uint8_t enabled = kLive | kEi | kEj | kEk;
    if ((e.flags & enabled) != enabled) continue;
    // distinct slots of one row: distinct lanes
    lanes_[size_t((e.si + shift_) & (Np - 1))] = &e;
  }
  if (last) seen_last_ = true;
  for (int n = 0; n < Np; ++n) {
    const Element* e = lanes_[size_t(n)];
    SampleTrace s;  // none: all zero
    if (e) s = {true, e->si, e->sj, e->k, e->u, e->w, uint32_t(e->v)};
    smp_[size_t(n)]->write(s);
  }
  last_->write(last);
}

}  // namespace ppconv::hw
