// golden-fixed: bit-exact with the hardware (format.h), slot by slot.
#include <algorithm>
#include <vector>

#include "golden/composite.h"
#include "golden/dda.h"
#include "golden/shearwarp.h"

namespace ppconv {

ShearWarpResult shearwarp_fixed(const Volume& vol, const Factorization& fz, const Kernel& kr, const Formats& fm,
                                const TransferFunction& tf, FixedSampleSink* sink) {
  const int M = kr.M, off = kr.first_tap_offset();
  const int Ni = fz.Ni, Nj = fz.Nj, Nk = fz.Nk;
  const int W = fm.weight_frac_bits, G = fm.guard_bits, P = fm.phase_bits, F = fm.dda_frac_bits;
  const int SB = fm.stage_bits();
  const int vmax = (1 << fm.voxel_bits) - 1;
  FixedCompositor comp(fm, tf, fz.base_w, fz.base_h);
  ShearWarpResult res;

  std::array<long, 3> stride{1, long(vol.dims[0]), long(vol.dims[0]) * vol.dims[1]};
  const long st_i = stride[fz.axis_i], st_j = stride[fz.axis_j];
  const long st_k = fz.mirror_k ? -stride[fz.axis_k] : stride[fz.axis_k];
  const long k_origin = fz.mirror_k ? long(fz.Nk - 1) * stride[fz.axis_k] : 0;

  const size_t slot_n = size_t(Ni) * Nj;
  const int ahead = M - 1 + off;  // slices of b needed past k
  std::vector<std::vector<int64_t>> ring(M, std::vector<int64_t>(slot_n, 0));
  std::vector<std::vector<SlotRay>> ri(M), rj(M);
  std::vector<SliceDDA> dda(M);
  std::vector<int64_t> a(slot_n);
  std::vector<int> wi(size_t(Ni) * M), wj(size_t(Nj) * M), wk(M);

  for (int kp = 0; kp < Nk + ahead; ++kp) {
    if (kp < Nk) {
      const int rs = kp % M;
      const SliceDDA s = slice_dda(fz, kr, F, kp);
      dda[rs] = s;
      ri[rs].resize(Ni);
      rj[rs].resize(Nj);
      for (int i = 0; i < Ni; ++i) {
        ri[rs][i] = slot_ray(s, s.T0i, i, P);
        fixed_weights(kr, ri[rs][i].phase, P, s.inv_sigma(), W, &wi[size_t(i) * M]);
      }
      for (int j = 0; j < Nj; ++j) {
        rj[rs][j] = slot_ray(s, s.T0j, j, P);
        fixed_weights(kr, rj[rs][j].phase, P, s.inv_sigma(), W, &wj[size_t(j) * M]);
      }
      // i-pass
      const long kbase = k_origin + long(kp) * st_k;
      for (int j = 0; j < Nj; ++j) {
        const long rbase = kbase + long(j) * st_j;
        for (int i = 0; i < Ni; ++i) {
          int64_t sum = 0;
          const int* w = &wi[size_t(i) * M];
          for (int l = 0; l < M; ++l) {
            const int ii = i + off + l;
            if (ii >= 0 && ii < Ni) sum += int64_t(w[l]) * vol.data[rbase + long(ii) * st_i];
          }
          a[size_t(j) * Ni + i] = fit_signed(round_shift(sum, W - G, fm.rounding), SB, fm.saturate);
        }
      }
      // j-pass
      auto& b = ring[rs];
      for (int j = 0; j < Nj; ++j) {
        const int* w = &wj[size_t(j) * M];
        for (int i = 0; i < Ni; ++i) {
          int64_t sum = 0;
          for (int m = 0; m < M; ++m) {
            const int jj = j + off + m;
            if (jj >= 0 && jj < Nj) sum += int64_t(w[m]) * a[size_t(jj) * Ni + i];
          }
          b[size_t(j) * Ni + i] = fit_signed(round_shift(sum, W, fm.rounding), SB, fm.saturate);
        }
      }
    }
    const int k = kp - ahead;
    if (k < 0) continue;
    // k-pass and compositing of slice k
    const int ks = k % M;
    fixed_weights(kr, k_phase(kr, P), P, dda[ks].inv_sigma(), W, wk.data());
    for (int j = 0; j < Nj; ++j) {
      const SlotRay& ry = rj[ks][j];
      if (!ry.enabled) continue;
      for (int i = 0; i < Ni; ++i) {
        const SlotRay& rx = ri[ks][i];
        if (!rx.enabled) continue;
        int64_t sum = 0;
        for (int n = 0; n < M; ++n) {
          const int kk = k + off + n;
          if (kk >= 0 && kk < Nk) sum += int64_t(wk[n]) * ring[kk % M][size_t(j) * Ni + i];
        }
        const int s = int(std::clamp<int64_t>(round_shift(sum, W + G, fm.rounding), 0, vmax));
        if (rx.ray < 0 || rx.ray >= fz.base_w || ry.ray < 0 || ry.ray >= fz.base_h) continue;  // cannot happen
        ++res.samples;
        const int u = int(rx.ray), w = int(ry.ray);
        if (sink) sink->sample(i, j, k, u, w, s);
        comp.composite(u, w, s);
      }
    }
  }
  res.baseplane = comp.image();
  return res;
}

}  // namespace ppconv
