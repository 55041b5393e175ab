// ppconv — the core's register map: what the host writes through the register port
// (reg_we_i, reg_addr_i, reg_wdata_i: one 64-bit word a cycle) before it pulses frame_start_i.
// Every value that changes with the scene and the view is here; the elaboration parameters
// (core_params.h) are not. The driver (testbench/driver) computes these values from the view's
// factorisation; ARCHITECTURE.md "Register map" gives each one's formula. This header is a
// description shared with the driver: addresses, field meanings, the fault catalogue.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ppconv::hw {

// ---- scalar registers (address = the enum value). Signed values are two's complement in 64 bits.
enum Reg : uint32_t {
  FAULT = 0x00,          // fault select: 0 none, else a Fault (below) injected into the core
  ORDER = 0x01,          // bit 0: mirrored (d = -1): the stream runs against storage along i, j and k
  EXT_I = 0x02,          // streamed extents: the storage extents of the i and j axes (multiples of N_p)
  EXT_J = 0x03,
  EXT_K = 0x04,          //   and the slices streamed (the volume's N_k)
  N_I = 0x05,            // the volume's extents: taps at or past them, or below 0, read 0
  N_J = 0x06,
  N_K = 0x07,
  SLOT_LO = 0x08,        // the lowest i and j slot served (signed): 0, or -above with border slots
  SLOT_HI_I = 0x09,      // the highest i slot served: N_I - 1, or N_I - 1 + below with border slots
  SLOT_HI_J = 0x0A,      // the same along j
  ROW_CYCLES = 0x0B,     // EXT_I / N_p: the length of the j-delay and of the left-folding delay
  SLICE_CYCLES = 0x0C,   // EXT_I EXT_J / N_p: the length of the k-delay
  START_K = 0x0D,        // the stream's first slice (signed: the preamble starts before slice 0)
  START_ROW = 0x0E,      //   its first row
  START_ROT = 0x0F,      //   the rotation of that row: (row + slice + ROT0) mod EXT_I
  PREAMBLE = 0x10,       // cycles from frame_start_i to the first read
  SKEW_MOD = 0x11,       // X_p, the storage x extent: the skew index is (x + y + z) mod X_p
  ADDR_CI = 0x12,        // bank words per step of the real i coordinate (0, X_p/N_p or X_p Y_p/N_p)
  ADDR_CI_WRAP = 0x13,   // ADDR_CI * EXT_I
  ADDR_MS_WRAP = 0x14,   // EXT_I mod X_p
  ADDR_ROW_BASE = 0x15,  // the row term's step per row (signed): d * (words per step of the real j)
  ADDR_SLICE_BASE = 0x16,  // its step from a slice's last row to the next slice's first (signed)
  ADDR_SLICE_CI = 0x17,  // pipeline 0's i term's step at a slice change (signed)
  ADDR_SLICE_MS = 0x18,  // pipeline 0's skew index's step at a slice change (mod X_p)
  ADDR_JUMP = 0x19,      // the rotation's step at a slice change: (2 - EXT_J) mod EXT_I
  ADDR_VI0 = 0x1A,       // at the first read: pipeline 0's virtual i, (-ROT0) mod EXT_I
  ADDR_CI0 = 0x1B,       //   its i term ADDR_CI * (real i)
  ADDR_MS0 = 0x1C,       //   its skew index (x + y + z) mod X_p
  ADDR_BASE0 = 0x1D,     //   the row term (words of the real j and the storage slice)
  WEIGHT_MODE = 0x1E,    // a WeightMode (below)
  K_PHASE = 0x1F,        // the k-sample's phase: 2^(P-1) for odd M (the cell centre), 0 for even M
  BASE_W = 0x20,         // the base plane's size (the rays u < BASE_W, w < BASE_H)
  BASE_H = 0x21,
  kScalarCount = 0x22,
};

// ---- tables
// The per-slice table: slice k's DDA constants, in base-plane units with F fraction bits (signed).
constexpr uint32_t kSliceTable = 0x00010000;  // + 4 k + field
enum SliceField : uint32_t {
  SLICE_T0I = 0,  // the cell boundary of i-slot 0: (phi - B_i(k)) / A(k)
  SLICE_T0J = 1,  // of j-slot 0
  SLICE_D = 2,    // the DDA's step per slot: 1 / sigma(k)
  SLICE_A = 3,    // sigma(k): scales a remainder in base-plane units to voxel units
};
// The transfer-function table (LUT): entry e as two words, r | g << 32 and b | alpha << 32,
// each channel unsigned Q1.L.
constexpr uint32_t kLut = 0x00020000;  // + 2 e + half
// The aa- kernels' weight table: for slice k and phase ph, ceil(M/2) words of two signed 32-bit
// weights (tap 2q in the low half, tap 2q + 1 in the high half).
constexpr uint32_t kWeightTable = 0x10000000;  // + (k 2^P + ph) ceil(M/2) + q

// How the weight generator makes a stage's weight from its chain's phase.
enum WeightMode : uint32_t {
  WEIGHT_LAGRANGE = 0,  // Lagrange interpolation of order M - 1 (nearest, lagrange2, lagrange3: M <= 3)
  WEIGHT_BOX = 1,       // 1/M each, whatever the phase
  WEIGHT_TABLE = 2,     // the weight table (needs a core built with weight_table)
};

// ---- the fault catalogue: a deliberate fault in the core (the FAULT register), for a regression
// that must fail. Golden-fixed never sees it.
enum Fault : uint32_t {
  FAULT_NONE = 0,
  FAULT_J_DELAY_LONG,      // the j-delay one cycle too long
  FAULT_J_DELAY_SHORT,     //   one too short
  FAULT_K_DELAY_LONG,
  FAULT_K_DELAY_SHORT,
  FAULT_LEFT_FOLDING_LONG,
  FAULT_LEFT_FOLDING_SHORT,
  FAULT_FOLDING_LONG,      // the folding delay 2 cycles
  FAULT_FOLDING_SHORT,     //   0 cycles
  FAULT_SKEW,              // the address generator's rotation one step off
  FAULT_SELECTORS_SWAPPED, // the folding selectors take the left-folded path where the folded one is due, and back
  FAULT_ENABLE_INVERTED,   // the i-enable flag inverted
  FAULT_PHASE_ROUNDED,     // the phase rounded to nearest instead of truncated
  FAULT_WEIGHTS_TRUNCATED, // the weight generator truncates its weights instead of rounding them
  FAULT_DDA_INCREMENT,     // the DDA's step one LSB too large
  FAULT_DESKEW_LANE,       // the deskew routes each sample one rendering pipeline over
  FAULT_COMPOSITING_ROUNDING,  // the compositing rounds the other way (truncates where it should round)
  FAULT_SATURATION_OFF,    // the stage registers wrap instead of saturating
  kFaultCount,
};

struct FaultInfo {
  Fault fault;
  const char* name;         // --fault NAME
  const char* what;         // one line
  bool tlm;                 // the tlm level has the block it hits
};
const std::vector<FaultInfo>& fault_catalogue();
// The fault named `name`; false when there is none.
bool find_fault(const std::string& name, Fault* out);
const char* fault_name(Fault f);

}  // namespace ppconv::hw
