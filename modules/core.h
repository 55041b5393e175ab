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
#include "modules/core_ports.h"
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

class Core : public CorePorts {
 public:
  Core(sc_core::sc_module_name name, const CoreParams& params, const CoreOptions& opt = {});

  const char* level() const override { return "cycle"; }
  uint64_t samples() const override { return rendering.samples(); }
  uint64_t bad_register_writes() const override { return bad_writes_; }
  const RegisterFile& registers() const { return regs_; }
  uint64_t register_writes() const { return regs_.writes(); }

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
