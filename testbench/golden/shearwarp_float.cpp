// golden-float: the exact (float) shear-warp reference with separable M-tap resampling.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <tuple>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "golden/shearwarp.h"
#include "golden/skip.h"
#include "golden/threads.h"
#include "support/work_meter.h"

namespace ppconv {
namespace {

// One resampling axis of one slice: for each ray (base-plane column or row) its first tap, its
// M weights, whether its sample exists (its slot is one the factorisation serves: in the volume,
// or with the border slots any whose taps touch it) and whether any tap touches the volume.
struct AxisTaps {
  std::vector<int> first;
  std::vector<float> w;
  std::vector<uint8_t> exists, touches;
  void build(int rays, int r0, double A, double B, int N, int lo, int hi_add, const Kernel& kr, double inv_sigma) {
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
      exists[r] = s >= lo && s < N + hi_add;
      touches[r] = first[r] + M - 1 >= 0 && first[r] < N;
      kr.weights(f, inv_sigma, wd);
      for (int l = 0; l < M; ++l) w[size_t(r) * M + l] = static_cast<float>(wd[l]);
    }
  }
};

// Runs of rays [lo, hi) along a base-plane row, ascending and disjoint.
using Runs = std::vector<std::pair<int, int>>;

// out = the union of the runs of `lists`, clipped to [lo, hi).
void union_clipped(const std::vector<const Runs*>& lists, int lo, int hi, Runs& out) {
  out.clear();
  for (const Runs* l : lists)
    for (const auto& [a, b] : *l) {
      const int s = std::max(a, lo), e = std::min(b, hi);
      if (s < e) out.emplace_back(s, e);
    }
  if (out.size() <= 1) return;
  std::sort(out.begin(), out.end());
  size_t n = 0;
  for (size_t i = 1; i < out.size(); ++i) {
    if (out[i].first <= out[n].second) out[n].second = std::max(out[n].second, out[i].second);
    else out[++n] = out[i];
  }
  out.resize(n + 1);
}

// out = a ∩ b.
void intersect(const Runs& a, const Runs& b, Runs& out) {
  out.clear();
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const int s = std::max(a[i].first, b[j].first), e = std::min(a[i].second, b[j].second);
    if (s < e) out.emplace_back(s, e);
    if (a[i].second < b[j].second) ++i;
    else ++j;
  }
}

