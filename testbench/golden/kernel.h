// ppconv — the resampling kernels (ARCHITECTURE.md §1) and the weight generator.
#pragma once
#include <string>
#include <vector>

namespace ppconv {

enum class KernelKind { nearest, lagrange2, lagrange3, box, aa_box, aa_tent };

struct Kernel {
  KernelKind kind = KernelKind::lagrange2;
  int width = 3;  // box only
  int M = 2;      // taps per axis, elaborated from the scene (see kernel_taps)

  // True when the weights do not depend on sigma (all but the aa- kernels).
  bool interpolating() const { return kind == KernelKind::nearest || kind == KernelKind::lagrange2 || kind == KernelKind::lagrange3; }
  bool antialiasing() const { return kind == KernelKind::aa_box || kind == KernelKind::aa_tent; }
  // phi: the cell of slot i is [i + phi, i + phi + 1): -1/2 for odd M, 0 for even M. The taps of
  // a sample at x are c .. c+M-1 with c = floor(x + 1 - M/2) = slot - floor((M-1)/2).
  double phi() const { return (M % 2) ? -0.5 : 0.0; }
  int first_tap_offset() const { return -((M - 1) / 2); }

  // Weights for a sample at offset f in [0,1) inside the cell of its slot: x = slot + phi + f,
  // tap l is voxel slot + first_tap_offset() + l. inv_sigma = 1/sigma(k) scales the aa- kernels.
  // The M weights sum to 1.
  void weights(double f, double inv_sigma, double* w) const;
};

const char* to_string(KernelKind k);
// Parses a kernel name; returns false if unknown.
bool parse_kernel(const std::string& name, KernelKind* out);
// M for a kernel: nearest 1, lagrange2 2, lagrange3 3, box width, aa-box ceil(sigma_max) + 1,
// aa-tent ceil(2 sigma_max) + 1, with sigma_max = 1 - k_max/k_0 (equation 2; 1 for parallel).
int kernel_taps(KernelKind k, int width, double sigma_max);

// Fixed-point weight generator (format.h step 3): integer weights with W fraction bits that sum
// to exactly 2^W, for phase in [0, 2^P) and the slice's D (inv_sigma, already quantised).
void fixed_weights(const Kernel& k, int phase, int phase_bits, double inv_sigma, int weight_frac_bits,
                   int* w);

}  // namespace ppconv
