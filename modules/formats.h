// ppconv — the fixed-point formats: their names, widths and modes (a description, no arithmetic).
// The model under test (modules/), the golden reference (testbench/golden) and the driver all read
// this header; what each step computes is specified in ARCHITECTURE.md ("Fixed-point formats"),
// and each side implements it with its own code. Scene keys: format.<name>.
#pragma once

namespace ppconv {

enum class Rounding { nearest, truncate };  // round half up, or floor (arithmetic shifts)

inline const char* to_string(Rounding r) { return r == Rounding::nearest ? "nearest" : "truncate"; }

struct Formats {
  int voxel_bits = 8;        // unsigned voxels; from the volume (volume.type), not a scene key
  int weight_frac_bits = 10; // W: signed weights, 1.0 = 2^W, the M weights sum to exactly 2^W
  int phase_bits = 8;        // P: the weight generator's input, a ray's offset in its cell
  int guard_bits = 4;        // G: fraction bits kept between the i, j and k passes
  int dda_frac_bits = 0;     // F: shear DDA fraction bits; 0 = auto (dda_bits)
  int lut_bits = 12;         // L: transfer-function entries r, g, b, alpha as Q1.L
  int lut_index_bits = 0;    // the LUT is indexed by the top bits of the sample; 0 = voxel_bits (at most 12)
  int color_bits = 16;       // C: colour accumulators, Q1.C
  int alpha_bits = 16;       // A: opacity accumulator, Q1.A
  Rounding rounding = Rounding::nearest;  // every rounding of the data path
  bool saturate = true;      // stage registers saturate (true) or wrap (false)
  int stage_width = 0;       // the stage registers' width; 0 = auto (stage_bits)

  // a and b are signed, voxel_bits + G + 2 wide: a sign bit and a bit for lagrange3's overshoot
  // (which then never saturates); a narrower stage_width makes the saturation or wrap reachable.
  int stage_bits() const { return stage_width ? stage_width : voxel_bits + guard_bits + 2; }
  int lut_index() const { return lut_index_bits ? lut_index_bits : (voxel_bits < 12 ? voxel_bits : 12); }
  // F for a core built for sides up to V and M taps: dda_frac_bits, or when 0 the auto rule
  // P + ceil(log2 V) + ceil(log2 M) + 2, which keeps the DDA's accumulated error below one weight
  // step 2^-P for every V up to 1024.
  int dda_bits(int V, int M) const {
    if (dda_frac_bits) return dda_frac_bits;
    auto clog2 = [](int x) {
      int b = 0;
      while ((1 << b) < x) ++b;
      return b;
    };
    return phase_bits + clog2(V) + clog2(M) + 2;
  }
};

}  // namespace ppconv