// What the base plane's columns need of slice kp, the same for every band of rows: their taps
// (those of a slice before a part's first: at the ray's position on the first slice, and no sample
// of its own), the run of the rays whose slot is served and of those with a tap in the volume, the
// run of the rays that need the slice (served: one-hot kernels; a tap in the volume: the others),
// and, with a skip map, those rays by the brick their first tap is in.
struct Seg {
  int u0, u1;
  long brick;
};
struct ColumnSlice {
  AxisTaps taps;
  std::pair<int, int> erun{0, 0}, trun{0, 0};
  int cu0 = 0, cu1 = 0;
  std::vector<Seg> segs;
};
void column_slice(const Factorization& fz, const Kernel& kr, int kp, bool one_hot, const SkipMap* skip,
                  ColumnSlice& cs) {
  constexpr int BB = MinMaxBricks::B;
  const bool before = kp < fz.k_first;
  const int ka = before ? fz.k_first : kp, BW = fz.base_w;
  AxisTaps& ct = cs.taps;
  ct.build(BW, 0, fz.A(ka), fz.Bi(ka), fz.Ni, -fz.slots_below, fz.slots_above, kr, 1.0 / fz.sigma(ka));
  if (before) std::fill(ct.exists.begin(), ct.exists.end(), 0);
  int e0 = 0, e1 = BW, t0 = 0, t1 = BW;
  while (e0 < BW && !ct.exists[e0]) ++e0;
  while (e1 > e0 && !ct.exists[e1 - 1]) --e1;
  while (t0 < BW && !ct.touches[t0]) ++t0;
  while (t1 > t0 && !ct.touches[t1 - 1]) --t1;
  cs.erun = {e0, e1};
  cs.trun = {t0, t1};
  // cneed is a run [cu0, cu1) since first[] ascends
  const std::vector<uint8_t>& cneed = one_hot ? ct.exists : ct.touches;
  int cu0 = 0, cu1 = BW;
  while (cu0 < BW && !cneed[cu0]) ++cu0;
  while (cu1 > cu0 && !cneed[cu1 - 1]) --cu1;
  cs.cu0 = cu0;
  cs.cu1 = cu1;
  cs.segs.clear();
  if (skip)
    for (int u = cu0; u < cu1; ++u) {
      const long bi = long(std::clamp(ct.first[u], 0, fz.Ni - 1) / BB) * skip->stride[fz.axis_i];
      if (cs.segs.empty() || cs.segs.back().brick != bi) cs.segs.push_back({u, u + 1, bi});
      else cs.segs.back().u1 = u + 1;
    }
}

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
  uint64_t sums = 0;

  bool zero_is_empty = true;  // a sample of value 0 adds nothing: skip where all taps are 0
  const SkipMap* skip = nullptr;  // empty-space skipping: bricks around which every sample is transparent
  float term = 1.0f;              // a ray stops at this opacity (1: once saturated, when it adds nothing)
  bool skip_stopped = true;       // nothing is formed for rays that stopped
  bool alpha0_zero = false;       // (NC == 1) the table's entry 0 is transparent
  const std::vector<ColumnSlice>* shared_cols = nullptr;  // per slice: what the columns need (or built here)

  // Which rays each sum is formed for. A ray that reached `term` takes no further samples, so
  // nothing is computed for it (live). Sums that only samples near a transparent brick need are
  // not formed either: need[slot][r] holds the rays of row r whose b value of that slice is
  // known (formed, or 0 because no tap touches a non-zero voxel); a sample is composited only
  // when every b value it combines is known, and one that is not is transparent (SkipMap).
  void run() {
    const int M = kr.M, off = kr.first_tap_offset();
    const int BW = fz.base_w, BH = w1 - w0;
    if (BH <= 0) {
      work_done(uint64_t(fz.Nk));  // (the progress line: this band's slices)
      return;
    }
    const bool one_hot = kr.interpolating();
    const int ahead = one_hot ? 0 : (M - 1 + off);  // slices of b needed past k
    const int ring_n = one_hot ? 1 : M;
    std::array<long, 3> stride{1, long(vol.dims[0]), long(vol.dims[0]) * vol.dims[1]};
    const long st_i = stride[fz.axis_i], st_j = stride[fz.axis_j];
    const long st_k = fz.mirror_k ? -stride[fz.axis_k] : stride[fz.axis_k];
    const long k_origin = fz.mirror_k ? long(fz.Nk - 1) * stride[fz.axis_k] : 0;
    using Px = std::array<float, NC>;
    constexpr int BB = MinMaxBricks::B;

    std::vector<ColumnSlice> cols(ring_n);
    std::vector<AxisTaps> rows(ring_n);
    std::vector<std::vector<Px>> ring(ring_n, std::vector<Px>(size_t(BW) * BH));
    // [lo, hi) of the rays of each b row (per ring slot) and a row that may be non-zero.
    std::vector<std::vector<std::pair<int, int>>> brange(ring_n, std::vector<std::pair<int, int>>(BH, {0, 0}));
    std::vector<std::pair<int, int>> arange;
    std::vector<Px> a;
    std::vector<Px> acc_row(BW);
    // per ring slot: the rays whose slot is served ([e0, e1)) and those with a tap in the volume
    // ([t0, t1)); both runs, as a slot's first tap ascends with the ray
    std::vector<std::pair<int, int>> erun(ring_n, {0, 0}), trun(ring_n, {0, 0});
    const bool border = fz.slots_below > 0 || fz.slots_above > 0;
    Runs ex, act2;
    std::vector<Runs> live(size_t(BH), Runs{{0, BW}});
    std::vector<std::vector<Runs>> need(ring_n, std::vector<Runs>(size_t(BH)));
    std::vector<std::vector<int>> users;  // per a row j: the b rows that read it
    std::vector<Runs> known;
    std::vector<uint8_t> known_done;
    std::vector<const Runs*> lists;
    Runs runs, act, tmp;

    for (int kp = 0; kp < fz.Nk + ahead; ++kp) {
      if (kp < fz.Nk) {  // 2D resampling of slice kp for every ray of the band
        const int slot = one_hot ? 0 : kp % M;
        // a slice before a part's first (at or behind the eye's plane) has no samples of its own;
        // a kernel along k still reads it, at the ray's position on the first slice
        const bool before = kp < fz.k_first;
        const int ka = before ? fz.k_first : kp;
        const double A = fz.A(ka), inv_s = 1.0 / fz.sigma(ka);
        // what the columns need of the slice: every band's the same (shared_cols: built once for
        // the frame)
        if (!shared_cols) column_slice(fz, kr, kp, one_hot, skip, cols[slot]);
        const ColumnSlice& cs = shared_cols ? (*shared_cols)[size_t(kp)] : cols[slot];
        const AxisTaps& ct = cs.taps;
        AxisTaps& rt = rows[slot];
        rt.build(BH, w0, A, fz.Bj(ka), fz.Nj, -fz.slots_below, fz.slots_above, kr, inv_s);
        if (before) std::fill(rt.exists.begin(), rt.exists.end(), 0);
        erun[slot] = cs.erun;
        trun[slot] = cs.trun;
        const std::vector<uint8_t>& rneed = one_hot ? rt.exists : rt.touches;
        const int cu0 = cs.cu0, cu1 = cs.cu1;  // the rays that need the slice
        const std::vector<Seg>& segs = cs.segs;
        // the rays whose b value of this slice is to be known
        auto& nd = need[slot];
        if (skip && cu0 < cu1) {
          const int kobj = fz.mirror_k ? fz.Nk - 1 - kp : kp;
          const long kb = long(kobj / BB) * skip->stride[fz.axis_k];
          const uint8_t* T = skip->transparent.data();
          // per brick row (its j brick): the rays whose b value is known (no transparent brick)
          const int nbj = (fz.Nj + BB - 1) / BB;
          known.resize(size_t(nbj));
          known_done.assign(size_t(nbj), 0);
          for (int r = 0; r < BH; ++r) {
            Runs& n = nd[r];
            if (!rneed[r]) {
              n = live[r];
              continue;
            }
            const int bj = std::clamp(rt.first[r], 0, fz.Nj - 1) / BB;
            Runs& kn = known[size_t(bj)];
            if (!known_done[size_t(bj)]) {
              known_done[size_t(bj)] = 1;
              kn.clear();
              const long rb = kb + long(bj) * skip->stride[fz.axis_j];
              int open = 0;  // [0, cu0): no tap touches the volume, b = 0
              for (const Seg& sg : segs)
                if (T[rb + sg.brick]) {
                  if (open >= 0 && open < sg.u0) kn.emplace_back(open, sg.u0);
                  open = -1;
                } else if (open < 0) {
                  open = sg.u0;
                }
              if (open < 0) open = cu1;
              kn.emplace_back(open, BW);
            }
            intersect(live[r], kn, n);
          }
        } else {
          for (int r = 0; r < BH; ++r) nd[r] = live[r];
        }
        int jlo = fz.Nj, jhi = -1;
        for (int r = 0; r < BH; ++r)
          if (rneed[r]) {
            jlo = std::min(jlo, std::max(0, rt.first[r]));
            jhi = std::max(jhi, std::min(fz.Nj - 1, rt.first[r] + M - 1));
          }
        auto& br = brange[slot];
        std::fill(br.begin(), br.end(), std::pair<int, int>{0, 0});
        // (a band none of whose rows needs the slice forms no sums of it; the slice k = kp - ahead
        // below is composited all the same: its samples read the other slices' sums)
        if (jhi >= jlo && cu0 < cu1) {
          users.resize(size_t(jhi - jlo + 1));
          for (auto& us : users) us.clear();
          for (int r = 0; r < BH; ++r)
            if (rneed[r])
              for (int m = 0; m < M; ++m) {
                const int j = rt.first[r] + m;
                if (j >= jlo && j <= jhi) users[size_t(j - jlo)].push_back(r);
              }
          // i-pass: a[j][u], only where a tap of the ray may be non-zero and a b row needs it
          a.resize(size_t(jhi - jlo + 1) * BW);
          arange.assign(size_t(jhi - jlo + 1), {0, 0});
          const long kbase = k_origin + long(kp) * st_k;
          for (int j = jlo; j <= jhi; ++j) {
            const long rbase = kbase + long(j) * st_j;
            const uint16_t* row = &vol.data[rbase];
            int i0 = 0, i1 = fz.Ni - 1;  // the row's non-zero voxels
            if (zero_is_empty && skip) {
              // the row's non-zero extent (the map's)
              const size_t idx = skip->row_of(fz.axis_i, fz.axis_j, j, fz.mirror_k ? fz.Nk - 1 - kp : kp);
              i0 = skip->row_first[size_t(fz.axis_i)][idx];
              i1 = skip->row_last[size_t(fz.axis_i)][idx];
              if (i1 < i0) continue;  // an empty row: a = 0
            } else if (zero_is_empty) {
              while (i0 < fz.Ni && row[long(i0) * st_i] == 0) ++i0;
              while (i1 >= i0 && row[long(i1) * st_i] == 0) --i1;
              if (i1 < i0) continue;  // an empty row: a = 0
            }
            // rays whose taps [first, first + M - 1] meet [i0, i1]
            const int u0 = int(std::lower_bound(ct.first.begin() + cu0, ct.first.begin() + cu1, i0 - M + 1) - ct.first.begin());
            const int u1 = int(std::upper_bound(ct.first.begin() + u0, ct.first.begin() + cu1, i1) - ct.first.begin());
            arange[j - jlo] = {u0, u1};
            lists.clear();
            for (int r : users[size_t(j - jlo)]) lists.push_back(&nd[r]);
            union_clipped(lists, u0, u1, runs);
            Px* arow = &a[size_t(j - jlo) * BW];
            for (const auto& [s, e] : runs) {
              sums += uint64_t(e - s);
              for (int u = s; u < e; ++u) {
                Px sum{};
                const int c0 = ct.first[u];
                const float* wu = &ct.w[size_t(u) * M];
                const int l0 = std::max(0, -c0), l1 = std::min(M, fz.Ni - c0);
                if constexpr (NC == 1) {  // (vtab[s] is float(s))
                  const uint16_t* v = row + long(c0) * st_i;
                  if (M == 2 && l0 == 0 && l1 == 2) {  // (the same sum, in the same order, unrolled)
                    sum[0] = wu[0] * float(v[0]) + wu[1] * float(v[st_i]);
                  } else if (M == 3 && l0 == 0 && l1 == 3) {
                    sum[0] = wu[0] * float(v[0]) + wu[1] * float(v[st_i]) + wu[2] * float(v[2 * st_i]);
                  } else {
                    for (int l = l0; l < l1; ++l) sum[0] += wu[l] * float(v[long(l) * st_i]);
                  }
                } else {
                  for (int l = l0; l < l1; ++l) {
                    const auto& v = vtab[row[long(c0 + l) * st_i]];
                    for (int c = 0; c < NC; ++c) sum[c] += wu[l] * v[c];
                  }
                }
                arow[u] = sum;
              }
            }
          }
          // j-pass: b[w][u]
          auto& b = ring[slot];
          for (int r = 0; r < BH; ++r) {
            if (!rneed[r]) continue;
            int lo = BW, hi = 0;
            for (int m = 0; m < M; ++m) {
              const int j = rt.first[r] + m;
              if (j < jlo || j > jhi) continue;
              const auto [alo, ahi] = arange[j - jlo];
              if (alo < ahi) lo = std::min(lo, alo), hi = std::max(hi, ahi);
            }
            if (lo >= hi) continue;
            br[r] = {lo, hi};
            const float* wr = &rt.w[size_t(r) * M];
            Px* brow = &b[size_t(r) * BW];
            for (const auto& [s0, e0] : nd[r]) {
              const int s = std::max(s0, lo), e = std::min(e0, hi);
              if (s >= e) continue;
              std::fill(brow + s, brow + e, Px{});
              for (int m = 0; m < M; ++m) {
                const int j = rt.first[r] + m;
                if (j < jlo || j > jhi || wr[m] == 0.f) continue;
                const auto [alo, ahi] = arange[j - jlo];
                const Px* arow = &a[size_t(j - jlo) * BW];
                const float wm = wr[m];
                for (int u = std::max(s, alo); u < std::min(e, ahi); ++u)
                  for (int c = 0; c < NC; ++c) brow[u][c] += wm * arow[u][c];
              }
            }
          }
        }
      }
      const int k = kp - ahead;  // the slice whose samples are complete
      if (k < 0) continue;
      work_done();
      if (k < fz.k_first) continue;  // (no samples: before a part's first slice)
      const int sk = one_hot ? 0 : k % M;
      const AxisTaps& rt = rows[sk];
      double wk[64];
      if (!one_hot) kr.weights(-kr.phi(), 1.0 / fz.sigma(k), wk);  // on slice k: phase -phi
      for (int r = 0; r < BH; ++r) {
        // the rays whose sample exists on this row: those of the slots served; with the border
        // slots and a kernel along k (a ray-consistent sum over M slices, on which the ray's slot
        // moves with the shear), every ray with a tap in the volume on one of those slices
        ex.clear();
        if (!one_hot && border) {
          for (int n = 0; n < M; ++n) {
            const int kk = k + off + n;
            if (kk < 0 || kk >= fz.Nk || wk[n] == 0 || !rows[kk % M].touches[r]) continue;
            if (trun[kk % M].first < trun[kk % M].second) ex.push_back(trun[kk % M]);
          }
          std::sort(ex.begin(), ex.end());
          size_t m = 0;
          for (size_t q = 1; q < ex.size(); ++q)
            if (ex[q].first <= ex[m].second) ex[m].second = std::max(ex[m].second, ex[q].second);
            else ex[++m] = ex[q];
          if (!ex.empty()) ex.resize(m + 1);
        } else if (rt.exists[r] && erun[sk].first < erun[sk].second) {
          ex.push_back(erun[sk]);
        }
        if (ex.empty()) continue;
        for (const auto& [a0, a1] : ex) samples += uint64_t(a1 - a0);
        const Px* val;
        int lo, hi;
        if (one_hot) {
          val = &ring[0][size_t(r) * BW];
          std::tie(lo, hi) = brange[0][r];
          act = need[0][r];
        } else {
          lo = BW, hi = 0;
          bool first = true;
          for (int n = 0; n < M; ++n) {
            const int kk = k + off + n;
            if (kk < 0 || kk >= fz.Nk || wk[n] == 0) continue;
            const auto [blo, bhi] = brange[kk % M][r];
            if (blo < bhi) lo = std::min(lo, blo), hi = std::max(hi, bhi);
            // the rays whose every b value is known
            if (first) act = need[kk % M][r], first = false;
            else intersect(act, need[kk % M][r], tmp), std::swap(act, tmp);
          }
          if (lo >= hi) continue;
          for (const auto& [s0, e0] : act) {
            const int s = std::max(s0, lo), e = std::min(e0, hi);
            if (s < e) std::fill(acc_row.begin() + s, acc_row.begin() + e, Px{});
          }
          for (int n = 0; n < M; ++n) {
            const int kk = k + off + n;
            if (kk < 0 || kk >= fz.Nk || wk[n] == 0) continue;
            const auto [blo, bhi] = brange[kk % M][r];
            const Px* brow = &ring[kk % M][size_t(r) * BW];
            const float wn = static_cast<float>(wk[n]);
            for (const auto& [s0, e0] : act)
              for (int u = std::max(s0, blo); u < std::min(e0, bhi); ++u)
                for (int c = 0; c < NC; ++c) acc_row[u][c] += wn * brow[u][c];
          }
          val = acc_row.data();
        }
        if (!zero_is_empty) lo = 0, hi = BW;  // (then every a and b row is full)
        auto* out = &base.px[size_t(w0 + r) * BW];
        int stop_lo = BW, stop_hi = -1;  // the rays of the row that reached term
        [[maybe_unused]] const bool no_correction = alpha_exp == 1.0f;
        [[maybe_unused]] const float vmax_f = NC == 1 ? float(ctab->max_value) : 0.0f;
        intersect(act, ex, act2);
        for (const auto& [s0, e0] : act2)
          for (int u = std::max(s0, lo); u < std::min(e0, hi); ++u) {
            auto& o = out[u];
            if (o[3] >= term) continue;  // terminated (at 1: saturated, further samples add exactly nothing)
#if defined(__SSE2__)
            if constexpr (NC == 1) {
              if (no_correction) {
                // The same operations as below, lane by lane in one SSE register (r, g, b, alpha):
                // the table's interpolation a + (b - a) f, the premultiplication (alpha times 1 in
                // the alpha lane) and o += (1 - o_alpha) c.
                const float sv = val[u][0];
                if (sv <= 0.0f && alpha0_zero) continue;
                const float sc = std::clamp(sv, 0.0f, vmax_f);
                const int e = static_cast<int>(sc);
                const float f = sc - e;
                const __m128 lo4 = _mm_loadu_ps(ctab->rgba[size_t(e)].data());
                const __m128 hi4 = _mm_loadu_ps(ctab->rgba[size_t(e) + 1].data());
                const __m128 c4 = _mm_add_ps(lo4, _mm_mul_ps(_mm_sub_ps(hi4, lo4), _mm_set1_ps(f)));
                const float al = _mm_cvtss_f32(_mm_shuffle_ps(c4, c4, 0xFF));
                if (al <= 0) continue;
                const __m128 ca4 = _mm_mul_ps(c4, _mm_set_ps(1.0f, al, al, al));
                const float t = 1.0f - o[3];
                const __m128 o4 = _mm_add_ps(_mm_loadu_ps(o.data()), _mm_mul_ps(_mm_set1_ps(t), ca4));
                _mm_storeu_ps(o.data(), o4);
                // (the new alpha from the register: a load of one lane of the store just made
                // would wait for it)
                if (_mm_cvtss_f32(_mm_shuffle_ps(o4, o4, 0xFF)) >= term) stop_lo = std::min(stop_lo, u), stop_hi = u;
                continue;
              }
            }
#endif
            float ca[3], al;
            if constexpr (NC == 1) {
              // (a sample at or below 0 looks up entry 0: nothing, when entry 0 is transparent)
              if (val[u][0] <= 0.0f && alpha0_zero) continue;
              const auto rgba = ctab->lookup(val[u][0]);
              al = rgba[3];
              if (al <= 0) continue;
              if (alpha_exp != 1.0f) al = 1.0f - std::pow(1.0f - std::min(al, 1.0f), alpha_exp);
              for (int c = 0; c < 3; ++c) ca[c] = rgba[c] * al;
            } else {
              al = std::clamp(val[u][3], 0.0f, 1.0f);
              if (al <= 0) continue;
              for (int c = 0; c < 3; ++c) ca[c] = std::clamp(val[u][c], 0.0f, al);
            }
            const float t = 1.0f - o[3];
            for (int c = 0; c < 3; ++c) o[c] += t * ca[c];
            o[3] += t * al;
            if (o[3] >= term) stop_lo = std::min(stop_lo, u), stop_hi = u;
          }
        if (stop_hi >= 0 && skip_stopped) {
          // the row's live rays, without the ones that stopped (all in [stop_lo, stop_hi]; a live
          // run outside it is kept whole)
          Runs& lv = live[size_t(r)];
          tmp.clear();
          for (const auto& [s, e] : lv) {
            if (e <= stop_lo || s > stop_hi) {
              tmp.emplace_back(s, e);
              continue;
            }
            int open = s;  // [s, stop_lo) is live
            for (int u = std::max(s, stop_lo); u < std::min(e, stop_hi + 1); ++u) {
              const bool on = out[u][3] < term;
              if (on && open < 0) open = u;
              if (!on && open >= 0) {
                if (open < u) tmp.emplace_back(open, u);
                open = -1;
              }
            }
            if (open >= 0) tmp.emplace_back(open, e);
            else if (stop_hi + 1 < e) tmp.emplace_back(stop_hi + 1, e);
          }
          std::swap(lv, tmp);
        }
      }
    }
  }
};

