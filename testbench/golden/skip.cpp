#include "golden/skip.h"

#include <algorithm>
#include <cmath>

#include "golden/threads.h"

namespace ppconv {

MinMaxBricks MinMaxBricks::build(const Volume& vol, int threads) {
  MinMaxBricks m;
  m.dims = vol.dims;
  for (int a = 0; a < 3; ++a) m.nb[a] = (vol.dims[a] + B - 1) / B;
  const size_t n = size_t(m.nb[0]) * m.nb[1] * m.nb[2];
  m.mn.assign(n, 0xFFFF);
  m.mx.assign(n, 0);
  const int X = vol.dims[0], Y = vol.dims[1], Z = vol.dims[2];
  // per brick row (by, bz): the element-wise range of its B x B voxel rows (vectorises), then
  // the range of each B voxels of it
  parallel_chunks(m.nb[2], threads, [&](long bz0, long bz1) {
  std::vector<uint16_t> lo(static_cast<size_t>(X)), hi(static_cast<size_t>(X));
  for (int bz = int(bz0); bz < int(bz1); ++bz)
    for (int by = 0; by < m.nb[1]; ++by) {
      std::fill(lo.begin(), lo.end(), uint16_t(0xFFFF));
      std::fill(hi.begin(), hi.end(), uint16_t(0));
      for (int z = bz * B; z < std::min(Z, bz * B + B); ++z)
        for (int y = by * B; y < std::min(Y, by * B + B); ++y) {
          const uint16_t* row = &vol.data[vol.index(0, y, z)];
          uint16_t* __restrict l = lo.data();
          uint16_t* __restrict h = hi.data();
          for (int x = 0; x < X; ++x) {
            l[x] = std::min(l[x], row[x]);
            h[x] = std::max(h[x], row[x]);
          }
        }
      const size_t base = size_t(m.nb[0]) * (size_t(by) + size_t(m.nb[1]) * size_t(bz));
      for (int bx = 0; bx < m.nb[0]; ++bx) {
        uint16_t L = 0xFFFF, H = 0;
        for (int x = bx * B; x < std::min(X, bx * B + B); ++x) L = std::min(L, lo[size_t(x)]), H = std::max(H, hi[size_t(x)]);
        m.mn[base + size_t(bx)] = L;
        m.mx[base + size_t(bx)] = H;
      }
    }
  });
  return m;
}

double negative_weight_sum(const Kernel& k, const std::vector<double>& inv_sigmas) {
  double worst = 0;
  std::vector<double> w(size_t(std::max(1, k.M)));
  for (double is : inv_sigmas)
    for (int p = 0; p <= 1024; ++p) {
      const double f = std::min(p / 1024.0, 1.0 - 1e-12);
      k.weights(f, is, w.data());
      double neg = 0;
      for (int l = 0; l < k.M; ++l) neg += std::max(0.0, -w[size_t(l)]);
      worst = std::max(worst, neg);
    }
  return worst;
}

SkipMap SkipMap::build(const MinMaxBricks& mm, const Volume& vol, const TransferFunction& tf, const Kernel& kernel,
                       const RenderOptions& opts, int threads) {
  constexpr int B = MinMaxBricks::B;
  SkipMap s;
  s.nb = mm.nb;
  s.stride = {1, long(mm.nb[0]), long(mm.nb[0]) * mm.nb[1]};
  s.reach = 3 * kernel.M + 1;
  const int R = (s.reach + B - 1) / B;  // bricks of reach
  const int maxv = vol.max_value();
  const ClassTable ctab = ClassTable::build(tf, maxv);
  const bool post = opts.classification != "pre";
  // nonzero[e] > 0: entry e classifies to a non-zero alpha (post: the table entry, between which
  // lookup interpolates; pre: voxel value e, as golden-float's voxel table computes it). As a
  // prefix count, so that a range query is two reads.
  std::vector<uint32_t> prefix(size_t(maxv) + 3, 0);
  for (int e = 0; e <= maxv + 1; ++e) {
    bool nz;
    if (post) {
      nz = ctab.rgba[size_t(e)][3] > 0;
    } else {
      float al = std::clamp(ctab.rgba[size_t(std::min(e, maxv))][3], 0.0f, 1.0f);
      if (opts.opacity_bits > 0) {
        const float q = float((1 << opts.opacity_bits) - 1);
        al = std::floor(al * q) / q;
      }
      nz = al > 0;  // the opacity correction maps 0 to 0 and keeps a non-zero alpha non-zero
    }
    prefix[size_t(e) + 1] = prefix[size_t(e)] + (nz ? 1 : 0);
  }
  const auto any_nonzero = [&](long e0, long e1) {  // entries [e0, e1], clamped
    e0 = std::max(0L, e0);
    e1 = std::min(long(maxv) + 1, e1);
    return e1 >= e0 && prefix[size_t(e1) + 1] - prefix[size_t(e0)] > 0;
  };
  // The kernel's overshoot: a sample is sum w v with sum w = 1 over M^3 taps; with N the sum of
  // the negative 3D weights' magnitudes it lies in [lo - N (hi - lo), hi + N (hi - lo)].
  const double n1 = negative_weight_sum(kernel, {1.0, 0.75, 0.5, 0.25, 0.1});
  const double s3 = std::pow(1 + 2 * n1, 3);
  s.overshoot = (s3 - 1) / 2;
  const double over = s.overshoot * 1.01;
  const double M3 = double(kernel.M) * kernel.M * kernel.M;
  const double rounding = 4 * M3 * s3 * std::ldexp(1.0, -24);

  // the range over the bricks within R along each axis (separable: x within each brick row,
  // then y and z as element-wise ranges of whole brick rows, which vectorise)
  const auto& nb = mm.nb;
  const size_t NX = size_t(nb[0]);
  std::vector<uint16_t> lo(mm.mn.size()), hi(mm.mx.size());
  parallel_chunks(long(mm.mn.size() / NX), threads, [&](long r0, long r1) {
  for (size_t row = size_t(r0); row < size_t(r1); ++row)
    for (int bx = 0; bx < nb[0]; ++bx) {
      uint16_t L = 0xFFFF, H = 0;
      for (int d = std::max(0, bx - R); d <= std::min(nb[0] - 1, bx + R); ++d)
        L = std::min(L, mm.mn[row * NX + size_t(d)]), H = std::max(H, mm.mx[row * NX + size_t(d)]);
      lo[row * NX + size_t(bx)] = L;
      hi[row * NX + size_t(bx)] = H;
    }
  });
  std::vector<uint16_t> tlo(lo.size()), thi(hi.size());
  for (int a = 1; a < 3; ++a) {
    const int n_a = nb[a];
    const size_t st = size_t(s.stride[a]);
    const size_t outer = lo.size() / (st * size_t(n_a));  // the blocks above axis a
    parallel_chunks(long(outer) * n_a, threads, [&](long q0, long q1) {
    for (long q = q0; q < q1; ++q) {
      const size_t o = size_t(q / n_a);
      const int c = int(q % n_a);
      {
        uint16_t* __restrict L = &tlo[o * st * size_t(n_a) + size_t(c) * st];
        uint16_t* __restrict H = &thi[o * st * size_t(n_a) + size_t(c) * st];
        std::fill(L, L + st, uint16_t(0xFFFF));
        std::fill(H, H + st, uint16_t(0));
        for (int d = std::max(0, c - R); d <= std::min(n_a - 1, c + R); ++d) {
          const uint16_t* sl = &lo[o * st * size_t(n_a) + size_t(d) * st];
          const uint16_t* sh = &hi[o * st * size_t(n_a) + size_t(d) * st];
          for (size_t x = 0; x < st; ++x) L[x] = std::min(L[x], sl[x]), H[x] = std::max(H[x], sh[x]);
        }
      }
    }
    });
    std::swap(lo, tlo);
    std::swap(hi, thi);
  }
  // Each voxel row's non-zero extent: from its first and last brick with a non-zero voxel (the
  // bricks' maxima), then voxel by voxel inside those two bricks.
  s.dims = vol.dims;
  for (int a = 0; a < 3; ++a) {
    const int b = a == 0 ? 1 : 0, c = a == 2 ? 1 : 2;  // the other axes, b < c
    const long st[3] = {1, long(vol.dims[0]), long(vol.dims[0]) * vol.dims[1]};
    auto& first = s.row_first[size_t(a)];
    auto& last = s.row_last[size_t(a)];
    first.assign(size_t(vol.dims[size_t(b)]) * size_t(vol.dims[size_t(c)]), int16_t(1));
    last.assign(first.size(), int16_t(0));
    const int n = vol.dims[size_t(a)];
    parallel_chunks(vol.dims[size_t(c)], threads, [&](long cc0, long cc1) {
    for (int cc = int(cc0); cc < int(cc1); ++cc)
      for (int cb = 0; cb < vol.dims[size_t(b)]; ++cb) {
        const long brow = s.stride[size_t(b)] * (cb / B) + s.stride[size_t(c)] * (cc / B);
        int b0 = 0, b1 = nb[a] - 1;
        while (b0 < nb[a] && mm.mx[size_t(brow + b0 * s.stride[size_t(a)])] == 0) ++b0;
        if (b0 == nb[a]) continue;  // an empty row
        while (mm.mx[size_t(brow + b1 * s.stride[size_t(a)])] == 0) --b1;
        const uint16_t* row = &vol.data[size_t(st[b] * cb + st[c] * cc)];
        int i0 = b0 * B, i1 = std::min(n - 1, b1 * B + B - 1);
        while (i0 <= i1 && row[st[a] * i0] == 0) ++i0;
        while (i1 >= i0 && row[st[a] * i1] == 0) --i1;
        if (i0 > i1) continue;
        first[size_t(cb) + size_t(vol.dims[size_t(b)]) * size_t(cc)] = int16_t(i0);
        last[size_t(cb) + size_t(vol.dims[size_t(b)]) * size_t(cc)] = int16_t(i1);
      }
    });
  }
  s.transparent.assign(lo.size(), 0);
  std::vector<uint64_t> marked(size_t(nb[2]), 0);  // per brick slice (summed below)
  parallel_chunks(nb[2], threads, [&](long bz0, long bz1) {
  for (int bz = int(bz0); bz < int(bz1); ++bz)
    for (int by = 0; by < nb[1]; ++by)
      for (int bx = 0; bx < nb[0]; ++bx) {
        const int c[3] = {bx, by, bz};
        const long idx = bx + s.stride[1] * by + s.stride[2] * bz;
        double L = lo[size_t(idx)], H = hi[size_t(idx)];
        // taps outside the volume read 0: a reach that leaves the volume takes 0 in
        bool outside = false;
        for (int a = 0; a < 3; ++a)
          outside |= c[a] * B - s.reach < 0 || c[a] * B + B - 1 + s.reach > mm.dims[a] - 1;
        if (outside) L = 0;
        bool t;
        if (post && H == 0) {
          // every tap is 0: the sample is exactly 0 and lookup(0) is entry 0's alpha
          t = !any_nonzero(0, 0);
        } else if (post) {
          // widened by the overshoot and by a bound of the float sums' rounding (M^3 terms of
          // at most S H each, a relative 2^-24 per addition); lookup reads entries floor(s)
          // and floor(s) + 1
          const double w = over * (H - L) + rounding * (H + 1);
          t = !any_nonzero(long(std::floor(L - w)), long(std::floor(H + w)) + 1);
        } else {
          // premultiplied (alpha c, alpha) interpolated: a sum of zero alphas is zero
          t = !any_nonzero(long(L), long(H));
        }
        s.transparent[size_t(idx)] = t;
        marked[size_t(bz)] += t;
      }
  });
  for (uint64_t x : marked) s.transparent_bricks += x;
  return s;
}

}  // namespace ppconv
