// ppconv — the fixed-point formats (SPEC section 5). THE one place their semantics are written;
// golden-fixed (shearwarp_fixed.cpp), the tlm and cycle levels (modules/) and, later, the rtl
// level implement exactly this.
// README section "Fixed-point formats" repeats the table for users. Scene keys: format.<name>.
//
// Data path of one sample, in hardware order:
//
//  1. Voxels are unsigned integers of `voxel_bits` (8 or 16; taken from the volume).
//
//  2. Shear DDA. Per slice k the host computes, in base-plane units, the step D = 1/sigma(k)
//     and the start T0 = (phi - B_k)/A_k of the cell boundary of voxel 0 (i = A_k u + B_k maps
//     base-plane pixel u to slice coordinate i; phi = -1/2 for odd M, 0 for even M, so that the
//     M-tap window of slot i is always i - floor((M-1)/2) ... and fixed). D, T0 and A = sigma
//     are rounded to nearest with `dda_frac_bits` (F) fraction bits. The DDA of slot i holds
//     T_i = T0 + i*D exactly in F-bit fixed point (int64). The ray served by slot i is
//     u = ceil(T_i), r = u*2^F - T_i in [0, 2^F); the slot is enabled iff r < D (Fig. 7).
//     The offset of the ray inside the cell, in voxel units, is f = (r*A) >> F (F bits), and
//     the weight phase is its top `phase_bits` (P) bits, truncated: phase = f >> (F - P),
//     clamped to 2^P - 1. A disabled slot uses the cell centre, phase = 2^(P-1), so that its
//     value (still used by the k-pass of neighbouring slices) is the voxel-centre estimate.
//     F = 0 in a scene means auto: F = P + ceil(log2 V) + ceil(log2 M) + 2, which keeps the
//     accumulated DDA error (at most (V+1)/2 ulp in base-plane units, times A <= M in voxel
//     units) below one weight step 2^-P for every V up to 1024 (test_fixed checks it).
//     The k-sample lies on its slice: its phase is the cell centre 2^(P-1) for odd M and 0
//     for even M, with the slice's D for the aa- kernels.
//
//  3. Weights are signed with `weight_frac_bits` (W) fraction bits. The weight generator
//     evaluates the kernel in double at f = phase / 2^P (and D for the aa- kernels),
//     normalises, rounds each weight to nearest, and gives the residual of the sum to the
//     weight of largest magnitude so that the M weights sum to exactly 2^W (DC is exact).
//
//  4. Stage arithmetic (three 1D groups of M multiply-adds, equation 9):
//       i-pass  a = R(sum_l w_l v_l,        W - G)   -> G fraction bits
//       j-pass  b = R(sum_m w_m a_m,        W)       -> G fraction bits
//       k-pass  s = R(sum_n w_n b_n,        W + G)   -> integer scalar
//     with G = `guard_bits` and R(x, n) the `rounding` mode: "nearest" is round half up,
//     (x + 2^(n-1)) >> n; "truncate" is floor, x >> n (arithmetic shifts). a and b are
//     signed, stage_bits() = voxel_bits + G + 2 wide (one bit for the sign, one for the
//     overshoot of lagrange3); `saturation` "saturate" clamps them to that range, "wrap"
//     wraps them in two's complement. s is clamped to [0, 2^voxel_bits - 1] in both modes
//     (post-classification needs an index in range).
//
//  5. Classification: index = s >> (voxel_bits - lut_index_bits()); the LUT holds r, g, b and
//     alpha as unsigned Q1.`lut_bits` (1.0 = 2^L), rounded to nearest from the transfer
//     function at scalar index << (voxel_bits - lut_index_bits()).
//
//  6. Compositing, front to back, accumulators Q1.`color_bits` and Q1.`alpha_bits`
//     (1.0 = 2^n): t = R((2^A - Acc_a) * alpha, L) (Q1.A), Acc_a += t, and for each colour
//     channel Acc_c += R(t * c, A + L - C); both saturate at 1.0.
//
// The base-plane image read out is Acc / 2^n as float. The 2D warp is float (host side).
#pragma once
#include <string>

namespace ppconv {

enum class Rounding { nearest, truncate };

struct Formats {
  int voxel_bits = 8;        // from the volume (volume.type); not a scene key
  int weight_frac_bits = 10; // W
  int phase_bits = 8;        // P
  int guard_bits = 4;        // G
  int dda_frac_bits = 0;     // F, 0 = auto (see above); resolved() fills it in
  int lut_bits = 12;         // L
  int lut_index_bits = 0;    // 0 = voxel_bits, at most 12
  int color_bits = 16;       // C
  int alpha_bits = 16;       // A
  Rounding rounding = Rounding::nearest;
  bool saturate = true;

  int stage_bits() const { return voxel_bits + guard_bits + 2; }
  int lut_index() const { return lut_index_bits ? lut_index_bits : (voxel_bits < 12 ? voxel_bits : 12); }
  // F for volume side V and kernel taps M (auto rule above when dda_frac_bits == 0).
  int dda_bits(int V, int M) const;
  // Checks ranges (throws InputError naming `file` and the format.* field).
  void validate(const std::string& file) const;
};

const char* to_string(Rounding r);

}  // namespace ppconv
