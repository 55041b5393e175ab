#include "modules/compute_core.h"

namespace ppconv::arch {

ComputeCore::ComputeCore(sc_core::sc_module_name name, const Geometry& g, const ShearDDA& shear, const Formats& fmt,
                         TableMode table)
    : sc_module(name), deskew("deskew", g) {
  const int Np = g.Np;
  voxel.init(Np);
  lane_en.init(Np);
  lane_i.init(Np);
  lane_j.init(Np);
  lane_k.init(Np);
  lane_u.init(Np);
  lane_w.init(Np);
  lane_s.init(Np);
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
    deskew.en[size_t(n)](lane_en[size_t(n)]);
    deskew.i[size_t(n)](lane_i[size_t(n)]);
    deskew.j[size_t(n)](lane_j[size_t(n)]);
    deskew.k[size_t(n)](lane_k[size_t(n)]);
    deskew.u[size_t(n)](lane_u[size_t(n)]);
    deskew.w[size_t(n)](lane_w[size_t(n)]);
    deskew.s[size_t(n)](lane_s[size_t(n)]);
  }
}

}  // namespace ppconv::arch
