// ppconv — the compositor (Fig. 9 "rendering pipelines" and the base-plane buffer): N_p
// rendering pipelines, one per deskew lane, classify each enabled sample through the LUT and
// composite it front to back into its ray's base-plane pixel (format.h steps 5 and 6).
#pragma once
#include <systemc>

#include <functional>

#include "golden/composite.h"
#include "modules/arch.h"
#include "modules/lane.h"
#include "modules/sc_types.h"

namespace ppconv::arch {

class Compositor : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_vector<sc_core::sc_in<uint64_t>> lane_slot{"lane_slot"}, lane_sample{"lane_sample"};

  Compositor(sc_core::sc_module_name name, const Geometry& g, const Formats& fmt, const TransferFunction& tf,
             int base_w, int base_h, bool enabled = true);
  const FixedCompositor& baseplane() const { return buf_; }
  uint64_t samples() const { return samples_; }
  long last_cycle() const { return last_; }

 private:
  void tick();
  const Geometry& geo_;
  FixedCompositor buf_;
  bool enabled_ = true;  // off in table mode, where the partial sums are identifiers
  int vmax_ = 255;
  uint64_t samples_ = 0;
  long cycle_ = 0, last_ = -1;
};

}  // namespace ppconv::arch
