#include "modules/compositor.h"


namespace ppconv::arch {

Compositor::Compositor(sc_core::sc_module_name name, const Geometry& g, const Formats& fmt, const TransferFunction& tf,
                       int base_w, int base_h, bool enabled)
    : sc_module(name), geo_(g), buf_(fmt, tf, base_w, base_h), enabled_(enabled), vmax_((1 << fmt.voxel_bits) - 1) {
  lane_en.init(g.Np);
  lane_u.init(g.Np);
  lane_w.init(g.Np);
  lane_s.init(g.Np);
  SC_HAS_PROCESS(Compositor);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

void Compositor::tick() {
  for (int n = 0; n < geo_.Np; ++n) {
    if (!enabled_ || !lane_en[size_t(n)].read()) continue;
    const int u = lane_u[size_t(n)].read(), w = lane_w[size_t(n)].read();
    const uint32_t v = lane_s[size_t(n)].read();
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
