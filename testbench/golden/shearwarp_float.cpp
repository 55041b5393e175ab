// golden-float: the exact (float) shear-warp reference with separable M-tap resampling.
#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "golden/shearwarp.h"

namespace ppconv {
namespace {

// One resampling axis of one slice: for each ray (base-plane column or row) its first tap, its
// M weights, whether its sample exists (its slot is inside the volume) and whether any tap
// touches the volume.
struct AxisTaps {
  std::vector<int> first;
  std::vector<float> w;
  std::vector<uint8_t> exists, touches;
  void build(int rays, int r0, double A, double B, int N, const Kernel& kr, double inv_sigma) {
    const int M = kr.M, off = kr.first_tap_offset();
    const int n = rays;
    first.assign(n, 0);
    w.assign(size_t(n) * M, 0.f);
    exists.assign(n, 0);
    touches.assign(n, 0);
    double wd[64];
    for (int r = 0; r < n; ++r) {
      const double x = A * (r0 + r) + B - kr.phi();
      const double slot = std::floor(x);
      const double f = x - slot;
      const int s = static_cast<int>(slot);
      first[r] = s + off;
      exists[r] = s >= 0 && s < N;
      touches[r] = first[r] + M - 1 >= 0 && first[r] < N;
      kr.weights(f, inv_sigma, wd);
      for (int l = 0; l < M; ++l) w[size_t(r) * M + l] = static_cast<float>(wd[l]);
    }
  }
};

template <int NC>
struct Band {
  const Volume& vol;
  const Factorization& fz;
  const Kernel& kr;
  const std::vector<std::array<float, NC>>& vtab;  // voxel value -> NC channels
  const ClassTable* ctab;                          // post-classification (NC == 1)
  float alpha_exp;                                 // opacity correction exponent (1 = none)
  Image& base;
  int w0, w1;
  uint64_t samples = 0;

