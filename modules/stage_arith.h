// ppconv — a convolution group's output stage (equation 9 in fixed point): the group's sum of M
// products rounded by the group's shift and fitted to its register. i-group: a = R(sum, W - G),
// j-group: b = R(sum, W), both saturated (or wrapped, in two's complement) to stage_bits signed;
// k-group: the sample R(sum, W + G), clamped to the voxel range. R adds half an LSB before the
// arithmetic shift (round half up) or not (truncate). The cycle level's groups and the tlm
// level's passes both use it.
#pragma once
#include <cstdint>

#include "modules/core_params.h"
#include "modules/register_map.h"

namespace ppconv::hw {

enum Axis { kI = 0, kJ = 1, kK = 2 };

struct StageFormat {
  int shift = 0;
  int64_t half = 0;        // 2^(shift-1) when rounding to nearest, else 0
  bool clamp = false;      // the k-group: clamp to [0, vmax]
  bool saturate = true;    // else wrap
  int bits = 32;           // the stage register's width
  int64_t vmax = 255, hi = 0, lo = 0;

  int64_t out(int64_t sum) const {
    const int64_t r = (sum + half) >> shift;
    if (clamp) return r < 0 ? 0 : r > vmax ? vmax : r;
    if (saturate) return r > hi ? hi : r < lo ? lo : r;
    return int64_t(uint64_t(r) << (64 - bits)) >> (64 - bits);  // two's complement wrap
  }
};

inline StageFormat stage_format(Axis axis, const CoreParams& p, Fault fault) {
  const int W = p.fmt.weight_frac_bits, G = p.fmt.guard_bits;
  StageFormat f;
  f.shift = axis == kI ? W - G : axis == kJ ? W : W + G;
  f.half = p.fmt.rounding == Rounding::nearest && f.shift > 0 ? int64_t(1) << (f.shift - 1) : 0;
  f.clamp = axis == kK;
  f.saturate = p.fmt.saturate && fault != FAULT_SATURATION_OFF;
  f.bits = p.stage_bits;
  f.vmax = (int64_t(1) << p.voxel_bits) - 1;
  f.hi = (int64_t(1) << (f.bits - 1)) - 1;
  f.lo = -f.hi - 1;
  return f;
}

}  // namespace ppconv::hw
