#include "golden/kernel.h"

#include <cmath>
#include <cstdlib>

namespace ppconv {

const char* to_string(KernelKind k) {
  switch (k) {
    case KernelKind::nearest: return "nearest";
    case KernelKind::lagrange2: return "lagrange2";
    case KernelKind::lagrange3: return "lagrange3";
    case KernelKind::box: return "box";
    case KernelKind::aa_box: return "aa-box";
    case KernelKind::aa_tent: return "aa-tent";
  }
  return "?";
}

bool parse_kernel(const std::string& n, KernelKind* out) {
  static const std::pair<const char*, KernelKind> names[] = {
      {"nearest", KernelKind::nearest}, {"lagrange2", KernelKind::lagrange2}, {"lagrange3", KernelKind::lagrange3},
      {"box", KernelKind::box},         {"aa-box", KernelKind::aa_box},       {"aa-tent", KernelKind::aa_tent}};
  for (const auto& [s, k] : names)
    if (n == s) {
      *out = k;
      return true;
    }
  return false;
}

int kernel_taps(KernelKind k, int width, double sigma_max) {
  // A small epsilon keeps an exactly integral sigma_max from growing M by rounding noise.
  const double s = sigma_max - 1e-9;
  switch (k) {
    case KernelKind::nearest: return 1;
    case KernelKind::lagrange2: return 2;
    case KernelKind::lagrange3: return 3;
    case KernelKind::box: return width;
    case KernelKind::aa_box: return static_cast<int>(std::ceil(s)) + 1;
    case KernelKind::aa_tent: return static_cast<int>(std::ceil(2 * s)) + 1;
  }
  return 1;
}

void Kernel::weights(double f, double inv_sigma, double* w) const {
  const int off = first_tap_offset();
  switch (kind) {
    case KernelKind::nearest:
      w[0] = 1;
      return;
    case KernelKind::lagrange2:
      w[0] = 1 - f;
      w[1] = f;
      return;
    case KernelKind::lagrange3: {
      const double t = f - 0.5;  // x - round(x), in [-1/2, 1/2)
      w[0] = t * (t - 1) / 2;
      w[1] = 1 - t * t;
      w[2] = t * (t + 1) / 2;
      return;
    }
    case KernelKind::box:
      for (int l = 0; l < M; ++l) w[l] = 1.0 / M;
      return;
    case KernelKind::aa_box:
    case KernelKind::aa_tent: {
      double sum = 0;
      for (int l = 0; l < M; ++l) {
        const double d = (phi() + f - off - l) * inv_sigma;  // (x - tap) / sigma
        double h;
        // box: the taps in [x - sigma/2, x + sigma/2), i.e. d in (-1/2, 1/2]
        if (kind == KernelKind::aa_box) h = (d > -0.5 && d <= 0.5) ? 1.0 : 0.0;
        else h = std::fabs(d) < 1 ? 1 - std::fabs(d) : 0.0;
        w[l] = h;
        sum += h;
      }
      if (sum > 0) {
        for (int l = 0; l < M; ++l) w[l] /= sum;
      } else {  // cannot happen with M from kernel_taps; nearest as a defined fallback
        for (int l = 0; l < M; ++l) w[l] = (l == -off) ? 1 : 0;
      }
      return;
    }
  }
}

void fixed_weights(const Kernel& k, int phase, int phase_bits, double inv_sigma, int weight_frac_bits, int* w) {
  double wf[64];
  k.weights(std::ldexp(double(phase), -phase_bits), inv_sigma, wf);
  const double one = std::ldexp(1.0, weight_frac_bits);
  long sum = 0;
  int big = 0;
  for (int l = 0; l < k.M; ++l) {
    w[l] = static_cast<int>(std::floor(wf[l] * one + 0.5));
    sum += w[l];
    if (std::fabs(wf[l]) > std::fabs(wf[big])) big = l;
  }
  w[big] += static_cast<int>((1L << weight_frac_bits) - sum);
}

}  // namespace ppconv
