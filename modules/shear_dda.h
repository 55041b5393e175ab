// ppconv — the shear block (section 5.2) of one convolution pipeline: it follows the stream
// (slice k, row r, cycle g in the row, the row's rotation rot) from the frame registers and gives
// each voxel the pipeline reads its resampling position: the i-slot of the chain the voxel starts
// in the i-group, and the j-slot of the chain its i-group result will start in the j-group, each
// with the base-plane ray it serves, its weight phase and its enable flag (Fig. 7).
//
// The DDAs step by adds, in F-bit fixed point, from the per-slice registers T0 (the cell boundary
// of slot 0), D = 1/sigma(k) and A = sigma(k): along a row the i-DDA of pipeline p adds d N_p D a
// cycle, at each row it steps back by d D, and a slot that wraps round the row (the ring of
// EXT_I slots, represented in [SLOT_LO, SLOT_LO + EXT_I)) moves by EXT_I D. At a slice's first
// row the DDAs load T0 + slot D (one multiply a slice per DDA). The j-DDA steps once a row.
//
// From a DDA value T (base-plane units): the ray u = ceil(T / 2^F), the remainder
// r = u 2^F - T in [0, 2^F), enabled iff r < D (one ray per slot at most), and the phase, the
// ray's offset in the cell in voxel units (r A) >> F, truncated to its top P bits (clamped to
// 2^P - 1); a disabled slot takes the cell centre 2^(P-1). A slot is enabled when its DDA says so,
// it lies in [SLOT_LO, SLOT_HI] and its ray on the base plane.
#pragma once
#include <cstdint>

#include "modules/core_params.h"
#include "modules/element.h"
#include "modules/register_file.h"

namespace ppconv::hw {

struct SlotState {
  int64_t ray = 0;
  bool enabled = false;
  int phase = 0;
};

// The ray, enable and phase of a DDA value (combinational logic of the shear block).
SlotState resolve_slot(int64_t T, int64_t D, int64_t A, int F, int P, bool round_phase);

class ShearDda {
 public:
  // For the pipeline wired to bank n; its position in the stream's row (skew index g N_p + p) is
  // p = n, or N_p - 1 - n for a mirrored frame.
  ShearDda(const CoreParams& params, const RegisterFile& regs, int n);
  int virtual_pipe() const { return p_; }
  // At frame start: the stream's first position (START_K, START_ROW, START_ROT) and the frame's
  // registers. The first call to element() gives stream cycle -PREAMBLE.
  void start_frame();
  // The resampling fields of this cycle's voxel (si, u, pi, ei, sj, w, pj, ej, jnext, k), its
  // skew index and tag, then one step; true when the voxel comes from a read (not the preamble or
  // the drain).
  bool element(Element* e);
  long cycle() const { return t_; }
  int slice() const { return k_; }
  int row() const { return r_; }

 private:
  void load_slice();   // the DDAs at a slice's row
  void load_j(bool reload);  // the j-DDA of this row (reload: from the slice table)
  void step_i(int64_t dslot);
  int64_t norm_i(int64_t s, int64_t* T) const;

  const CoreParams& P_;
  const RegisterFile& regs_;
  int n_, p_ = 0;
  // frame registers
  int d_ = 1, ext_i_ = 1, ext_j_ = 1, row_cycles_ = 1, slot_lo_ = 0, hi_i_ = 0, hi_j_ = 0, base_w_ = 0, base_h_ = 0;
  int F_ = 16, Pb_ = 8;
  long reads_ = 0;
  bool round_phase_ = false, invert_ei_ = false, dda_fault_ = false;
  // the stream
  long t_ = 0;
  int k_ = 0, r_ = 0, g_ = 0, rot_ = 0;
  // i-DDA of this pipeline: the slot of the chain its voxel starts and its DDA value
  int64_t si_ = 0, Ti_ = 0, si0_ = 0, Ti0_ = 0;  // now, and at the row's first cycle
  int64_t Di_ = 0, Ai_ = 0, step_ = 0, wrap_ = 0;  // the slice's D, A, the step d N_p D and EXT_I D
  // j-DDA: the j-slot of this row's chains, its DDA value, whether it lies in the next slice
  int64_t sj_ = 0, Tj_ = 0, Dj_ = 0, Aj_ = 0;
  bool jnext_ = false;
  SlotState j_;
  uint8_t row_flags_ = 0;  // the flags the row's j-slot gives every element of the row: kLive, kEj, kJnext
};

}  // namespace ppconv::hw
