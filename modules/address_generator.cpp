#include "modules/address_generator.h"

#include "modules/sc_types.h"

namespace ppconv::hw {

AddressGenerator::AddressGenerator(sc_core::sc_module_name name, const CoreParams& params, const RegisterFile& regs)
    : sc_module(name), P_(params), regs_(regs), vi_(size_t(params.Np)), ci_(size_t(params.Np)), ms_(size_t(params.Np)),
      bank_of_pipe_(size_t(params.Np)) {
  bank_req_o.init(size_t(params.Np));
  SC_HAS_PROCESS(AddressGenerator);
  SC_METHOD(tick);
  sensitive << clk_i.pos();
  dont_initialize();
}

namespace {
// x + delta mod m, for x in [0, m) and delta in (-m, m): one conditional correction
inline int64_t addmod(int64_t x, int64_t delta, int64_t m) {
  x += delta;
  return x < 0 ? x + m : x >= m ? x - m : x;
}
}  // namespace

void AddressGenerator::start_frame() {
  d_ = regs_.d();
  ext_i_ = int(regs_.get(EXT_I));
  ext_j_ = int(regs_.get(EXT_J));
  row_cycles_ = int(regs_.get(ROW_CYCLES));
  xp_ = int(regs_.get(SKEW_MOD));
  reads_ = long(regs_.get(EXT_K)) * long(regs_.get(SLICE_CYCLES));
  t_ = -long(regs_.get(PREAMBLE));
  reads_done_ = 0;
  k_ = r_ = g_ = 0;
  const int64_t CI = regs_.get(ADDR_CI);
  ci_step_ = int64_t(d_) * (CI << P_.log2_Np);
  ci_wrap_ = int64_t(d_) * regs_.get(ADDR_CI_WRAP);
  ms_step_ = int64_t(d_) * P_.Np;
  ms_wrap_ = int64_t(d_) * regs_.get(ADDR_MS_WRAP);
  vi0_ = regs_.get(ADDR_VI0);
  ci0_ = regs_.get(ADDR_CI0);
  ms0_ = regs_.get(ADDR_MS0);
  base_ = regs_.get(ADDR_BASE0);
  if (regs_.fault() == FAULT_SKEW) {
    // the rotation one step off: every pipeline reads the word of its neighbour's voxel
    const bool wrap = vi0_ == 0;
    vi0_ = wrap ? ext_i_ - 1 : vi0_ - 1;
    ci0_ -= int64_t(d_) * CI;
    ms0_ = addmod(ms0_, -d_, xp_);
    if (wrap) ci0_ += ci_wrap_, ms0_ = addmod(ms0_, ms_wrap_, xp_);
  }
  for (int p = 0; p < P_.Np; ++p) bank_of_pipe_[size_t(p)] = d_ > 0 ? p : P_.Np - 1 - p;
  running_ = true;
}

void AddressGenerator::next_row(bool new_slice) {
  bool wrap;
  if (!new_slice) {
    wrap = vi0_ == 0;  // the rotation moves by one: pipeline 0's virtual i by -1
    vi0_ = wrap ? ext_i_ - 1 : vi0_ - 1;
    ci0_ -= int64_t(d_) * regs_.get(ADDR_CI);
    base_ += regs_.get(ADDR_ROW_BASE);
  } else {
    vi0_ -= regs_.get(ADDR_JUMP);
    wrap = vi0_ < 0;
    if (wrap) vi0_ += ext_i_;
    ci0_ += regs_.get(ADDR_SLICE_CI);
    ms0_ = addmod(ms0_, regs_.get(ADDR_SLICE_MS), xp_);
    base_ += regs_.get(ADDR_SLICE_BASE);
  }
  if (wrap) ci0_ += ci_wrap_, ms0_ = addmod(ms0_, ms_wrap_, xp_);
}

void AddressGenerator::tick() {
  if (!rst_ni.read()) {
    running_ = false;
    for (auto& o : bank_req_o) o.write(0);
    return;
  }
  if (frame_start_i.read()) start_frame();
  const int Np = P_.Np;
  if (!running_ || t_ < 0 || t_ >= reads_) {
    for (auto& o : bank_req_o) o.write(0);  // the preamble and the drain: no reads
    if (running_) ++t_;
    return;
  }
  if (g_ == 0) {
    // the row's first cycle: each pipeline's terms from pipeline 0's (virtual i = vi0 + p)
    const int64_t CI = regs_.get(ADDR_CI);
    for (int p = 0; p < Np; ++p) {
      int64_t vi = vi0_ + p, ci = ci0_ + int64_t(d_) * CI * p, ms = addmod(ms0_, int64_t(d_) * p, xp_);
      if (vi >= ext_i_) vi -= ext_i_, ci -= ci_wrap_, ms = addmod(ms, -ms_wrap_, xp_);
      vi_[size_t(p)] = vi;
      ci_[size_t(p)] = ci;
      ms_[size_t(p)] = ms;
    }
  }
  for (int p = 0; p < Np; ++p) {
    const int64_t word = (ms_[size_t(p)] >> P_.log2_Np) + ci_[size_t(p)] + base_;
    bank_req_o[size_t(bank_of_pipe_[size_t(p)])].write(bank_req(true, uint32_t(word)));
    // the next cycle: virtual i + N_p
    int64_t& vi = vi_[size_t(p)];
    vi += Np;
    ci_[size_t(p)] += ci_step_;
    ms_[size_t(p)] = addmod(ms_[size_t(p)], ms_step_, xp_);
    if (vi >= ext_i_) vi -= ext_i_, ci_[size_t(p)] -= ci_wrap_, ms_[size_t(p)] = addmod(ms_[size_t(p)], -ms_wrap_, xp_);
  }
  ++reads_done_;
  ++t_;
  if (++g_ == row_cycles_) {
    g_ = 0;
    const bool new_slice = ++r_ == ext_j_;
    if (new_slice) r_ = 0, ++k_;
    next_row(new_slice);
  }
}

}  // namespace ppconv::hw
