// ppconv — the core's ports (ARCHITECTURE.md "Ports"), one base for the two cores behind them:
// hw::Core, the SystemC model at cycle level, and hw::RtlCore, the verilated Verilog core
// (modules/rtl). The system and the testbench bind and watch these ports only, so the rtl level
// swaps one core for the other in the same netlist (Accellera's fir / fir_rtl pattern).
#pragma once
#include <systemc>

#include <cstdint>

#include "modules/core_params.h"
#include "modules/sc_types.h"

namespace ppconv::hw {

class CorePorts : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};
  sc_core::sc_in<bool> rst_ni{"rst_ni"};          // synchronous, active low
  sc_core::sc_in<bool> reg_we_i{"reg_we_i"};      // the register port: one write a cycle
  sc_core::sc_in<uint32_t> reg_addr_i{"reg_addr_i"};
  sc_core::sc_in<uint64_t> reg_wdata_i{"reg_wdata_i"};
  sc_core::sc_in<bool> frame_start_i{"frame_start_i"};  // one cycle: run a frame from the registers
  sc_core::sc_out<bool> frame_done_o{"frame_done_o"};   // one cycle: the frame's last sample is written
  sc_core::sc_vector<sc_core::sc_out<uint32_t>> bank_req_o{"bank_req_o"};  // per bank: {valid, word}
  sc_core::sc_vector<sc_core::sc_in<uint32_t>> bank_rdata_i{"bank_rdata_i"};  // the word asked the cycle before
  sc_core::sc_vector<sc_core::sc_out<uint32_t>> bp_rreq_o{"bp_rreq_o"};   // per rendering pipeline: {valid, address}
  sc_core::sc_vector<sc_core::sc_in<Accum>> bp_rdata_i{"bp_rdata_i"};     // the accumulator asked the cycle before
  sc_core::sc_vector<sc_core::sc_out<BaseWrite>> bp_wreq_o{"bp_wreq_o"};  // {we, address, accumulator}
  sc_core::sc_vector<sc_core::sc_out<SampleTrace>> smp_o{"smp_o"};        // the sample trace (observation)

  CorePorts(sc_core::sc_module_name name, const CoreParams& params) : sc_module(name), params_(params) {
    const size_t Np = size_t(params.Np);
    bank_req_o.init(Np);
    bank_rdata_i.init(Np);
    bp_rreq_o.init(Np);
    bp_rdata_i.init(Np);
    bp_wreq_o.init(Np);
    smp_o.init(Np);
  }
  const CoreParams& params() const { return params_; }
  virtual const char* level() const = 0;             // "cycle" or "rtl"
  virtual uint64_t samples() const = 0;              // composited this frame (base-plane writes)
  virtual uint64_t bad_register_writes() const = 0;  // writes outside the register map

 protected:
  CoreParams params_;
};

}  // namespace ppconv::hw