float correction_exponent(const Factorization& fz, const RenderOptions& opts) {
  if (!opts.opacity_correction) return 1.0f;
  // Path length of a ray through one slice (slice spacing 1), from the shear at the volume
  // centre: sqrt(1 + s_i^2 + s_j^2).
  double si = fz.si, sj = fz.sj;
  if (fz.perspective && fz.split) {
    // a part: the ray through the centre of its base plane
    const double h = fz.k_first - fz.k0;
    si = ((fz.base_w - 1) / 2.0 - fz.Ti - fz.ei) / h;
    sj = ((fz.base_h - 1) / 2.0 - fz.Tj - fz.ej) / h;
  } else if (fz.perspective) {
    const double ci = (fz.Ni - 1) / 2.0, cj = (fz.Nj - 1) / 2.0, ck = (fz.Nk - 1) / 2.0 - fz.k0;
    si = (ci - fz.ei) / ck;
    sj = (cj - fz.ej) / ck;
  }
  return static_cast<float>(std::sqrt(1 + si * si + sj * sj));
}

}  // namespace

ShearWarpResult shearwarp_float(const Volume& vol, const Factorization& fz, const Kernel& kernel,
                                const TransferFunction& tf, const RenderOptions& opts, int threads,
                                const SkipMap* skip) {
  ShearWarpResult res;
  SkipMap own;
  if (opts.empty_space_skipping && !skip) {
    own = SkipMap::build(MinMaxBricks::build(vol, threads), vol, tf, kernel, opts, threads);
    skip = &own;
  }
  if (skip && skip->transparent_bricks == 0) skip = nullptr;  // nothing to skip
  const float term = static_cast<float>(opts.early_termination);
  res.baseplane = Image(fz.base_w, fz.base_h);
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, fz.base_h / 8 + 1));
  const float aexp = correction_exponent(fz, opts);
  const ClassTable ctab = ClassTable::build(tf, vol.max_value());

  auto run_bands = [&](auto proto) {
    using B = decltype(proto);
    // More bands than threads, taken in turn: a core that is slower (another load on it) takes
    // fewer of them. A band's rows are the same whoever renders them, so the image is too.
    const int nbands = threads == 1 ? 1 : std::min(fz.base_h / 8 + 1, 4 * threads);
    std::vector<B> bands;
    for (int t = 0; t < nbands; ++t) {
      const int w0 = int(long(fz.base_h) * t / nbands), w1 = int(long(fz.base_h) * (t + 1) / nbands);
      bands.push_back(proto);
      bands.back().w0 = w0;
      bands.back().w1 = w1;
    }
    // The columns' taps of every slice, once for all the bands (in turn by the threads), when
    // they take at most 64 MB; otherwise each band builds its own.
    std::vector<ColumnSlice> cols;
    const double col_bytes = double(fz.Nk) * fz.base_w * (sizeof(int) + 2 + sizeof(float) * kernel.M + sizeof(Seg));
    if (nbands > 1 && col_bytes <= 64e6) {
      cols.resize(size_t(fz.Nk));
      std::atomic<int> next_slice{0};
      const bool one_hot = kernel.interpolating();
      run_threads(threads, [&](int) {  // (each takes slices from the counter)
        for (int k; (k = next_slice.fetch_add(1)) < fz.Nk;) column_slice(fz, kernel, k, one_hot, skip, cols[size_t(k)]);
      });
      for (auto& b : bands) b.shared_cols = &cols;
    }
    WorkPhase phase("golden-float", "slices", uint64_t(fz.Nk), uint64_t(nbands));  // each band counts every slice
    std::atomic<int> next{0};
    run_threads(threads, [&](int) {  // (each takes bands from the counter)
      for (int b; (b = next.fetch_add(1)) < nbands;) bands[size_t(b)].run();
    });
    for (auto& b : bands) res.samples += b.samples, res.sums += b.sums;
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
    const bool empty0 = vtab[0][3] == 0 && vtab[0][0] == 0 && vtab[0][1] == 0 && vtab[0][2] == 0;
    run_bands(Band<4>{vol, fz, kernel, vtab, nullptr, 1.0f, res.baseplane, 0, 0, 0, 0, empty0, skip, term, opts.skip_stopped_rays});
  } else {
    std::vector<std::array<float, 1>> vtab(size_t(vol.max_value()) + 1);
    for (int s = 0; s <= vol.max_value(); ++s) vtab[s] = {float(s)};
    run_bands(Band<1>{vol, fz, kernel, vtab, &ctab, aexp, res.baseplane, 0, 0, 0, 0, ctab.rgba[0][3] <= 0, skip, term,
                      opts.skip_stopped_rays, ctab.rgba[0][3] <= 0});
  }
  return res;
}

}  // namespace ppconv