  void run() {
    const int M = kr.M, off = kr.first_tap_offset();
    const int BW = fz.base_w, BH = w1 - w0;
    if (BH <= 0) return;
    const bool one_hot = kr.interpolating();
    const int ahead = one_hot ? 0 : (M - 1 + off);  // slices of b needed past k
    const int ring_n = one_hot ? 1 : M;
    std::array<long, 3> stride{1, long(vol.dims[0]), long(vol.dims[0]) * vol.dims[1]};
    const long st_i = stride[fz.axis_i], st_j = stride[fz.axis_j];
    const long st_k = fz.mirror_k ? -stride[fz.axis_k] : stride[fz.axis_k];
    const long k_origin = fz.mirror_k ? long(fz.Nk - 1) * stride[fz.axis_k] : 0;

    std::vector<AxisTaps> cols(ring_n), rows(ring_n);
    std::vector<std::vector<std::array<float, NC>>> ring(ring_n, std::vector<std::array<float, NC>>(size_t(BW) * BH));
    std::vector<std::array<float, NC>> a;
    std::vector<std::array<float, NC>> acc_row(BW);

    for (int kp = 0; kp < fz.Nk + ahead; ++kp) {
      if (kp < fz.Nk) {  // 2D resampling of slice kp for every ray of the band
        const int slot = one_hot ? 0 : kp % M;
        const double A = fz.A(kp), inv_s = 1.0 / fz.sigma(kp);
        AxisTaps& ct = cols[slot];
        AxisTaps& rt = rows[slot];
        ct.build(BW, 0, A, fz.Bi(kp), fz.Ni, kr, inv_s);
        rt.build(BH, w0, A, fz.Bj(kp), fz.Nj, kr, inv_s);
        const std::vector<uint8_t>& cneed = one_hot ? ct.exists : ct.touches;
        const std::vector<uint8_t>& rneed = one_hot ? rt.exists : rt.touches;
        int jlo = fz.Nj, jhi = -1;
        for (int r = 0; r < BH; ++r)
          if (rneed[r]) {
            jlo = std::min(jlo, std::max(0, rt.first[r]));
            jhi = std::max(jhi, std::min(fz.Nj - 1, rt.first[r] + M - 1));
          }
        auto& b = ring[slot];
        std::fill(b.begin(), b.end(), std::array<float, NC>{});
        if (jhi < jlo) continue;
        // i-pass: a[j][u]
        a.assign(size_t(jhi - jlo + 1) * BW, std::array<float, NC>{});
        const long kbase = k_origin + long(kp) * st_k;
        for (int j = jlo; j <= jhi; ++j) {
          const long rbase = kbase + long(j) * st_j;
          auto* arow = &a[size_t(j - jlo) * BW];
          for (int u = 0; u < BW; ++u) {
            if (!cneed[u]) continue;
            std::array<float, NC> s{};
            const int c0 = ct.first[u];
            const float* wu = &ct.w[size_t(u) * M];
            for (int l = 0; l < M; ++l) {
              const int i = c0 + l;
              if (i < 0 || i >= fz.Ni) continue;
              const auto& v = vtab[vol.data[rbase + long(i) * st_i]];
              for (int c = 0; c < NC; ++c) s[c] += wu[l] * v[c];
            }
            arow[u] = s;
          }
        }
        // j-pass: b[w][u]
        for (int r = 0; r < BH; ++r) {
          if (!rneed[r]) continue;
          const float* wr = &rt.w[size_t(r) * M];
          auto* brow = &b[size_t(r) * BW];
          for (int m = 0; m < M; ++m) {
            const int j = rt.first[r] + m;
            if (j < jlo || j > jhi || wr[m] == 0.f) continue;
            const auto* arow = &a[size_t(j - jlo) * BW];
            for (int u = 0; u < BW; ++u)
              for (int c = 0; c < NC; ++c) brow[u][c] += wr[m] * arow[u][c];
          }
        }
      }
      const int k = kp - ahead;  // the slice whose samples are complete
      if (k < 0) continue;
      const int sk = one_hot ? 0 : k % M;
      const AxisTaps& ct = cols[sk];
      const AxisTaps& rt = rows[sk];
      double wk[64];
      if (!one_hot) {
        // k-weights: the sample lies on slice k (phase -phi inside its cell).
        kr.weights(-kr.phi(), 1.0 / fz.sigma(k), wk);
      }
      for (int r = 0; r < BH; ++r) {
        if (!rt.exists[r]) continue;
        const std::array<float, NC>* val;
        if (one_hot) {
          val = &ring[0][size_t(r) * BW];
        } else {
          std::fill(acc_row.begin(), acc_row.end(), std::array<float, NC>{});
          for (int n = 0; n < M; ++n) {
            const int kk = k + off + n;
            if (kk < 0 || kk >= fz.Nk || wk[n] == 0) continue;
            const auto* brow = &ring[kk % M][size_t(r) * BW];
            const float wn = static_cast<float>(wk[n]);
            for (int u = 0; u < BW; ++u)
              for (int c = 0; c < NC; ++c) acc_row[u][c] += wn * brow[u][c];
          }
          val = acc_row.data();
        }
        auto* out = &base.px[size_t(w0 + r) * BW];
        for (int u = 0; u < BW; ++u) {
          if (!ct.exists[u]) continue;
          ++samples;
          auto& o = out[u];
          if (o[3] >= 1.0f) continue;  // saturated: further samples add exactly nothing
          float ca[3], al;
          if constexpr (NC == 1) {
            const auto rgba = ctab->lookup(val[u][0]);
            al = rgba[3];
            if (alpha_exp != 1.0f && al > 0) al = 1.0f - std::pow(1.0f - std::min(al, 1.0f), alpha_exp);
            for (int c = 0; c < 3; ++c) ca[c] = rgba[c] * al;
          } else {
            al = std::clamp(val[u][3], 0.0f, 1.0f);
            for (int c = 0; c < 3; ++c) ca[c] = std::clamp(val[u][c], 0.0f, al);
          }
          if (al <= 0) continue;
          const float t = 1.0f - o[3];
          for (int c = 0; c < 3; ++c) o[c] += t * ca[c];
          o[3] += t * al;
        }
      }
    }
  }
};

float correction_exponent(const Factorization& fz, const RenderSpec& opts) {
  if (!opts.opacity_correction) return 1.0f;
  // Path length of a ray through one slice (slice spacing 1), from the shear at the volume
  // centre: sqrt(1 + s_i^2 + s_j^2).
  double si = fz.si, sj = fz.sj;
  if (fz.perspective) {
    const double ci = (fz.Ni - 1) / 2.0, cj = (fz.Nj - 1) / 2.0, ck = (fz.Nk - 1) / 2.0 - fz.k0;
    si = (ci - fz.ei) / ck;
    sj = (cj - fz.ej) / ck;
  }
  return static_cast<float>(std::sqrt(1 + si * si + sj * sj));
}

}  // namespace

ShearWarpResult shearwarp_float(const Volume& vol, const Factorization& fz, const Kernel& kernel,
                                const TransferFunction& tf, const RenderSpec& opts, int threads) {
  ShearWarpResult res;
  res.baseplane = Image(fz.base_w, fz.base_h);
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, fz.base_h / 8 + 1));
  const float aexp = correction_exponent(fz, opts);
  const ClassTable ctab = ClassTable::build(tf, vol.max_value());

  auto run_bands = [&](auto proto) {
    using B = decltype(proto);
    std::vector<B> bands;
    for (int t = 0; t < threads; ++t) {
      const int w0 = int(long(fz.base_h) * t / threads), w1 = int(long(fz.base_h) * (t + 1) / threads);
      bands.push_back(proto);
      bands.back().w0 = w0;
      bands.back().w1 = w1;
    }
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back([&, t] { bands[t].run(); });
    bands[0].run();
    for (auto& th : pool) th.join();
    for (auto& b : bands) res.samples += b.samples;
  };

  if (opts.classification == "pre") {
    // Classify voxels first, interpolate premultiplied (alpha c, alpha) as VolPack does.
    std::vector<std::array<float, 4>> vtab(size_t(vol.max_value()) + 1);
    for (int s = 0; s <= vol.max_value(); ++s) {
      auto rgba = ctab.rgba[s];
      float al = std::clamp(rgba[3], 0.0f, 1.0f);
      // VolPack's order: truncate the voxel opacity to n bits, then correct it for the path length.
      if (opts.opacity_bits > 0) {
        const float q = float((1 << opts.opacity_bits) - 1);
        al = std::floor(al * q) / q;
      }
      if (aexp != 1.0f && al > 0) al = 1.0f - std::pow(1.0f - al, aexp);
      vtab[s] = {rgba[0] * al, rgba[1] * al, rgba[2] * al, al};
    }
    run_bands(Band<4>{vol, fz, kernel, vtab, nullptr, 1.0f, res.baseplane, 0, 0});
  } else {
    std::vector<std::array<float, 1>> vtab(size_t(vol.max_value()) + 1);
    for (int s = 0; s <= vol.max_value(); ++s) vtab[s] = {float(s)};
    run_bands(Band<1>{vol, fz, kernel, vtab, &ctab, aexp, res.baseplane, 0, 0});
  }
  return res;
}

}  // namespace ppconv
