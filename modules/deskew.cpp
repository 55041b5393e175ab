#include "modules/deskew.h"

namespace ppconv::arch {

Deskew::Deskew(sc_core::sc_module_name name, const Geometry& g) : sc_module(name), geo_(g) {
  lanes_.resize(size_t(g.Np));
  in.init(g.Np);
  slot.init(g.Np);
  sample.init(g.Np);
  SC_HAS_PROCESS(Deskew);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

void Deskew::tick() {
  std::vector<Element>& lanes = lanes_;
  std::fill(lanes.begin(), lanes.end(), Element{});
  for (int n = 0; n < geo_.Np; ++n) {
    const Element& e = in[size_t(n)].read();
    if (e.last && frame_end_ < 0) frame_end_ = cycle_;
    if (!sample_enabled(geo_, e)) continue;
    lanes[size_t(mod(slot_i(geo_, e), geo_.Np))] = e;  // distinct slots of one row: distinct lanes
  }
  for (int n = 0; n < geo_.Np; ++n) {
    const Element& e = lanes[size_t(n)];
    const bool on = sample_enabled(geo_, e);
    Lane l;
    if (on) l = {true, slot_i(geo_, e), slot_j(geo_, e), slot_k(e), e.u, e.w, uint32_t(e.v)};
    slot[size_t(n)].write(l.slot_word());
    sample[size_t(n)].write(l.sample_word());
  }
  ++cycle_;
}

}  // namespace ppconv::arch
