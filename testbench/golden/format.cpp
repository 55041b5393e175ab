#include "golden/format.h"

#include "golden/error.h"

namespace ppconv {

void validate_formats(const Formats& f, const std::string& file) {
  auto check = [&](int v, int lo, int hi, const char* key) {
    if (v < lo || v > hi)
      throw InputError(file, std::string("format.") + key,
                       std::to_string(v) + " is out of range " + std::to_string(lo) + ".." + std::to_string(hi));
  };
  check(f.weight_frac_bits, 2, 20, "weight_frac_bits");
  check(f.phase_bits, 1, 12, "phase_bits");
  check(f.guard_bits, 0, 12, "guard_bits");
  if (f.guard_bits > f.weight_frac_bits)
    throw InputError(file, "format.guard_bits", "must not exceed format.weight_frac_bits");
  if (f.dda_frac_bits != 0) check(f.dda_frac_bits, f.phase_bits, 30, "dda_frac_bits");
  check(f.lut_bits, 2, 16, "lut_bits");
  if (f.lut_index_bits != 0) check(f.lut_index_bits, 1, f.voxel_bits, "lut_index_bits");
  check(f.color_bits, 4, 24, "color_bits");
  check(f.alpha_bits, 4, 24, "alpha_bits");
  if (f.color_bits > f.alpha_bits + f.lut_bits)
    throw InputError(file, "format.color_bits", "must not exceed alpha_bits + lut_bits");
}

}  // namespace ppconv
