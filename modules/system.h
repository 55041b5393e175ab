// ppconv — the architecture's system (Fig. 9): ppconv_core between N_p voxel banks and the
// base-plane memory, wired with signals. The testbench owns the clock and drives the rest through
// the signals below: reset, the register port, frame_start; it watches frame_done and the sample
// trace (Accellera's fir / fir_rtl pattern: the rtl level swaps the core for the verilated one
// behind the same signals).
#pragma once
#include <systemc>

#include <functional>
#include <memory>

#include "modules/baseplane_memory.h"
#include "modules/core.h"
#include "modules/memory_bank.h"

namespace ppconv::hw {

class System : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};

  // Makes the core the system is built around; none: the SystemC core at cycle level (hw::Core).
  using CoreFactory = std::function<CorePorts*(const char* name, const CoreParams& params)>;

  // bank_words: each bank's words (the volume's storage X_p Y_p Z_p / N_p); base_words: the
  // base plane's pixels.
  System(sc_core::sc_module_name name, const CoreParams& params, size_t bank_words, size_t base_words,
         const CoreOptions& opt = {}, const CoreFactory& make_core = {});

 private:
  std::unique_ptr<CorePorts> core_owner_;

 public:
  CorePorts& core;  // seen through its ports only
  // The SystemC core's blocks (the tables and the waves read its registers); throws
  // std::logic_error when the system holds another core.
  Core& cycle_core() const;
  sc_core::sc_vector<MemoryBank> bank{"bank"};
  BaseplaneMemory baseplane;

  // what the testbench drives and watches
  Signal<bool> rst_n{"rst_n_s"}, reg_we{"reg_we_s"}, frame_start{"frame_start_s"}, frame_done{"frame_done_s"};
  Signal<uint32_t> reg_addr{"reg_addr_s"};
  Signal<uint64_t> reg_wdata{"reg_wdata_s"};
  sc_core::sc_vector<Signal<SampleTrace>> smp{"smp_s"};
  // between the core and the memories
  sc_core::sc_vector<Signal<uint32_t>> bank_req{"bank_req_s"}, bank_rdata{"bank_rdata_s"},
      bp_rreq{"bp_rreq_s"};
  sc_core::sc_vector<Signal<Accum>> bp_rdata{"bp_rdata_s"};
  sc_core::sc_vector<Signal<BaseWrite>> bp_wreq{"bp_wreq_s"};
};

}  // namespace ppconv::hw
