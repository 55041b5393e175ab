#include "modules/deskew.h"

namespace ppconv::arch {

Deskew::Deskew(sc_core::sc_module_name name, const Geometry& g) : sc_module(name), geo_(g) {
  lanes_.resize(size_t(g.Np));
  for (int i = 0; i < g.V; ++i) lane_of_.push_back(i % g.Np);
  in.init(g.Np);
  slot.init(g.Np);
  sample.init(g.Np);
  SC_HAS_PROCESS(Deskew);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

void Deskew::tick() {
  const int Np = geo_.Np;
  const Element** lanes = lanes_.data();
  std::fill(lanes_.begin(), lanes_.end(), nullptr);
  for (int n = 0; n < Np; ++n) {
    const Element& e = in[size_t(n)].read();
    if (e.last && frame_end_ < 0) frame_end_ = cycle_;
    if (!sample_enabled(geo_, e)) continue;
    lanes[lane_of_[size_t(slot_i(geo_, e))]] = &e;  // distinct slots of one row: distinct lanes
  }
  for (int n = 0; n < Np; ++n) {
    const Element* e = lanes[n];
    Lane l;  // none: all zero
    if (e) l = {true, slot_i(geo_, *e), slot_j(geo_, *e), slot_k(*e), e->u, e->w, uint32_t(e->v)};
    slot[size_t(n)].write(l.slot_word());
    sample[size_t(n)].write(l.sample_word());
  }
  ++cycle_;
}

}  // namespace ppconv::arch
