// ppconv — what the paper's tables share (levels/tables.cpp, table3.cpp, table4.cpp): the frame
// the tables simulate (the architecture alone, as the paper draws it) and a recorder that samples
// the design once a cycle.
#pragma once
#include <functional>

#include <systemc>

#include "levels/job.h"
#include "golden/kernel.h"

namespace ppconv {

// A frame for the architecture alone: a V^3 volume, parallel view along +z (i = x, j = y, k = z,
// no mirror), the given kernel and N_p, as the paper draws the stream (no border slots).
Prepared arch_scene(int V, int Np, KernelKind kind, double tm_ns = 8.0, bool with_volume = true);

// Samples every register the tables read, once a cycle on the falling edge (after the
// pipelines' rising-edge update).
class Recorder : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  std::function<void(long)> on_cycle;
  explicit Recorder(sc_core::sc_module_name n) : sc_module(n) {
    SC_HAS_PROCESS(Recorder);
    SC_METHOD(tick);
    sensitive << clk.neg();
    dont_initialize();
  }

 private:
  void tick() {
    if (on_cycle) on_cycle(cycle_);
    ++cycle_;
  }
  long cycle_ = 0;
};

}  // namespace ppconv
