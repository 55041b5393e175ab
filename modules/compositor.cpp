#include "modules/compositor.h"


namespace ppconv::arch {

Compositor::Compositor(sc_core::sc_module_name name, const Geometry& g, const Formats& fmt, const TransferFunction& tf,
                       int base_w, int base_h, bool enabled)
    : sc_module(name), geo_(g), buf_(fmt, tf, base_w, base_h), enabled_(enabled), vmax_((1 << fmt.voxel_bits) - 1) {
  lane_slot.init(g.Np);
  lane_sample.init(g.Np);
  SC_HAS_PROCESS(Compositor);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

void Compositor::tick() {
  for (int n = 0; n < geo_.Np; ++n) {
    const uint64_t slot = lane_slot[size_t(n)].read();
    if (!enabled_ || !(slot >> 63)) continue;
    const Lane l = Lane::unpack(slot, lane_sample[size_t(n)].read());
    const int u = l.u, w = l.w;
    const uint32_t v = l.s;
    if (v > uint32_t(vmax_) || u < 0 || w < 0 || u >= buf_.width() || w >= buf_.height()) {
      SC_REPORT_ERROR("ppconv/compositor", "sample outside the voxel range or the base plane");
      continue;
    }
    buf_.composite(u, w, int(v));
    ++samples_;
    last_ = cycle_;
  }
  ++cycle_;
}

}  // namespace ppconv::arch
