// ppconv — the core's frame timing as named sums (the latency of each block, once), from the
// frame registers: the tlm level annotates it, the cycle level measures it (and the tests compare
// the two). From the edge frame_start_i is raised to the edge frame_done_o is:
//
//   stream = kFrameStart + PREAMBLE + reads + kBankAccess + the three groups' latencies
//            + kDeskew + kRendering
//
// with a group's latency A (its folding delays) + (M - 1)(1 + period) + 1 (its output register),
// period 0 for i, ROW_CYCLES for j (the j-delay), SLICE_CYCLES for k (the k-delay). A frame's
// cycles are its register writes, one cycle to raise frame_start_i, and the stream.
#pragma once
#include "modules/core_params.h"
#include "modules/register_file.h"
#include "modules/stage_arith.h"

namespace ppconv::hw {

constexpr long kFrameStart = 1;  // the core samples frame_start_i at the edge after the host raised it
constexpr long kBankAccess = 1;  // a bank's word leaves one edge after its request
constexpr long kDeskew = 1;      // the deskew's register
constexpr long kRendering = 2;   // a rendering pipeline's base-plane read (its write leaves with frame_done_o)

inline long group_latency(const CoreParams& p, const RegisterFile& regs, Axis axis) {
  const long period = axis == kI ? 0 : regs.get(axis == kJ ? ROW_CYCLES : SLICE_CYCLES);
  return long(p.folds) + long(p.M - 1) * (1 + period) + 1;
}

inline long stream_reads(const RegisterFile& regs) { return long(regs.get(EXT_K)) * long(regs.get(SLICE_CYCLES)); }

inline long stream_drain(const CoreParams& p, const RegisterFile& regs) {
  return kBankAccess + group_latency(p, regs, kI) + group_latency(p, regs, kJ) + group_latency(p, regs, kK) + kDeskew +
         kRendering;
}

inline long stream_cycles(const CoreParams& p, const RegisterFile& regs) {
  return kFrameStart + long(regs.get(PREAMBLE)) + stream_reads(regs) + stream_drain(p, regs);
}

}  // namespace ppconv::hw
