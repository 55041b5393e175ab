#include "modules/compositor.h"

#include "modules/deskew.h"

namespace ppconv::arch {

Compositor::Compositor(sc_core::sc_module_name name, const Geometry& g, const Formats& fmt, const TransferFunction& tf,
                       int base_w, int base_h, bool enabled)
    : sc_module(name), geo_(g), buf_(fmt, tf, base_w, base_h), enabled_(enabled), vmax_((1 << fmt.voxel_bits) - 1) {
  lane.init(g.Np);
  SC_HAS_PROCESS(Compositor);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

void Compositor::tick() {
  for (int n = 0; n < geo_.Np; ++n) {
    const Element& e = lane[size_t(n)].read();
    if (!enabled_ || !sample_enabled(geo_, e)) continue;
    if (e.v < 0 || e.v > vmax_ || e.u < 0 || e.w < 0 || e.u >= buf_.width() || e.w >= buf_.height()) {
      SC_REPORT_ERROR("ppconv/compositor", "sample outside the voxel range or the base plane");
      continue;
    }
    buf_.composite(e.u, e.w, int(e.v));
    ++samples_;
    last_ = cycle_;
  }
  ++cycle_;
}

}  // namespace ppconv::arch
