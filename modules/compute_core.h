// ppconv — the compute core: everything between the memory banks and the base-plane memory
// (the convolution pipelines on their ring, with their shear blocks, and the deskew). Its
// boundary is plain signals (SPEC section 4, level rtl), so that the synthesizable Verilog core
// can replace it in the same netlist:
//   in:  clk, frame_start (the address generator's first request), voxel[n] (bank n's data)
//   out: per rendering pipeline n, lane_slot[n] = enable << 63 | k << 32 | j << 16 | i and
//        lane_sample[n] = s << 32 | w << 16 | u (the slot, its base-plane ray and the sample;
//        lane.h packs and unpacks them)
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
  sc_core::sc_vector<sc_core::sc_out<uint64_t>> lane_slot{"lane_slot"}, lane_sample{"lane_sample"};

  ComputeCore(sc_core::sc_module_name name, const Geometry& g, const ShearDDA& shear, const Formats& fmt,
              TableMode table = {});

  sc_core::sc_vector<ConvolutionPipeline> pipe{"pipe"};
  Deskew deskew;
  sc_core::sc_vector<sc_core::sc_signal<Lateral>> lateral{"lateral_s"};
  sc_core::sc_vector<sc_core::sc_signal<Element>> sample{"sample_s"};
  // (pipeline n's lateral inputs are bound to lateral[n + 1] and lateral[n - 1]: the ring)
};

}  // namespace ppconv::arch
