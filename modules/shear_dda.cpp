#include "modules/shear_dda.h"

#include <algorithm>

namespace ppconv::hw {

SlotState resolve_slot(int64_t T, int64_t D, int64_t A, int F, int P, bool round_phase) {
  SlotState s;
  const int64_t one = int64_t(1) << F;
  s.ray = (T + one - 1) >> F;               // ceil(T / 2^F)
  const int64_t rem = (s.ray << F) - T;     // in [0, 2^F)
  s.enabled = rem < D;
  if (s.enabled) {
    const int64_t f = (rem * A) >> F;       // the offset in the cell, voxel units, F fraction bits
    const int sh = F - P;
    int64_t ph = sh <= 0 ? f : round_phase ? (f + (int64_t(1) << (sh - 1))) >> sh : f >> sh;
    const int64_t top = (int64_t(1) << P) - 1;
    s.phase = int(ph > top ? top : ph);
  } else {
    s.phase = 1 << (P - 1);
  }
  return s;
}

ShearDda::ShearDda(const CoreParams& params, const RegisterFile& regs, int n) : P_(params), regs_(regs), n_(n) {}

void ShearDda::start_frame() {
  d_ = regs_.d();
  p_ = d_ > 0 ? n_ : P_.Np - 1 - n_;
  ext_i_ = int(regs_.get(EXT_I));
  ext_j_ = int(regs_.get(EXT_J));
  row_cycles_ = int(regs_.get(ROW_CYCLES));
  slot_lo_ = int(regs_.get(SLOT_LO));
  hi_i_ = int(regs_.get(SLOT_HI_I));
  hi_j_ = int(regs_.get(SLOT_HI_J));
  base_w_ = int(regs_.get(BASE_W));
  base_h_ = int(regs_.get(BASE_H));
  F_ = P_.dda_frac_bits;
  Pb_ = P_.fmt.phase_bits;
  reads_ = long(regs_.get(EXT_K)) * long(regs_.get(SLICE_CYCLES));
  const Fault f = regs_.fault();
  round_phase_ = f == FAULT_PHASE_ROUNDED;
  invert_ei_ = f == FAULT_ENABLE_INVERTED;
  dda_fault_ = f == FAULT_DDA_INCREMENT;
  t_ = -long(regs_.get(PREAMBLE));
  k_ = int(regs_.get(START_K));
  r_ = int(regs_.get(START_ROW));
  rot_ = int(regs_.get(START_ROT));
  g_ = 0;
  load_slice();
  load_j(true);
}

int64_t ShearDda::norm_i(int64_t s, int64_t* T) const {
  if (s < slot_lo_) {
    s += ext_i_;
    *T += wrap_;
  } else if (s >= slot_lo_ + ext_i_) {
    s -= ext_i_;
    *T -= wrap_;
  }
  return s;
}

void ShearDda::load_slice() {
  const SliceEntry& S = regs_.slice(regs_.clamp_slice(k_));
  Di_ = S.D;
  Ai_ = S.A;
  const int64_t Dstep = Di_ + (dda_fault_ ? 1 : 0);
  step_ = int64_t(d_) * P_.Np * Dstep;
  wrap_ = int64_t(ext_i_) * Dstep;
  // the virtual i this pipeline reads at the row's first cycle, and the slot of its chain
  int vi = p_ - rot_;
  if (vi < 0) vi += ext_i_;
  const int64_t unwrapped = d_ > 0 ? vi + P_.below : int64_t(ext_i_) - 1 - P_.above - vi;
  int64_t s = unwrapped < slot_lo_ ? unwrapped + ext_i_ : unwrapped >= slot_lo_ + ext_i_ ? unwrapped - ext_i_ : unwrapped;
  si0_ = s;
  Ti0_ = S.T0i + s * Di_;
  si_ = si0_;
  Ti_ = Ti0_;
}

void ShearDda::load_j(bool reload) {
  // the chain this row's i-group results start serves j-slot r + below (d > 0) or
  // EXT_J - 1 - above - r (d < 0) in this slice, or, represented in [SLOT_LO, SLOT_LO + EXT_J),
  // a slot of the next slice
  const int64_t unwrapped = d_ > 0 ? r_ + P_.below : int64_t(ext_j_) - 1 - P_.above - r_;
  bool next = false;
  int64_t s = unwrapped;
  if (s >= slot_lo_ + ext_j_) s -= ext_j_, next = true;
  else if (s < slot_lo_) s += ext_j_, next = true;
  if (reload || next != jnext_) {
    // a slice's first row, or the slot moved to the next slice: T0 + slot D of that slice
    const SliceEntry& S = regs_.slice(regs_.clamp_slice(k_ + (next ? 1 : 0)));
    Dj_ = S.D;
    Aj_ = S.A;
    Tj_ = S.T0j + s * Dj_;
  } else {
    Tj_ += int64_t(d_) * (Dj_ + (dda_fault_ ? 1 : 0));  // the next row's slot: one step of d
  }
  sj_ = s;
  jnext_ = next;
  j_ = resolve_slot(Tj_, Dj_, Aj_, F_, Pb_, round_phase_);
  const bool ej = j_.enabled && sj_ >= slot_lo_ && sj_ <= hi_j_ && j_.ray >= 0 && j_.ray < base_h_;
  row_flags_ = uint8_t(kLive | (ej ? kEj : 0) | (jnext_ ? kJnext : 0));
}

bool ShearDda::element(Element* e) {
  const SlotState i = resolve_slot(Ti_, Di_, Ai_, F_, Pb_, round_phase_);
  e->k = int16_t(k_);
  e->si = int16_t(si_);
  e->u = int16_t(i.ray);
  e->pi = uint16_t(i.phase);
  e->sj = int16_t(sj_);
  e->w = int16_t(j_.ray);
  e->pj = uint16_t(j_.phase);
  const bool ei = (i.enabled != invert_ei_) && si_ >= slot_lo_ && si_ <= hi_i_ && i.ray >= 0 && i.ray < base_w_;
  const bool read = t_ >= 0 && t_ < reads_;
  e->flags = uint8_t(row_flags_ | (ei ? kEi : 0) | (t_ + 1 == reads_ ? kLast : 0));
  e->m = int16_t(g_ * P_.Np + p_);
  e->id = read ? int32_t(t_ * P_.Np + p_) : -1;
  // one step of the stream
  ++t_;
  if (++g_ < row_cycles_) {
    si_ += int64_t(d_) * P_.Np;
    Ti_ += step_;
    si_ = norm_i(si_, &Ti_);
    return read;
  }
  g_ = 0;
  if (++r_ == ext_j_) {
    r_ = 0;
    ++k_;
    rot_ += int(regs_.get(ADDR_JUMP));
    if (rot_ >= ext_i_) rot_ -= ext_i_;
    load_slice();
    load_j(true);
    return read;
  }
  if (++rot_ == ext_i_) rot_ = 0;
  // the row's first cycle reads virtual i one lower: the chain's slot moves by -d
  si0_ -= d_;
  Ti0_ -= int64_t(d_) * (Di_ + (dda_fault_ ? 1 : 0));
  si0_ = norm_i(si0_, &Ti0_);
  si_ = si0_;
  Ti_ = Ti0_;
  load_j(false);
  return read;
}

}  // namespace ppconv::hw
