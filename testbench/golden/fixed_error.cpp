#include "golden/fixed_error.h"

#include <algorithm>
#include <cmath>

#include "golden/dda.h"

namespace ppconv {

DataStats data_stats(const Volume& v) {
  DataStats d;
  d.vmax = v.max_value();
  int step = 0;
  const int X = v.dims[0], Y = v.dims[1], Z = v.dims[2];
  auto at = [&](int x, int y, int z) -> int {
    if (x < 0 || y < 0 || z < 0 || x >= X || y >= Y || z >= Z) return 0;
    return v.at(x, y, z);
  };
  for (int z = 0; z < Z; ++z)
    for (int y = 0; y < Y; ++y)
      for (int x = 0; x < X; ++x) {
        const int c = v.at(x, y, z);
        // the step to the next voxel along each axis (and, at the low faces, to the zero padding)
        step = std::max({step, std::abs(c - at(x + 1, y, z)), std::abs(c - at(x, y + 1, z)), std::abs(c - at(x, y, z + 1))});
        if (x == 0 || y == 0 || z == 0) step = std::max(step, c);
      }
  d.step = step;
  return d;
}

namespace {

// The worst |sum c x| over the deviations c of one pass (see fixed_error.h), for the inputs'
// range and step.
struct Dev {
  double half_abs = 0, partial = 0;  // sum |c| / 2, sum_l |c_0 + ... + c_l|
  double value(double range, double step) const { return std::min(half_abs * range, partial * step); }
};
Dev deviation(const double* wq, const double* w, int M) {
  Dev d;
  double run = 0;
  for (int l = 0; l < M; ++l) {
    const double c = wq[l] - w[l];
    d.half_abs += std::fabs(c) / 2;
    run += c;
    if (l + 1 < M) d.partial += std::fabs(run);
  }
  return d;
}

}  // namespace

SampleBound sample_bound(const Factorization& fz, const Kernel& kr, const Formats& fm, const DataStats& d, bool border) {
  SampleBound b;
  const int M = kr.M, W = fm.weight_frac_bits, P = fm.phase_bits, F = fm.dda_frac_bits;
  b.rho = fm.rounding == Rounding::nearest ? 0.5 : 1.0;
  b.guard_bits = fm.guard_bits;
  // The DDA's offset error, from the host's rounded registers of each slice (e_X: |X - exact|, in
  // units of 2^-F): T = T0 + n D is off by e_T0 + n e_D base-plane units, the offset r A by that
  // times sigma plus r e_A (r < D), and the truncations by one unit.
  const int n_max = std::max(fz.Ni, fz.Nj) + (border ? M : 0);
  {
    const double one = std::ldexp(1.0, F);
    double worst = 0;
    for (int k = fz.k_first; k < fz.Nk; ++k) {  // (a part's slices before k_first have no rays)
      const SliceDDA s = slice_dda(fz, kr, F, k);
      const double A = fz.A(k);
      const double eD = std::fabs(double(s.D) - one / A), eA = std::fabs(double(s.A) - one * A);
      const double eT = std::max(std::fabs(double(s.T0i) - one * (kr.phi() - fz.Bi(k)) / A),
                                 std::fabs(double(s.T0j) - one * (kr.phi() - fz.Bj(k)) / A));
      worst = std::max(worst, (eT + n_max * eD) * A + eA * double(s.D) / one + 1);
    }
    b.dda = worst / one;
  }
  const double unit = std::ldexp(1.0, -W), cell = std::ldexp(1.0, -P);

  // The slices whose sigma matters: every slice for the aa- kernels, one otherwise.
  std::vector<int> ks;
  if (kr.antialiasing())
    for (int k = fz.k_first; k < fz.Nk; ++k) ks.push_back(k);  // (a part's slices before k_first have no rays)
  else
    ks.push_back(0);
  constexpr int kPoints = 33;  // exact offsets per phase cell (both ends included)
  std::vector<int> wqi(size_t(M) * 2);
  std::vector<double> wq(static_cast<size_t>(M)), w(static_cast<size_t>(M));
  // every (slice, phase, exact offset): body(wq, w), the quantised and the exact weights
  auto each_point = [&](auto&& body) {
    for (int k : ks) {
      const SliceDDA s = slice_dda(fz, kr, F, k);
      const double inv_q = s.inv_sigma(), inv = 1.0 / fz.A(k);
      for (int ph = 0; ph < (1 << P); ++ph) {
        fixed_weights(kr, ph, P, inv_q, W, wqi.data());
        for (int l = 0; l < M; ++l) wq[size_t(l)] = wqi[size_t(l)] * unit;
        const double lo = ph * cell - b.dda, hi = (ph + 1) * cell + b.dda;
        for (int q = 0; q < kPoints; ++q) {
          kr.weights(lo + (hi - lo) * q / (kPoints - 1), inv, w.data());
          body();
        }
      }
    }
  };
  // i and j: the range and step of their inputs (j's from the exact weights' sums)
  const double R_i = d.vmax, S_i = d.step;
  double Sp = 0, Sn = 0, Sabs = 0, gain = 0;
  each_point([&] {
    double sp = 0, sn = 0, g = 0;
    for (int l = 0; l < M; ++l) {
      (w[size_t(l)] > 0 ? sp : sn) += std::fabs(w[size_t(l)]);
      g += std::fabs(wq[size_t(l)]);
    }
    Sp = std::max(Sp, sp);
    Sn = std::max(Sn, sn);
    Sabs = std::max(Sabs, sp + sn);
    gain = std::max(gain, g);
  });
  const double R_j = R_i * (Sp + Sn), S_j = S_i * Sabs;
  each_point([&] {
    const Dev dv = deviation(wq.data(), w.data(), M);
    b.dev_i = std::max(b.dev_i, dv.value(R_i, S_i));
    b.dev_j = std::max(b.dev_j, dv.value(R_j, S_j));
  });
  b.gain_j = gain;
  // k: the quantised k-weights at K_PHASE against the exact ones at the exact phase (no DDA: the
  // k-sample sits on its slice); inputs b* in a range of R_j (Sp + Sn); their step across slices
  // is not bounded by the data's (each slice has its own phases), so the range form alone.
  const double R_k = R_j * (Sp + Sn);
  const double fk = (M % 2) ? 0.5 : 0.0;
  b.gain_k = 0;
  for (int k : ks) {
    const SliceDDA s = slice_dda(fz, kr, F, k);
    fixed_weights(kr, k_phase(kr, P), P, s.inv_sigma(), W, wqi.data());
    double g = 0;
    for (int l = 0; l < M; ++l) {
      wq[size_t(l)] = wqi[size_t(l)] * unit;
      g += std::fabs(wq[size_t(l)]);
    }
    b.gain_k = std::max(b.gain_k, g);
    kr.weights(fk, 1.0 / fz.A(k), w.data());
    b.dev_k = std::max(b.dev_k, deviation(wq.data(), w.data(), M).half_abs * R_k);
  }
  const double rg = b.rho * std::ldexp(1.0, -fm.guard_bits);
  b.a = b.dev_i + rg;
  b.b = b.gain_j * b.a + b.dev_j + rg;
  b.s = b.gain_k * b.b + b.dev_k + b.rho;
  return b;
}

ExactModel::ExactModel(const Volume& vol, const Factorization& fz, const Kernel& kr, const Formats& fm, bool border)
    : vol_(vol), fz_(fz), kr_(kr), fm_(fm) {
  M_ = kr.M;
  off_ = kr.first_tap_offset();
  lo_ = border ? -(M_ - 1 + off_) : 0;
  const int hi_add = border ? -off_ : 0;
  si_n_ = fz.Ni - lo_ + hi_add;
  sj_n_ = fz.Nj - lo_ + hi_add;
  const std::array<long, 3> stride{1, long(vol.dims[0]), long(vol.dims[0]) * vol.dims[1]};
  st_i_ = stride[size_t(fz.axis_i)];
  st_j_ = stride[size_t(fz.axis_j)];
  st_k_ = fz.mirror_k ? -stride[size_t(fz.axis_k)] : stride[size_t(fz.axis_k)];
  k_origin_ = fz.mirror_k ? long(fz.Nk - 1) * stride[size_t(fz.axis_k)] : 0;
  slices_.resize(size_t(fz.Nk));
}

const ExactModel::Slice& ExactModel::slice(int k) {
  Slice& sl = slices_[size_t(k)];
  if (sl.ready) return sl;
  const SliceDDA s = slice_dda(fz_, kr_, fm_.dda_frac_bits, k);
  const double inv = k < fz_.k_first ? 0.0 : 1.0 / fz_.A(k);  // (as the DDA's D = 0 there)
  auto fill = [&](int n_slots, int64_t T0, double B, std::vector<double>& out) {
    out.resize(size_t(n_slots) * size_t(M_));
    for (int x = 0; x < n_slots; ++x) {
      const int n = lo_ + x;
      const SlotRay r = slot_ray(s, T0, n, fm_.phase_bits);
      // an enabled slot: the exact offset of the ray the DDA chose; a disabled one: the cell centre
      const double f = r.enabled ? fz_.A(k) * double(r.ray) + B - kr_.phi() - n : 0.5;
      kr_.weights(f, inv, &out[size_t(x) * size_t(M_)]);
    }
  };
  fill(si_n_, s.T0i, fz_.Bi(k), sl.wi);
  fill(sj_n_, s.T0j, fz_.Bj(k), sl.wj);
  sl.wk.resize(size_t(M_));
  kr_.weights((M_ % 2) ? 0.5 : 0.0, inv, sl.wk.data());
  sl.ready = true;
  return sl;
}

double ExactModel::b(int x, int y, int kk) {
  const Slice& sl = slice(kk);
  const double* wi = &sl.wi[size_t(x) * size_t(M_)];
  const double* wj = &sl.wj[size_t(y) * size_t(M_)];
  const long kbase = k_origin_ + long(kk) * st_k_;
  const int i = lo_ + x, j = lo_ + y;
  double sum = 0;
  for (int m = 0; m < M_; ++m) {
    const int jj = j + off_ + m;
    if (jj < 0 || jj >= fz_.Nj) continue;
    const long rbase = kbase + long(jj) * st_j_;
    double a = 0;
    for (int l = 0; l < M_; ++l) {
      const int ii = i + off_ + l;
      if (ii >= 0 && ii < fz_.Ni) a += wi[l] * vol_.data[size_t(rbase + long(ii) * st_i_)];
    }
    sum += wj[m] * a;
  }
  return sum;
}

double ExactModel::sample(int i, int j, int k) {
  const Slice& sl = slice(k);
  const std::vector<double>& wk = sl.wk;
  double s = 0;
  for (int n = 0; n < M_; ++n) {
    const int kk = k + off_ + n;
    if (kk >= 0 && kk < fz_.Nk && wk[size_t(n)] != 0) s += wk[size_t(n)] * b(i - lo_, j - lo_, kk);
  }
  return s;
}

CompositeBound::CompositeBound(const Formats& fm, const TransferFunction& tf, int base_w, int base_h,
                               double sample_bound)
    : fm_(fm), tf_(tf), w_(base_w), h_(base_h), es_(sample_bound), rays_(size_t(base_w) * base_h) {
  rho_ = fm.rounding == Rounding::nearest ? 0.5 : 1.0;
  vmax_ = (1 << fm.voxel_bits) - 1;
  idx_drop_ = (1 << (fm.voxel_bits - fm.lut_index())) - 1;
  lut_half_ = std::ldexp(0.5, -fm.lut_bits);
  alpha_pts_ = tf.opacity;
  for (int ch = 0; ch < 3; ++ch)
    for (const auto& [s, c] : tf.color) color_pts_[size_t(ch)].push_back({s, c[size_t(ch)]});
  if (tf.color.empty())
    for (int ch = 0; ch < 3; ++ch) color_pts_[size_t(ch)].push_back({0.0, 1.0});
}

// max |f(y) - f(x)| over y in [lo, hi] of a piecewise-linear f (clamped to [0, 1]): at the ends
// or at a breakpoint inside.
double CompositeBound::local_dev(const std::vector<std::pair<double, double>>& pts, double lo, double x,
                                 double hi) const {
  auto f = [&](double s) {
    if (pts.empty()) return 0.0;
    if (s <= pts.front().first) return std::clamp(pts.front().second, 0.0, 1.0);
    if (s >= pts.back().first) return std::clamp(pts.back().second, 0.0, 1.0);
    auto h = std::upper_bound(pts.begin(), pts.end(), s, [](double v, const auto& p) { return v < p.first; });
    auto l = h - 1;
    const double t = (s - l->first) / (h->first - l->first);
    return std::clamp(l->second + (h->second - l->second) * t, 0.0, 1.0);
  };
  const double fx = f(x);
  double d = std::max(std::fabs(f(lo) - fx), std::fabs(f(hi) - fx));
  for (const auto& p : pts)
    if (p.first > lo && p.first < hi) d = std::max(d, std::fabs(f(p.first) - fx));
  return d;
}

void CompositeBound::add(int u, int w, double s_exact) {
  Ray& r = rays_[size_t(w) * w_ + u];
  const double x = std::clamp(s_exact, 0.0, vmax_);
  const double lo = std::max(0.0, x - es_ - idx_drop_), hi = std::min(vmax_, x + es_);
  const double alpha = std::clamp(tf_.alpha_at(x), 0.0, 1.0);
  const auto col = tf_.color_at(x);
  const double ea = local_dev(alpha_pts_, lo, x, hi) + lut_half_;
  const double rA = rho_ * std::ldexp(1.0, -fm_.alpha_bits), rC = rho_ * std::ldexp(1.0, -fm_.color_bits);
  const double t = r.T * alpha;
  const double dt = r.dA * (alpha + ea) + r.T * ea + rA;
  for (int ch = 0; ch < 3; ++ch) {
    const double c = std::clamp(col[size_t(ch)], 0.0, 1.0);
    const double ec = local_dev(color_pts_[size_t(ch)], lo, x, hi) + lut_half_;
    r.dC[ch] = std::min(1.0, r.dC[ch] + dt * std::min(1.0, c + ec) + t * ec + rC);
    r.c[ch] += t * c;
  }
  r.dA = std::min(1.0, r.dA * (1 - std::max(0.0, alpha - ea)) + r.T * ea + rA);
  r.T -= t;
}

std::array<double, 4> CompositeBound::exact(int u, int w) const {
  const Ray& r = rays_[size_t(w) * w_ + u];
  return {r.c[0], r.c[1], r.c[2], 1 - r.T};
}

std::array<double, 4> CompositeBound::bound(int u, int w) const {
  const Ray& r = rays_[size_t(w) * w_ + u];
  return {r.dC[0], r.dC[1], r.dC[2], r.dA};
}

}  // namespace ppconv
