// ppconv — the weight generator (Fig. 6(c), Table 2): a stage's weight from its chain's phase,
// in the core's integer arithmetic. For Lagrange interpolation and the box it is a ROM of 2^P
// phases x M taps, built at elaboration from the weights' exact rational values; for the aa-
// kernels it reads the register file's weight table (the host writes it per frame, since those
// weights follow sigma(k)).
//
// ROM entry (phase ph, tap l): the weight w_l = n_l / 2^E as an exact fraction, rounded half up
// to W fraction bits, r_l = floor((n_l 2^W + 2^(E-1)) / 2^E); the residual 2^W - sum r_l goes to
// the first tap of largest |n_l|, so that the M weights sum to exactly 2^W:
//   M = 1:       n = (1), E = 0
//   lagrange2:   n = (2^P - ph, ph), E = P                         (1 - f, f with f = ph/2^P)
//   lagrange3:   T = 2 ph - 2^P (tau = T / 2^(P+1)), E = 2P + 3:
//                n = (T (T - 2^(P+1)), 2 (2^(2P+2) - T^2), T (T + 2^(P+1)))
//   box:         r_l = floor((2^(W+1) + M) / 2M) each, the residual to tap 0
#pragma once
#include <cstdint>
#include <vector>

#include "modules/core_params.h"
#include "modules/register_file.h"

namespace ppconv::hw {

class WeightGenerator {
 public:
  WeightGenerator(const CoreParams& p, const RegisterFile& regs);
  // The M weights (real tap order) of a chain with phase `phase` on slice k (k only matters for the
  // weight table). The pointer holds until the next frame's registers are written.
  const int32_t* weights(int phase, int k) const {
    return rom_now_ ? rom_now_ + size_t(phase) * size_t(M_) : regs_.weights(regs_.clamp_slice(k), phase);
  }
  // This frame's ROM (phase-major, M weights a phase), or null when the weights come from the
  // register file's table.
  const int32_t* rom() const { return rom_now_; }
  // Reads WEIGHT_MODE and FAULT (once a frame, at frame start); false when WEIGHT_MODE asks for
  // what this core was not built with (Lagrange beyond M = 3, a table without one).
  bool start_frame(bool has_table);
  // The ROM's entry computed on its own (the same integer formulas), for tests.
  static void lagrange(int M, int phase, int P, int W, bool truncate, int32_t* w);
  static void box(int M, int W, bool truncate, int32_t* w);

 private:
  const RegisterFile& regs_;
  int M_;
  WeightMode mode_ = WEIGHT_LAGRANGE;
  bool truncate_ = false;  // the weights-truncated fault
  std::vector<int32_t> rom_, box_;  // [rounded, truncated] x phase x tap
  size_t rom_stride_ = 0;
  const int32_t* rom_now_ = nullptr;
};

}  // namespace ppconv::hw
