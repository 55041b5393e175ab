// ppconv — the rendering pipelines (Fig. 9): one per deskew lane. Each classifies its sample
// through the transfer-function table (the LUT of the register file, indexed by the sample's top
// lut_index bits) and composites it front to back into its ray's base-plane pixel, a
// read-modify-write of the external base-plane memory: the read request in the cycle the sample
// arrives, the data two edges later, the write in that cycle.
// The compositing arithmetic is compositing.h's.
#pragma once
#include <systemc>

#include <vector>

#include "modules/compositing.h"
#include "modules/core_params.h"
#include "modules/register_file.h"
#include "modules/port_links.h"
#include "modules/sc_types.h"

namespace ppconv::hw {

class RenderingPipelines : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};
  sc_core::sc_in<bool> rst_ni{"rst_ni"};
  sc_core::sc_in<bool> frame_start_i{"frame_start_i"};
  sc_core::sc_vector<sc_core::sc_in<SampleTrace>> smp_i{"smp_i"};  // from the deskew
  sc_core::sc_in<bool> last_i{"last_i"};
  sc_core::sc_vector<sc_core::sc_out<uint32_t>> bp_rreq_o{"bp_rreq_o"};  // {valid, address}
  sc_core::sc_vector<sc_core::sc_in<Accum>> bp_rdata_i{"bp_rdata_i"};
  sc_core::sc_vector<sc_core::sc_out<BaseWrite>> bp_wreq_o{"bp_wreq_o"};
  sc_core::sc_out<bool> frame_done_o{"frame_done_o"};

  // composite: false in table mode (the partial sums are identifiers, not samples)
  RenderingPipelines(sc_core::sc_module_name name, const CoreParams& params, const RegisterFile& regs,
                     bool composite = true);
  uint64_t samples() const { return samples_; }  // composited this frame
  uint64_t range_errors() const { return range_errors_; }

  using Arith = Compositing;

 private:
  void end_of_elaboration() override;
  void tick();
  struct Stage {
    bool valid = false, last = false;
    uint32_t addr = 0;
    LutEntry lut;
  };
  const CoreParams& P_;
  const RegisterFile& regs_;
  Arith arith_;
  bool composite_ = true;
  int lut_shift_ = 0, base_w_ = 0, base_h_ = 0;
  std::vector<Stage> s1_, s2_;  // per lane: the read issued, the read in the memory
  bool last1_ = false, last2_ = false;
  uint64_t samples_ = 0, range_errors_ = 0;
  // the ports' channels (port_links.h)
  InLink<bool> rst_ = nullptr, frame_start_ = nullptr, last_ = nullptr;
  std::vector<InLink<SampleTrace>> smp_;
  std::vector<InLink<Accum>> bp_rdata_;
  std::vector<OutLink<uint32_t>> bp_rreq_;
  std::vector<OutLink<BaseWrite>> bp_wreq_;
  OutLink<bool> frame_done_ = nullptr;
};

}  // namespace ppconv::hw
