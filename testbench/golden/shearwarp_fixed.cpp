// golden-fixed: what the hardware computes (ARCHITECTURE.md "Fixed-point formats"), slot by slot,
// in golden's own integer code.
#include <algorithm>
#include <vector>

#include "golden/composite.h"
#include "golden/dda.h"
#include "golden/shearwarp.h"
#include "support/work_meter.h"

namespace ppconv {

ShearWarpResult shearwarp_fixed(const Volume& vol, const Factorization& fz, const Kernel& kr, const Formats& fm,
                                const TransferFunction& tf, FixedSampleSink* sink, bool border, const FixedSlices& win) {
  const int M = kr.M, off = kr.first_tap_offset();
  const int Ni = fz.Ni, Nj = fz.Nj, Nk = fz.Nk;
  const int W = fm.weight_frac_bits, G = fm.guard_bits, P = fm.phase_bits, F = fm.dda_frac_bits;
  const int SB = fm.stage_bits();
  const int vmax = (1 << fm.voxel_bits) - 1;
  FixedCompositor own(fm, tf, fz.base_w, fz.base_h);
  FixedCompositor& comp = win.onto ? *win.onto : own;
  ShearWarpResult res;

  std::array<long, 3> stride{1, long(vol.dims[0]), long(vol.dims[0]) * vol.dims[1]};
  const long st_i = stride[fz.axis_i], st_j = stride[fz.axis_j];
  const long st_k = fz.mirror_k ? -stride[fz.axis_k] : stride[fz.axis_k];
  const long k_origin = fz.mirror_k ? long(fz.Nk - 1) * stride[fz.axis_k] : 0;

  // The slots served along i and j: [0, N), or with the border slots every slot whose taps
  // (slot + off .. slot + off + M - 1) touch the volume, [-(M - 1 + off), N - 1 - off].
  const int lo = border ? -(M - 1 + off) : 0, hi_add = border ? -off : 0;
  const int si_n = Ni - lo + hi_add, sj_n = Nj - lo + hi_add;  // slots along i and j
  const size_t slot_n = size_t(si_n) * size_t(sj_n);
  const int ahead = M - 1 + off;  // slices of b needed past k
  std::vector<std::vector<int64_t>> ring(M, std::vector<int64_t>(slot_n, 0));
  std::vector<std::vector<SlotRay>> ri(M), rj(M);
  std::vector<SliceDDA> dda(M);
  std::vector<int64_t> a(size_t(Nj) * size_t(si_n));  // a of every i-slot on the volume's rows
  std::vector<int> wi(size_t(si_n) * M), wj(size_t(sj_n) * M), wk(M);

  // The slices composited: [k_lo, k_hi]; they need the b of slices k_lo + off .. k_hi + ahead.
  const int k_lo = std::max(0, win.first), k_hi = std::min(Nk - 1, win.last);
  WorkPhase phase("golden-fixed", "slices", uint64_t(Nk));  // (the progress line)
  for (int kp = std::max(0, k_lo + off); kp <= k_hi + ahead; ++kp) {
    if (kp < Nk) {
      work_done();
      const int rs = kp % M;
      const SliceDDA s = slice_dda(fz, kr, F, kp);
      dda[rs] = s;
      ri[rs].resize(size_t(si_n));
      rj[rs].resize(size_t(sj_n));
      for (int x = 0; x < si_n; ++x) {
        ri[rs][size_t(x)] = slot_ray(s, s.T0i, lo + x, P);
        fixed_weights(kr, ri[rs][size_t(x)].phase, P, s.inv_sigma(), W, &wi[size_t(x) * M]);
      }
      for (int y = 0; y < sj_n; ++y) {
        rj[rs][size_t(y)] = slot_ray(s, s.T0j, lo + y, P);
        fixed_weights(kr, rj[rs][size_t(y)].phase, P, s.inv_sigma(), W, &wj[size_t(y) * M]);
      }
      // i-pass: every i-slot on every row of the volume
      const long kbase = k_origin + long(kp) * st_k;
      for (int j = 0; j < Nj; ++j) {
        const long rbase = kbase + long(j) * st_j;
        for (int x = 0; x < si_n; ++x) {
          const int i = lo + x;
          int64_t sum = 0;
          const int* w = &wi[size_t(x) * M];
          for (int l = 0; l < M; ++l) {
            const int ii = i + off + l;
            if (ii >= 0 && ii < Ni) sum += int64_t(w[l]) * vol.data[size_t(rbase + long(ii) * st_i)];
          }
          a[size_t(j) * si_n + size_t(x)] = fit_signed(round_shift(sum, W - G, fm.rounding), SB, fm.saturate);
        }
      }
      // j-pass: every j-slot, from the rows of the volume its taps touch
      auto& b = ring[size_t(rs)];
      for (int y = 0; y < sj_n; ++y) {
        const int j = lo + y;
        const int* w = &wj[size_t(y) * M];
        for (int x = 0; x < si_n; ++x) {
          int64_t sum = 0;
          for (int m = 0; m < M; ++m) {
            const int jj = j + off + m;
            if (jj >= 0 && jj < Nj) sum += int64_t(w[m]) * a[size_t(jj) * si_n + size_t(x)];
          }
          b[size_t(y) * si_n + size_t(x)] = fit_signed(round_shift(sum, W, fm.rounding), SB, fm.saturate);
        }
      }
    }
    const int k = kp - ahead;
    if (k < k_lo) continue;
    // k-pass and compositing of slice k
    const int ks = k % M;
    fixed_weights(kr, k_phase(kr, P), P, dda[size_t(ks)].inv_sigma(), W, wk.data());
    for (int y = 0; y < sj_n; ++y) {
      const SlotRay& ry = rj[size_t(ks)][size_t(y)];
      if (!ry.enabled) continue;
      for (int x = 0; x < si_n; ++x) {
        const SlotRay& rx = ri[size_t(ks)][size_t(x)];
        if (!rx.enabled) continue;
        int64_t sum = 0;
        for (int n = 0; n < M; ++n) {
          const int kk = k + off + n;
          if (kk >= 0 && kk < Nk) sum += int64_t(wk[size_t(n)]) * ring[size_t(kk % M)][size_t(y) * si_n + size_t(x)];
        }
        const int s = int(std::clamp<int64_t>(round_shift(sum, W + G, fm.rounding), 0, vmax));
        // (a ray off the base plane: disabled, as the core's enable logic does)
        if (rx.ray < 0 || rx.ray >= fz.base_w || ry.ray < 0 || ry.ray >= fz.base_h) continue;
        ++res.samples;
        const int u = int(rx.ray), w = int(ry.ray);
        if (sink) sink->sample(lo + x, lo + y, k, u, w, s);
        comp.composite(u, w, s);
      }
    }
  }
  res.baseplane = comp.image();
  return res;
}

}  // namespace ppconv
