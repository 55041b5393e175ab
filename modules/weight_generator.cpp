#include "modules/weight_generator.h"

#include <cstdlib>

namespace ppconv::hw {
namespace {

// r_l = n_l 2^W / 2^E rounded half up (or truncated); the residual to the first largest |n_l|.
void from_fractions(const int64_t* n, int M, int E, int W, bool truncate, int32_t* w) {
  int64_t sum = 0;
  int big = 0;
  for (int l = 0; l < M; ++l) {
    const int64_t x = n[l] * (int64_t(1) << W);
    const int64_t r = E == 0 ? x : (truncate ? x >> E : (x + (int64_t(1) << (E - 1))) >> E);
    w[l] = int32_t(r);
    sum += r;
    if (std::llabs(n[l]) > std::llabs(n[big])) big = l;
  }
  w[big] += int32_t((int64_t(1) << W) - sum);
}

}  // namespace

void WeightGenerator::lagrange(int M, int phase, int P, int W, bool truncate, int32_t* w) {
  int64_t n[3] = {0, 0, 0};
  int E = 0;
  if (M == 1) {
    n[0] = 1;
  } else if (M == 2) {
    n[0] = (int64_t(1) << P) - phase;
    n[1] = phase;
    E = P;
  } else {
    const int64_t T = 2 * int64_t(phase) - (int64_t(1) << P), two = int64_t(1) << (P + 1);
    n[0] = T * (T - two);
    n[1] = 2 * ((int64_t(1) << (2 * P + 2)) - T * T);
    n[2] = T * (T + two);
    E = 2 * P + 3;
  }
  from_fractions(n, M, E, W, truncate, w);
}

void WeightGenerator::box(int M, int W, bool truncate, int32_t* w) {
  // 1/M each: floor(2^W / M + 1/2) = floor((2^(W+1) + M) / 2M), or floor(2^W / M) truncated
  const int64_t one = int64_t(1) << W;
  const int64_t r = truncate ? one / M : (2 * one + M) / (2 * M);
  for (int l = 0; l < M; ++l) w[l] = int32_t(r);
  w[0] += int32_t(one - r * M);
}

WeightGenerator::WeightGenerator(const CoreParams& p, const RegisterFile& regs) : regs_(regs), M_(p.M) {
  const int P = p.fmt.phase_bits, W = p.fmt.weight_frac_bits, phases = 1 << P;
  rom_stride_ = size_t(phases) * size_t(M_);
  // the box: the same weights for every phase
  box_.assign(2 * rom_stride_, 0);
  for (int t = 0; t < 2; ++t)
    for (int ph = 0; ph < phases; ++ph) box(M_, W, t == 1, &box_[size_t(t) * rom_stride_ + size_t(ph) * M_]);
  if (M_ <= 3) {
    rom_.assign(2 * rom_stride_, 0);
    for (int t = 0; t < 2; ++t)
      for (int ph = 0; ph < phases; ++ph) lagrange(M_, ph, P, W, t == 1, &rom_[size_t(t) * rom_stride_ + size_t(ph) * M_]);
  }
}

bool WeightGenerator::start_frame(bool has_table) {
  const int64_t mode = regs_.get(WEIGHT_MODE);
  truncate_ = regs_.fault() == FAULT_WEIGHTS_TRUNCATED;
  if (mode == WEIGHT_LAGRANGE && rom_.empty()) return false;  // (no Lagrange ROM beyond M = 3)
  if (mode == WEIGHT_TABLE && !has_table) return false;
  if (mode < WEIGHT_LAGRANGE || mode > WEIGHT_TABLE) return false;
  mode_ = WeightMode(mode);
  const size_t t = truncate_ ? rom_stride_ : 0;
  rom_now_ = mode_ == WEIGHT_LAGRANGE ? &rom_[t] : mode_ == WEIGHT_BOX ? &box_[t] : nullptr;
  return true;
}

}  // namespace ppconv::hw
