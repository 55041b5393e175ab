#include "modules/shear_dda.h"

namespace ppconv::arch {

ShearDDA::ShearDDA(const Geometry& g, const Config& cfg, const Factorization& fz)
    : geo_(g), kernel_(cfg.kernel), P_(cfg.fmt.phase_bits), W_(cfg.fmt.weight_frac_bits) {
  kphase_ = ppconv::k_phase(kernel_, P_);
  for (int k = 0; k < g.N[kK]; ++k) dda_.push_back(slice_dda(fz, kernel_, cfg.fmt.dda_frac_bits, k));
  for (int a = 0; a < 2; ++a) {
    table_[a].resize(size_t(g.N[kK]) * size_t(g.V));
    for (int k = 0; k < g.N[kK]; ++k)
      for (int n = 0; n < g.V; ++n) table_[a][size_t(k) * size_t(g.V) + size_t(n)] = compute(Axis(a), n, k);
  }
  per_slice_ = kernel_.antialiasing();
  const int tables = per_slice_ ? g.N[kK] : 1;
  wstride_ = size_t(1 << P_) * size_t(g.M);
  wtab_.assign(size_t(tables) * wstride_, 0);
  for (int t = 0; t < tables; ++t)
    for (int ph = 0; ph < (1 << P_); ++ph)
      fixed_weights(kernel_, ph, P_, dda_[t].inv_sigma(), W_, &wtab_[size_t(t) * wstride_ + size_t(ph) * g.M]);
}

SlotInfo ShearDDA::compute(Axis axis, int slot, int k) const {
  const SliceDDA& s = dda_[clamp_k(k)];
  const SlotRay r = slot_ray(s, axis == kI ? s.T0i : s.T0j, slot, P_);
  SlotInfo o;
  o.slot = slot;
  o.ray = r.ray;
  o.enabled = r.enabled && slot >= 0 && slot < geo_.N[axis];
  o.phase = r.phase;
  return o;
}

int64_t ShearDDA::dda_value(Axis axis, int slot, int k) const {
  const SliceDDA& s = dda_[clamp_k(k)];
  return (axis == kI ? s.T0i : s.T0j) + int64_t(slot) * s.D;
}


}  // namespace ppconv::arch
