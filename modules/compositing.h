// ppconv — a rendering pipeline's classification result composited into its ray's accumulator,
// front to back (Q1.A opacity, Q1.C colour, LUT entries Q1.L):
//   t = R((2^A - acc_a) alpha, L),  acc_a += t,  acc_c += R(t c, A + L - C),
// each accumulator saturating at 1.0; R adds half an LSB before the shift (round half up) or not
// (truncate). The cycle level's rendering pipelines and the tlm level's compositing use it.
#pragma once
#include <cstdint>

#include "modules/register_file.h"
#include "modules/sc_types.h"

namespace ppconv::hw {

struct Compositing {
  int L = 12, A = 16, C = 16;
  bool nearest = true;
  Accum composite(const Accum& acc, const LutEntry& e) const {
    const int64_t oneA = int64_t(1) << A, oneC = int64_t(1) << C;
    const int64_t t = R((oneA - int64_t(acc.a)) * int64_t(e.a), L);
    Accum o;
    const int64_t a = int64_t(acc.a) + t;
    o.a = uint32_t(a > oneA ? oneA : a);
    const int n = A + L - C;
    const int64_t r = int64_t(acc.r) + R(t * int64_t(e.r), n), g = int64_t(acc.g) + R(t * int64_t(e.g), n),
                  b = int64_t(acc.b) + R(t * int64_t(e.b), n);
    o.r = uint32_t(r > oneC ? oneC : r);
    o.g = uint32_t(g > oneC ? oneC : g);
    o.b = uint32_t(b > oneC ? oneC : b);
    return o;
  }

 private:
  int64_t R(int64_t x, int n) const { return (x + (nearest && n > 0 ? int64_t(1) << (n - 1) : 0)) >> n; }
};

}  // namespace ppconv::hw
