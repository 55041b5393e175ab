// ppconv — the architecture's top (Fig. 9): address generator, N_p memory banks, N_p
// convolution pipelines on a ring, deskew and compositor, elaborated from the scene and wired
// with signals; clocked at T_m.
#pragma once
#include <systemc>

#include <memory>
#include <vector>

#include "modules/address_generator.h"
#include "modules/arch.h"
#include "modules/compositor.h"
#include "modules/convolution_pipeline.h"
#include "modules/deskew.h"
#include "modules/memory_bank.h"
#include "modules/shear_dda.h"
#include "render.h"

namespace ppconv::arch {

class Top : public sc_core::sc_module {
 public:
  Top(sc_core::sc_module_name name, const Prepared& p, TableMode table = {}, const std::string& mutation = "");

  sc_core::sc_clock clk;
  Geometry geo;
  std::unique_ptr<ShearDDA> shear;
  std::unique_ptr<AddressGenerator> address_generator;
  sc_core::sc_vector<MemoryBank> bank{"bank"};
  sc_core::sc_vector<ConvolutionPipeline> pipe{"pipe"};
  std::unique_ptr<Deskew> deskew;
  std::unique_ptr<Compositor> compositor;

  sc_core::sc_vector<sc_core::sc_signal<BankRequest>> req{"req_s"};
  sc_core::sc_vector<sc_core::sc_signal<Element>> voxel{"voxel_s"};
  sc_core::sc_vector<sc_core::sc_signal<Lateral>> lateral{"lateral_s"};
  sc_core::sc_vector<sc_core::sc_signal<Element>> sample{"sample_s"};
  sc_core::sc_vector<sc_core::sc_signal<Element>> lane{"lane_s"};

  // Cycles from the first request to the last composited sample of the frame (upper bound
  // used to run the simulation): preamble + V^3/N_p + latency.
  long frame_cycles_bound() const;
  // What was elaborated, counted from the modules: multipliers and adders (one each per stage),
  // delay-line bits, bank words.
  nlohmann::json resources() const;
  // Which pipelines each pipeline's lateral inputs are bound to (the ring test).
  std::vector<std::pair<int, int>> ring() const { return ring_; }

 private:
  std::vector<std::pair<int, int>> ring_;  // (right neighbour, left neighbour) of each pipe
};

}  // namespace ppconv::arch
