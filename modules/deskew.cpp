#include "modules/deskew.h"

namespace ppconv::arch {

Deskew::Deskew(sc_core::sc_module_name name, const Geometry& g) : sc_module(name), geo_(g) {
  in.init(g.Np);
  en.init(g.Np);
  i.init(g.Np);
  j.init(g.Np);
  k.init(g.Np);
  u.init(g.Np);
  w.init(g.Np);
  s.init(g.Np);
  SC_HAS_PROCESS(Deskew);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

void Deskew::tick() {
  std::vector<Element> lanes(size_t(geo_.Np));
  for (int n = 0; n < geo_.Np; ++n) {
    const Element& e = in[size_t(n)].read();
    if (e.last && frame_end_ < 0) frame_end_ = cycle_;
    if (!sample_enabled(geo_, e)) continue;
    lanes[size_t(mod(slot_i(geo_, e), geo_.Np))] = e;  // distinct slots of one row: distinct lanes
  }
  for (int n = 0; n < geo_.Np; ++n) {
    const Element& e = lanes[size_t(n)];
    const bool on = sample_enabled(geo_, e);
    en[size_t(n)].write(on);
    i[size_t(n)].write(on ? slot_i(geo_, e) : 0);
    j[size_t(n)].write(on ? slot_j(geo_, e) : 0);
    k[size_t(n)].write(on ? slot_k(e) : 0);
    u[size_t(n)].write(on ? e.u : 0);
    w[size_t(n)].write(on ? e.w : 0);
    s[size_t(n)].write(on ? uint32_t(e.v) : 0u);
  }
  ++cycle_;
}

}  // namespace ppconv::arch
