// ppconv — opt-in, scoped and windowed waves of the cycle level: a monitor of the testbench that
// samples the architecture's registers and the core's ports once a cycle and writes the changes to
// an FST (or VCD) dump, with paths derived from the SystemC object names and the registers named
// as in the paper's figures and tables, with the _q suffix of a register (the Verilog core's
// convention; the selectors are combinational and have none):
//   top.core.{clk_i, frame_start_i, frame_done_o}, top.core.bank_req_o[n], top.core.bank_rdata_i[n],
//   top.core.smp_o[n].{valid, s}, top.core.bp_wreq_o[n].{we, addr}
//   top.core.address_generator.{cycle_q, slice_q, row_q, g_q}
//   top.core.pipe[n].{i_group, j_group, k_group}.{W0_D_q, W0_A_q, W0_B_q, W<s>_c_q, W<s>_a_q, W<s>_b_q, W<s>_sel}
//     W0_D: the stage-0 operand (the element after the folding delay); W<s>_c: stage s's
//     partial sum; W0_A / W0_B: resampling position (the slot the chain serves) and sheared
//     position (where its own element lies) entering stage 0; W<s>_a / W<s>_b: the same for the
//     operand of stage s + 1 (the tap that came over the ring); W<s>_sel: its folding selector
//     (0 direct through the folding delay, 1 folded, 2 left-folded)
// A dump's size follows the window and the scope, not the frame.
#pragma once
#include <systemc>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "levels/sideband.h"
#include "modules/system.h"
#include "support/wave_writer.h"

namespace ppconv {

struct WaveOptions {
  std::string path;                 // .fst or .vcd; empty: no waves
  std::vector<std::string> scopes;  // name prefixes; empty: everything
  uint64_t first = 0, last = UINT64_MAX;
};

class WaveProbe : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  WaveProbe(sc_core::sc_module_name name, hw::System& sys, const WaveOptions& opt, double cycle_ns);
  // Closes the dump and writes the GTKWave save file beside it (groups per pipeline and
  // stage); returns the .gtkw path.
  std::string finish();
  // An InputError (exit 2) for a --waves-scope prefix that matches none of this core's signals;
  // the dump is discarded first (no file is left).
  void check_scopes();
  uint64_t signals() const { return w_->signals(); }
  SideBandDecoder sideband;  // the running frame's (set by the runner at frame start)
  // Added to the probe's cycle count (its edges from 0) before the window test and the time
  // stamp: a run of a window of slices dumps at a full run's cycle numbers. Set before the run.
  uint64_t cycle_offset = 0;

 private:
  void tick();
  struct GroupHandles {
    int D, A0, B0;
    std::vector<int> c, a, b, sel;
  };
  hw::System& sys_;
  uint64_t first_ = 0;
  std::unique_ptr<WaveWriter> w_;
  int cycle_sig_, clk_, start_, done_, ag_cycle_, ag_slice_, ag_row_, ag_g_;
  std::vector<int> bank_req_, bank_data_, smp_valid_, smp_s_, bp_we_, bp_addr_;
  std::vector<std::array<GroupHandles, 3>> groups_;
  std::vector<WaveGroup> gtkw_groups_;
  uint64_t cycle_ = 0;
};

}  // namespace ppconv
