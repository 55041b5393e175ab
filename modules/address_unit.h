// ppconv — the address generator's datapath (address_generator.h has the block and its formulas):
// the bank word of each pipeline, formed by adds only, one step a cycle. The SystemC address
// generator steps it once a clock; the tlm level's initiator steps it through a row per
// transaction.
#pragma once
#include <cstdint>
#include <vector>

#include "modules/core_params.h"
#include "modules/register_file.h"

namespace ppconv::hw {

class AddressUnit {
 public:
  explicit AddressUnit(const CoreParams& p) : P_(p), vi_(size_t(p.Np)), ci_(size_t(p.Np)), ms_(size_t(p.Np)) {}
  // The first read's terms, from the registers (and the skew fault).
  void start_frame(const RegisterFile& regs);
  // At a row's first cycle: each pipeline's terms from pipeline 0's (virtual i = vi0 + p).
  void row_start();
  // This cycle's word of virtual pipeline p; then step() for the next cycle.
  int64_t word(int p) const { return (ms_[size_t(p)] >> P_.log2_Np) + ci_[size_t(p)] + base_; }
  void step();
  // After a row's last cycle: the next row's terms (new_slice: the next slice's first row).
  void end_row(bool new_slice);
  int bank_of_pipe(int p) const { return d_ > 0 ? p : P_.Np - 1 - p; }

 private:
  static int64_t addmod(int64_t x, int64_t delta, int64_t m) {  // x in [0, m), delta in (-m, m)
    x += delta;
    return x < 0 ? x + m : x >= m ? x - m : x;
  }
  const CoreParams& P_;
  const RegisterFile* regs_ = nullptr;
  int d_ = 1;
  int64_t ext_i_ = 1, xp_ = 1, CI_ = 0;
  int64_t vi0_ = 0, ci0_ = 0, ms0_ = 0, base_ = 0;
  std::vector<int64_t> vi_, ci_, ms_;
  int64_t ci_step_ = 0, ci_wrap_ = 0, ms_step_ = 0, ms_wrap_ = 0;
  int64_t row_base_ = 0, slice_base_ = 0, slice_ci_ = 0, slice_ms_ = 0, jump_ = 0;
};

inline void AddressUnit::start_frame(const RegisterFile& regs) {
  regs_ = &regs;
  d_ = regs.d();
  ext_i_ = regs.get(EXT_I);
  xp_ = regs.get(SKEW_MOD);
  CI_ = regs.get(ADDR_CI);
  ci_step_ = int64_t(d_) * (CI_ << P_.log2_Np);
  ci_wrap_ = int64_t(d_) * regs.get(ADDR_CI_WRAP);
  ms_step_ = int64_t(d_) * P_.Np;
  ms_wrap_ = int64_t(d_) * regs.get(ADDR_MS_WRAP);
  row_base_ = regs.get(ADDR_ROW_BASE);
  slice_base_ = regs.get(ADDR_SLICE_BASE);
  slice_ci_ = regs.get(ADDR_SLICE_CI);
  slice_ms_ = regs.get(ADDR_SLICE_MS);
  jump_ = regs.get(ADDR_JUMP);
  vi0_ = regs.get(ADDR_VI0);
  ci0_ = regs.get(ADDR_CI0);
  ms0_ = regs.get(ADDR_MS0);
  base_ = regs.get(ADDR_BASE0);
  if (regs.fault() == FAULT_SKEW) {
    // the rotation one step off: every pipeline reads the word of its neighbour's voxel
    const bool wrap = vi0_ == 0;
    vi0_ = wrap ? ext_i_ - 1 : vi0_ - 1;
    ci0_ -= int64_t(d_) * CI_;
    ms0_ = addmod(ms0_, -d_, xp_);
    if (wrap) ci0_ += ci_wrap_, ms0_ = addmod(ms0_, ms_wrap_, xp_);
  }
}

inline void AddressUnit::row_start() {
  for (int p = 0; p < P_.Np; ++p) {
    int64_t vi = vi0_ + p, ci = ci0_ + int64_t(d_) * CI_ * p, ms = addmod(ms0_, int64_t(d_) * p, xp_);
    if (vi >= ext_i_) vi -= ext_i_, ci -= ci_wrap_, ms = addmod(ms, -ms_wrap_, xp_);
    vi_[size_t(p)] = vi;
    ci_[size_t(p)] = ci;
    ms_[size_t(p)] = ms;
  }
}

inline void AddressUnit::step() {
  for (int p = 0; p < P_.Np; ++p) {
    int64_t& vi = vi_[size_t(p)];
    vi += P_.Np;
    ci_[size_t(p)] += ci_step_;
    ms_[size_t(p)] = addmod(ms_[size_t(p)], ms_step_, xp_);
    if (vi >= ext_i_) vi -= ext_i_, ci_[size_t(p)] -= ci_wrap_, ms_[size_t(p)] = addmod(ms_[size_t(p)], -ms_wrap_, xp_);
  }
}

inline void AddressUnit::end_row(bool new_slice) {
  bool wrap;
  if (!new_slice) {
    wrap = vi0_ == 0;  // the rotation moves by one: pipeline 0's virtual i by -1
    vi0_ = wrap ? ext_i_ - 1 : vi0_ - 1;
    ci0_ -= int64_t(d_) * CI_;
    base_ += row_base_;
  } else {
    vi0_ -= jump_;
    wrap = vi0_ < 0;
    if (wrap) vi0_ += ext_i_;
    ci0_ += slice_ci_;
    ms0_ = addmod(ms0_, slice_ms_, xp_);
    base_ += slice_base_;
  }
  if (wrap) ci0_ += ci_wrap_, ms0_ = addmod(ms0_, ms_wrap_, xp_);
}

}  // namespace ppconv::hw
