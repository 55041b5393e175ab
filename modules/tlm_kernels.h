// ppconv — the tlm level's row kernels: a pass's multiply-adds over a row of slots and its output
// stage (stage_arith.h), in 64-bit sums or, where a slice's weights bound them below 2^31, in
// 32-bit ones (the same integers, twice the lanes). On x86-64 with GCC they are also compiled for
// AVX2 and picked at load time (only the instructions differ). Included by one file (static).
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "modules/stage_arith.h"

namespace ppconv::hw::tlm_kernels {

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define PPCONV_TLM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PPCONV_TLM_CLONES
#endif

// acc[i] += w[i] * v[i] (the i-group: a weight per slot)
PPCONV_TLM_CLONES static void mac_u16(int64_t* acc, const int* w, const uint16_t* v, int n) {
  for (int i = 0; i < n; ++i) acc[i] += int64_t(w[i]) * v[i];
}
PPCONV_TLM_CLONES static void mac_u16(int32_t* acc, const int* w, const uint16_t* v, int n) {
  for (int i = 0; i < n; ++i) acc[i] += w[i] * int32_t(v[i]);
}

// acc[i] += w * a[i] (the j- and k-groups: one weight per row), for sums A and stage values S
template <class A, class S>
inline void mac_row(A* acc, int64_t w, const S* a, int n) {
  const A wa = A(w);
  for (int i = 0; i < n; ++i) acc[i] += wa * A(a[i]);
}
PPCONV_TLM_CLONES static void mac(int64_t* acc, int64_t w, const int32_t* a, int n) { mac_row(acc, w, a, n); }
PPCONV_TLM_CLONES static void mac(int32_t* acc, int64_t w, const int32_t* a, int n) { mac_row(acc, w, a, n); }
PPCONV_TLM_CLONES static void mac(int64_t* acc, int64_t w, const int16_t* a, int n) { mac_row(acc, w, a, n); }
PPCONV_TLM_CLONES static void mac(int32_t* acc, int64_t w, const int16_t* a, int n) { mac_row(acc, w, a, n); }

// out[i] = the stage's output of acc[i] (a and b: round, then saturate or wrap)
template <class S>
inline void stage_row(S* out, const int64_t* acc, int n, const StageFormat& f) {
  for (int i = 0; i < n; ++i) out[i] = S(f.out(acc[i]));
}
// The same in 32 bits (bits <= 31)
template <class S>
inline void stage_row(S* out, const int32_t* acc, int n, const StageFormat& f) {
  const int32_t half = int32_t(f.half), hi = int32_t(f.hi), lo = int32_t(f.lo);
  const int sh = f.shift;
  if (f.saturate) {
    for (int i = 0; i < n; ++i) out[i] = S(std::clamp((acc[i] + half) >> sh, lo, hi));
  } else {
    const int up = 32 - f.bits;
    for (int i = 0; i < n; ++i) out[i] = S(int32_t(uint32_t((acc[i] + half) >> sh) << up) >> up);
  }
}
PPCONV_TLM_CLONES static void stage_out(int32_t* o, const int64_t* a, int n, const StageFormat& f) { stage_row(o, a, n, f); }
PPCONV_TLM_CLONES static void stage_out(int32_t* o, const int32_t* a, int n, const StageFormat& f) { stage_row(o, a, n, f); }
PPCONV_TLM_CLONES static void stage_out(int16_t* o, const int64_t* a, int n, const StageFormat& f) { stage_row(o, a, n, f); }
PPCONV_TLM_CLONES static void stage_out(int16_t* o, const int32_t* a, int n, const StageFormat& f) { stage_row(o, a, n, f); }

// out[i] = the k-group's sample of acc[i] (round, clamp to the voxel range)
PPCONV_TLM_CLONES static void sample_out(int32_t* out, const int64_t* acc, int n, const StageFormat& f) {
  for (int i = 0; i < n; ++i) out[i] = int32_t(f.out(acc[i]));
}
PPCONV_TLM_CLONES static void sample_out(int32_t* out, const int32_t* acc, int n, const StageFormat& f) {
  const int32_t half = int32_t(f.half), top = int32_t(f.vmax);
  for (int i = 0; i < n; ++i) out[i] = std::clamp((acc[i] + half) >> f.shift, 0, top);
}

// Whether a pass's sums fit 32 bits: |sum| <= (sum of |w|) * max |input|, plus R's constant.
inline bool fits_32(int64_t weight_abs_sum, int64_t max_abs_input, int shift, int bits) {
  if (shift < 1 || bits > 31) return false;
  return weight_abs_sum * max_abs_input + (int64_t(1) << (shift - 1)) < (int64_t(1) << 31);
}

}  // namespace ppconv::hw::tlm_kernels
