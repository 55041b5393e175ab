// ppconv — the architecture's top (Fig. 9): address generator, N_p memory banks, the compute
// core (N_p convolution pipelines on a ring and the deskew) and the compositor with the base-plane
// buffer, elaborated from the scene and wired with signals; clocked at T_m. The core's boundary
// is plain signals (compute_core.h).
#pragma once
#include <systemc>

#include <memory>
#include <vector>

#include "modules/address_generator.h"
#include "modules/arch.h"
#include "modules/compositor.h"
#include "modules/compute_core.h"
#include "modules/memory_bank.h"
#include "modules/shear_dda.h"
#include <nlohmann/json.hpp>

#include "levels/job.h"

namespace ppconv::arch {

class Top : public sc_core::sc_module {
 public:
  Top(sc_core::sc_module_name name, const Prepared& p, TableMode table = {}, const std::string& mutation = "");

  sc_core::sc_clock clk;
  Geometry geo;
  std::unique_ptr<ShearDDA> shear;
  std::unique_ptr<AddressGenerator> address_generator;
  sc_core::sc_vector<MemoryBank> bank{"bank"};
  std::unique_ptr<ComputeCore> core;
  std::unique_ptr<Compositor> compositor;
  sc_core::sc_vector<ConvolutionPipeline>& pipe;  // core->pipe
  Deskew& deskew;                                 // core->deskew

  // Signals outside the core, and the core's plain boundary.
  sc_core::sc_vector<sc_core::sc_signal<int64_t>> req{"req_s"};
  sc_core::sc_signal<bool> frame_start{"frame_start_s"};
  sc_core::sc_vector<sc_core::sc_signal<uint32_t>> voxel{"voxel_s"};
  sc_core::sc_vector<sc_core::sc_signal<uint64_t>> lane_slot{"lane_slot_s"}, lane_sample{"lane_sample_s"};

  // Cycles from the first request to the frame's end (upper bound used to run the simulation):
  // preamble + V^3/N_p + latency.
  long frame_cycles_bound() const;
  // What was elaborated, counted from the modules: multipliers and adders (one each per stage),
  // delay-line bits, bank words.
  nlohmann::json resources() const;
};

}  // namespace ppconv::arch
