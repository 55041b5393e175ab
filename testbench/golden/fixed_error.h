// ppconv — golden-fixed's error model (README "Fixed-point error analysis").
//
// golden-fixed computes a schedule: which slots are enabled, which ray each serves, which slices
// the k-pass combines. Its *exact model* is that same schedule evaluated without quantisation:
// every offset exact (A(k) u + B(k) - phi - slot, from the ray the DDA chose), every weight the
// kernel's own at that offset and at 1/sigma(k), real arithmetic, and compositing in double with
// the transfer function itself. What separates golden-fixed from it is the formats alone, and
// this file bounds that from the formats (and two numbers of the data): per sample in voxel
// levels (sample_bound), and per base-plane ray through compositing (CompositeBound).
//
// golden-float differs from the exact model only where the slot rule does (box and the aa-
// kernels: the k-pass combines one slot across slices; ARCHITECTURE.md §6); for the interpolating
// kernels the two agree up to the cell-edge choice of the DDA.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "golden/format.h"
#include "golden/kernel.h"
#include "golden/transfer.h"
#include "golden/view.h"
#include "golden/volume.h"

namespace ppconv {

// What the bound needs of the data: the largest voxel value and the largest difference between
// two neighbouring voxels along any axis, the volume padded with zeros (taps outside read 0).
struct DataStats {
  double vmax = 255;
  double step = 255;
};
DataStats data_stats(const Volume& v);

// The bound on |s - s*| (golden-fixed's sample against the exact model's, both clamped to the
// voxel range), in voxel levels, derived pass by pass (the stage registers not saturating, as
// at the default stage width):
//   a: E_a = dev_i + rho 2^-G
//   b: E_b = gain_j E_a + dev_j + rho 2^-G
//   s: E_s = gain_k E_b + dev_k + rho
// rho: 1/2 (round half up) or 1 (truncation) of the rounded result's unit. gain: the largest
// sum |w_q| / 2^W of the pass's quantised weights. dev: the largest error of the quantised
// weights at the truncated phase against the exact weights at the exact offset, applied to the
// exact inputs: with c = w_q/2^W - w (sum c = 0), |sum c x| <= min(range(x) sum |c| / 2,
// step(x) sum_l |c_0 + ... + c_l|), maximised over every phase and every exact offset its cell
// of 2^-P (widened by the DDA's error) holds; for the aa- kernels, over every slice's sigma.
// The DDA's offset error: from each slice's rounded registers (at most (3/2 + (n + 1) sigma_max / 2)
// 2^-F for slot indices up to n; parallel views, whose D is exact, far less).
struct SampleBound {
  double dda = 0;                       // the DDA's offset error, voxels
  double dev_i = 0, dev_j = 0, dev_k = 0;  // the weights' and phases' part of each pass
  double gain_j = 1, gain_k = 1;
  double rho = 0.5;                     // per rounding, in its unit
  int guard_bits = 4;
  double a = 0, b = 0, s = 0;           // E_a, E_b, E_s
};
SampleBound sample_bound(const Factorization& fz, const Kernel& kr, const Formats& fm, const DataStats& d,
                         bool border = false);

// The exact model's samples: sample(i, j, k) for the slot (i, j) golden-fixed serves on slice k,
// unclamped. Slices are evaluated lazily and kept.
class ExactModel {
 public:
  ExactModel(const Volume& vol, const Factorization& fz, const Kernel& kr, const Formats& fm, bool border = false);
  double sample(int i, int j, int k);

 private:
  struct Slice {
    bool ready = false;
    std::vector<double> wi, wj;  // exact weights of every i- and j-slot, M each
    std::vector<double> wk;      // the k-pass's weights of this slice
  };
  const Slice& slice(int k);
  double b(int x, int y, int kk);  // the exact j-pass value of slot (x, y) (indices from lo) on slice kk
  const Volume& vol_;
  const Factorization& fz_;
  Kernel kr_;
  Formats fm_;
  int M_, off_, lo_, si_n_, sj_n_;
  long st_i_, st_j_, st_k_, k_origin_;
  std::vector<Slice> slices_;
};

// The base-plane bound per ray, through compositing (format steps 5 and 6), from each sample's
// exact-model value s* and the sample bound E_s: with the exact transmittance T*, per sample
//   e_alpha = max |alpha(x) - alpha(s*)| over x in [s* - E_s - (2^(voxel - lut_index) - 1), s* + E_s]
//             + 2^-(L+1)   (the LUT index drops bits, its entries round to nearest; e_color alike)
//   dA' = dA (1 - (alpha - e_alpha)+) + T* e_alpha + rho 2^-A
//   dt  = dA (alpha + e_alpha) + T* e_alpha + rho 2^-A
//   dC' = dC + dt min(1, c + e_color) + t* e_color + rho 2^-C
// which bounds |acc - exact| of golden-fixed's accumulators (each step an identity of the
// recurrence and the triangle inequality; the saturation at 1.0 only moves towards the exact).
// exact() is the exact model's base plane (premultiplied RGBA), bound() the bound per pixel
// (RGB and alpha).
class CompositeBound {
 public:
  CompositeBound(const Formats& fm, const TransferFunction& tf, int base_w, int base_h, double sample_bound);
  void add(int u, int w, double s_exact);  // the ray's next sample, front to back
  std::array<double, 4> exact(int u, int w) const;
  std::array<double, 4> bound(int u, int w) const;
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  double local_dev(const std::vector<std::pair<double, double>>& pts, double lo, double x, double hi) const;
  Formats fm_;
  const TransferFunction& tf_;
  int w_, h_;
  double es_, rho_, vmax_, idx_drop_, lut_half_;
  std::vector<std::pair<double, double>> alpha_pts_;
  std::array<std::vector<std::pair<double, double>>, 3> color_pts_;
  struct Ray {
    double T = 1, c[3] = {0, 0, 0};
    double dA = 0, dC[3] = {0, 0, 0};
  };
  std::vector<Ray> rays_;
};

}  // namespace ppconv
