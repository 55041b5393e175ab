// ppconv — the compute core: everything between the memory banks and the base-plane memory
// (the convolution pipelines on their ring, with their shear blocks, and the deskew). Its
// boundary is plain signals (SPEC section 4, level rtl), so that the synthesizable Verilog core
// can replace it in the same netlist:
//   in:  clk, frame_start (the address generator's first request), voxel[n] (bank n's data)
//   out: lane_en[n], lane_i[n], lane_j[n], lane_k[n] (the slot), lane_u[n], lane_w[n] (its
//        base-plane ray), lane_s[n] (the sample), per rendering pipeline n
// Inside, elements carry their positions (arch.h Element) over the lateral links.
#pragma once
#include <systemc>

#include "modules/arch.h"
#include "modules/convolution_pipeline.h"
#include "modules/deskew.h"
#include "modules/sc_types.h"
#include "modules/shear_dda.h"

namespace ppconv::arch {

class ComputeCore : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_in<bool> frame_start{"frame_start"};
  sc_core::sc_vector<sc_core::sc_in<uint32_t>> voxel{"voxel"};
  sc_core::sc_vector<sc_core::sc_out<bool>> lane_en{"lane_en"};
  sc_core::sc_vector<sc_core::sc_out<int32_t>> lane_i{"lane_i"}, lane_j{"lane_j"}, lane_k{"lane_k"};
  sc_core::sc_vector<sc_core::sc_out<int32_t>> lane_u{"lane_u"}, lane_w{"lane_w"};
  sc_core::sc_vector<sc_core::sc_out<uint32_t>> lane_s{"lane_s"};

  ComputeCore(sc_core::sc_module_name name, const Geometry& g, const ShearDDA& shear, const Formats& fmt,
              TableMode table = {});

  sc_core::sc_vector<ConvolutionPipeline> pipe{"pipe"};
  Deskew deskew;
  sc_core::sc_vector<sc_core::sc_signal<Lateral>> lateral{"lateral_s"};
  sc_core::sc_vector<sc_core::sc_signal<Element>> sample{"sample_s"};
  // (pipeline n's lateral inputs are bound to lateral[n + 1] and lateral[n - 1]: the ring)
};

}  // namespace ppconv::arch
