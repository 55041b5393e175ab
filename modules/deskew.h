// ppconv — the deskew (Fig. 9): the convolution pipelines deliver their samples skewed (pipeline
// p holds skew index m of its row); the deskew multiplexer routes each enabled sample to the
// rendering pipeline of its slot, i mod N_p (the low bits of the slot's i), so that rendering
// pipeline n always composites the rays of slots n, n + N_p, ... (one cycle). A sample is enabled
// when its slot is enabled along i and j (Fig. 7) and its k-slot lies in the volume.
#pragma once
#include <systemc>

#include <vector>

#include "modules/core_params.h"
#include "modules/register_file.h"
#include "modules/port_links.h"
#include "modules/sc_types.h"

namespace ppconv::hw {

class Deskew : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};
  sc_core::sc_in<bool> frame_start_i{"frame_start_i"};
  sc_core::sc_vector<sc_core::sc_in<Element>> sample_i{"sample_i"};     // by convolution pipeline (bank)
  sc_core::sc_vector<sc_core::sc_out<SampleTrace>> smp_o{"smp_o"};      // by rendering pipeline
  sc_core::sc_out<bool> last_o{"last_o"};  // the chains of the frame's last read pass (one cycle)

  Deskew(sc_core::sc_module_name name, const CoreParams& params, const RegisterFile& regs);

 private:
  void end_of_elaboration() override;
  void tick();
  const CoreParams& P_;
  const RegisterFile& regs_;
  int shift_ = 0;  // the deskew-lane+1 fault
  bool seen_last_ = false;
  std::vector<const Element*> lanes_;  // this cycle's sample by rendering pipeline
  // the ports' channels (port_links.h)
  InLink<bool> frame_start_ = nullptr;
  std::vector<InLink<Element>> sample_;
  std::vector<OutLink<SampleTrace>> smp_;
  OutLink<bool> last_ = nullptr;
};

}  // namespace ppconv::hw
