// ppconv — the shear DDA and fixed-point helpers of format.h, shared bit for bit by golden-fixed,
// the SystemC shear block and the Verilog core's reference.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "golden/format.h"
#include "golden/kernel.h"
#include "golden/view.h"

namespace ppconv {

// R(x, n) of format.h: round half up or truncate, arithmetic shift.
inline int64_t round_shift(int64_t x, int n, Rounding r) {
  if (n <= 0) return x * (int64_t(1) << -n);
  return r == Rounding::nearest ? (x + (int64_t(1) << (n - 1))) >> n : x >> n;
}

// Saturate (or wrap) a signed value to `bits` bits.
inline int64_t fit_signed(int64_t x, int bits, bool saturate) {
  const int64_t hi = (int64_t(1) << (bits - 1)) - 1, lo = -(int64_t(1) << (bits - 1));
  if (saturate) return std::clamp(x, lo, hi);
  const uint64_t m = (uint64_t(1) << bits) - 1;
  uint64_t u = uint64_t(x) & m;
  if (u >> (bits - 1)) u |= ~m;
  return int64_t(u);
}

// Per-slice DDA constants, computed by the host in double and rounded to F fraction bits.
struct SliceDDA {
  int F = 16;
  int64_t D = 0;         // 1/sigma(k)
  int64_t A = 0;         // sigma(k)
  int64_t T0i = 0, T0j = 0;  // cell boundary of slot 0, in base-plane units
  double inv_sigma() const { return std::ldexp(double(D), -F); }
};

inline SliceDDA slice_dda(const Factorization& fz, const Kernel& kr, int F, int k) {
  SliceDDA s;
  s.F = F;
  if (k < fz.k_first) {  // at or behind the eye's plane (a part's): D = 0, no slot has a ray
    s.A = int64_t(1) << F;
    return s;
  }
  const double one = std::ldexp(1.0, F), A = fz.A(k);
  s.D = std::llround(one / A);
  s.A = std::llround(one * A);
  s.T0i = std::llround(one * (kr.phi() - fz.Bi(k)) / A);
  s.T0j = std::llround(one * (kr.phi() - fz.Bj(k)) / A);
  return s;
}

// What the DDA gives slot n of an axis: the ray it serves, whether enabled, and the phase.
struct SlotRay {
  int64_t ray = 0;
  bool enabled = false;
  int phase = 0;
};

inline SlotRay slot_ray(const SliceDDA& s, int64_t T0, int n, int phase_bits) {
  const int64_t T = T0 + int64_t(n) * s.D;
  const int64_t one = int64_t(1) << s.F;
  SlotRay r;
  r.ray = (T + one - 1) >> s.F;  // ceil(T / 2^F)
  const int64_t rem = (r.ray << s.F) - T;  // in [0, 2^F)
  r.enabled = rem < s.D;
  if (r.enabled) {
    const int64_t f = (rem * s.A) >> s.F;
    r.phase = int(std::min<int64_t>(f >> (s.F - phase_bits), (int64_t(1) << phase_bits) - 1));
  } else {
    r.phase = 1 << (phase_bits - 1);
  }
  return r;
}

// Phase of the k-sample: on its slice, the cell centre for odd M, the cell start for even M.
inline int k_phase(const Kernel& kr, int phase_bits) { return (kr.M % 2) ? 1 << (phase_bits - 1) : 0; }

}  // namespace ppconv
