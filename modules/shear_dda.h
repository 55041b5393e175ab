// ppconv — the shear block (paper section 5.2): it generates the resampling position (the ray a
// voxel slot serves, and the weight phase) of each slot with DDAs: per slice the host loads the
// DDA constants (format.h step 2); along a row the DDA of pipeline p steps by N_p slots per
// cycle with one add (T += N_p D), no multiply. slot() returns T0 + i D directly, which that
// add reaches exactly (integers; test ShearDDA.IncrementalStepsReachTheDirectValue). One
// ShearDDA holds the per-slice constants all pipelines share.
// The weight generator turns a phase into the M stage weights (format.h step 3).
#pragma once
#include <vector>

#include "golden/dda.h"
#include "golden/kernel.h"
#include "modules/arch.h"

namespace ppconv::arch {

struct SlotInfo {
  int slot = 0;        // real slot along the axis
  int64_t ray = 0;     // base-plane ray (u or w)
  bool enabled = false;
  int phase = 0;
};

class ShearDDA {
 public:
  ShearDDA(const Geometry& g, const Config& cfg, const Factorization& fz);
  // The slot's ray and phase on slice k (k clamped into the volume for padding and preamble),
  // from a table the DDA fills once per slice (the value of T0 + slot D, format.h step 2).
  const SlotInfo& slot(Axis axis, int slot, int k) const {
    return table_[size_t(axis == kI ? 0 : 1)][size_t(clamp_k(k)) * size_t(geo_.V) + size_t(slot)];
  }
  // The incremental form the hardware uses: the DDA value of slot n + N_p from that of slot n.
  int64_t dda_value(Axis axis, int slot, int k) const;
  int64_t dda_step(int k) const { return int64_t(geo_.Np) * dda_[clamp_k(k)].D; }
  // Stage weights (M values, real tap order) for a phase on slice k; the k-sample's phase is
  // fixed (k_phase).
  const int* weights(int phase, int k) const {
    return &wtab_[(per_slice_ ? size_t(clamp_k(k)) * wstride_ : 0) + size_t(phase) * size_t(geo_.M)];
  }
  int k_phase() const { return kphase_; }
  int clamp_k(int k) const { return k < 0 ? 0 : (k >= geo_.N[kK] ? geo_.N[kK] - 1 : k); }

 private:
  const Geometry& geo_;
  Kernel kernel_;
  int P_ = 8, W_ = 10, kphase_ = 0;
  std::vector<SliceDDA> dda_;
  std::vector<SlotInfo> table_[2];  // [i or j][slice * V + slot]
  SlotInfo compute(Axis axis, int slot, int k) const;
  // weights: [slice or 0][phase][l]
  std::vector<int> wtab_;
  size_t wstride_ = 0;
  bool per_slice_ = false;
};

}  // namespace ppconv::arch
