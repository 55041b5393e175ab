// ppconv — ppconv_core: everything between the voxel banks and the base-plane memory (Fig. 9):
// the register file, the address generator, the N_p convolution pipelines on their ring (each
// with its shear DDA, its i, j and k groups, delay lines and folding selectors), the deskew and
// the N_p rendering pipelines. The banks and the base-plane memory stay outside, as external
// SDRAM would. Its ports are those of the Verilog core, signal for signal (ARCHITECTURE.md
// "Ports"): a per-lane SystemC port n is the Verilog packed port's lane n.
#pragma once
#include <systemc>

#include "modules/address_generator.h"
#include "modules/convolution_pipeline.h"
#include "modules/core_params.h"
#include "modules/deskew.h"
#include "modules/register_file.h"
#include "modules/rendering_pipeline.h"
#include "modules/sc_types.h"
#include "modules/weight_generator.h"

namespace ppconv::hw {

struct CoreOptions {
  TableMode table;        // Tables 1 and 2: identifier weights, no rounding
  bool side_band = true;  // fill the observation side band (tags, sheared positions)
};

class Core : public sc_core::sc_module {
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

  Core(sc_core::sc_module_name name, const CoreParams& params, const CoreOptions& opt = {});

  const CoreParams& params() const { return params_; }
  const RegisterFile& registers() const { return regs_; }
  uint64_t register_writes() const { return regs_.writes(); }
  uint64_t bad_register_writes() const { return bad_writes_; }

  CoreParams params_;
  RegisterFile regs_;
  WeightGenerator weights_;
  AddressGenerator address_generator;
  sc_core::sc_vector<ConvolutionPipeline> pipe{"pipe"};
  Deskew deskew;
  RenderingPipelines rendering;
  // inside: the ring, the pipelines' samples, the deskew's frame end
  sc_core::sc_vector<Signal<Lateral>> lateral{"lateral_s"};
  sc_core::sc_vector<Signal<Element>> sample{"sample_s"};
  Signal<bool> last{"last_s"};
  // (pipeline n's lateral inputs are bound to lateral[n + 1] and lateral[n - 1]: the ring)

 private:
  void register_port();
  uint64_t bad_writes_ = 0;
};

}  // namespace ppconv::hw
