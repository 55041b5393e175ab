#include "modules/deskew.h"

namespace ppconv::arch {

Deskew::Deskew(sc_core::sc_module_name name, const Geometry& g) : sc_module(name), geo_(g) {
  in.init(g.Np);
  out.init(g.Np);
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
    lanes[size_t(mod(e.si, geo_.Np))] = e;  // distinct slots of one row: distinct lanes
  }
  for (int n = 0; n < geo_.Np; ++n) out[size_t(n)].write(lanes[size_t(n)]);
  ++cycle_;
}

}  // namespace ppconv::arch
