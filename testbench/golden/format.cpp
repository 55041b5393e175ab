#include "golden/format.h"

#include <cmath>

#include "golden/error.h"

namespace ppconv {

const char* to_string(Rounding r) { return r == Rounding::nearest ? "nearest" : "truncate"; }

int Formats::dda_bits(int V, int M) const {
  if (dda_frac_bits) return dda_frac_bits;
  auto clog2 = [](int x) {
    int b = 0;
    while ((1 << b) < x) ++b;
    return b;
  };
  return phase_bits + clog2(V) + clog2(M) + 2;
}

void Formats::validate(const std::string& file) const {
  auto check = [&](int v, int lo, int hi, const char* key) {
    if (v < lo || v > hi)
      throw InputError(file, std::string("format.") + key,
                       std::to_string(v) + " is out of range " + std::to_string(lo) + ".." + std::to_string(hi));
  };
  check(weight_frac_bits, 2, 20, "weight_frac_bits");
  check(phase_bits, 1, 12, "phase_bits");
  check(guard_bits, 0, 12, "guard_bits");
  if (guard_bits > weight_frac_bits)
    throw InputError(file, "format.guard_bits", "must not exceed format.weight_frac_bits");
  if (dda_frac_bits != 0) check(dda_frac_bits, phase_bits, 30, "dda_frac_bits");
  check(lut_bits, 2, 16, "lut_bits");
  if (lut_index_bits != 0) check(lut_index_bits, 1, voxel_bits, "lut_index_bits");
  check(color_bits, 4, 24, "color_bits");
  check(alpha_bits, 4, 24, "alpha_bits");
  if (color_bits > alpha_bits + lut_bits)
    throw InputError(file, "format.color_bits", "must not exceed alpha_bits + lut_bits");
}

}  // namespace ppconv
