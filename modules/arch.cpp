#include "modules/arch.h"

namespace ppconv::arch {

Geometry make_geometry(const Config& cfg, const Factorization& fz) {
  Geometry g;
  g.V = cfg.V;
  g.Np = cfg.Np;
  g.M = cfg.M;
  g.N[kI] = fz.Ni;
  g.N[kJ] = fz.Nj;
  g.N[kK] = fz.Nk;
  g.mirror_k = fz.mirror_k;
  g.d = fz.mirror_k ? -1 : 1;
  g.c0 = g.d > 0 ? 0 : mod(2L - fz.Nk, g.V);
  g.off = cfg.kernel.first_tap_offset();
  g.off_v = g.d > 0 ? g.off : -(g.M - 1 + g.off);
  g.off_vk = g.off;
  g.A = g.M > 1 ? (g.M - 1 + g.Np - 1) / g.Np : 0;
  // With M - 1 <= N_p, A is 1: the worst pipeline's taps cross one fold. (M = 1 has no taps.)
  if (g.M > 1 && g.A < 1) g.A = 1;
  g.cycles_per_row = g.V / g.Np;
  g.cycles_per_slice = long(g.V) * g.V / g.Np;
  g.axis_obj[kI] = fz.axis_i;
  g.axis_obj[kJ] = fz.axis_j;
  g.axis_obj[kK] = fz.axis_k;
  return g;
}

}  // namespace ppconv::arch
