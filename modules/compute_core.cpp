#include "modules/compute_core.h"

namespace ppconv::arch {

ComputeCore::ComputeCore(sc_core::sc_module_name name, const Geometry& g, const ShearDDA& shear, const Formats& fmt,
                         TableMode table)
    : sc_module(name), deskew("deskew", g) {
  const int Np = g.Np;
  voxel.init(Np);
  lane_slot.init(Np);
  lane_sample.init(Np);
  pipe.init(Np, [&](const char* n, size_t i) { return new ConvolutionPipeline(n, int(i), g, shear, fmt, table); });
  lateral.init(Np);
  sample.init(Np);
  deskew.clk(clk);
  for (int n = 0; n < Np; ++n) {
    auto& pp = pipe[size_t(n)];
    pp.clk(clk);
    pp.frame_start(frame_start);
    pp.voxel(voxel[size_t(n)]);
    pp.from_right(lateral[size_t((n + 1) % Np)]);  // a ring: neighbours only
    pp.from_left(lateral[size_t((n + Np - 1) % Np)]);
    pp.lateral(lateral[size_t(n)]);
    pp.sample(sample[size_t(n)]);
    deskew.in[size_t(n)](sample[size_t(n)]);
    deskew.slot[size_t(n)](lane_slot[size_t(n)]);
    deskew.sample[size_t(n)](lane_sample[size_t(n)]);
  }
}

}  // namespace ppconv::arch
