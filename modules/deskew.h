// ppconv — the deskew (Fig. 9): the convolution pipelines deliver their samples skewed (pipeline
// p holds skew index m of its row); the deskew multiplexer routes each to the rendering pipeline
// of its slot, i mod N_p, so that rendering pipeline n always composites the rays of slots
// n, n + N_p, ... (one cycle).
#pragma once
#include <systemc>

#include <vector>

#include "modules/arch.h"
#include "modules/lane.h"
#include "modules/sc_types.h"

namespace ppconv::arch {

class Deskew : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_vector<sc_core::sc_in<Element>> in{"in"};  // by convolution pipeline (bank)
  // by rendering pipeline: the packed slot and sample (lane.h), plain signals
  sc_core::sc_vector<sc_core::sc_out<uint64_t>> slot{"slot"}, sample{"sample"};

  Deskew(sc_core::sc_module_name name, const Geometry& g);
  // The cycle the chains of the frame's last read arrived: the frame has drained through the
  // convolution pipelines (-1 until then).
  long frame_end() const { return frame_end_; }

 private:
  void tick();
  const Geometry& geo_;
  long cycle_ = 0, frame_end_ = -1;
  std::vector<const Element*> lanes_;  // this cycle's sample by rendering pipeline
  std::vector<int> lane_of_;           // i mod N_p
};

// An enabled sample: a slot inside the volume that a ray meets (Fig. 7's enable flag).
inline bool sample_enabled(const Geometry& g, const Element& e) {
  const int i = slot_i(g, e), j = slot_j(g, e);
  return e.ei && e.ej && e.ek && i >= 0 && i < g.N[kI] && j >= 0 && j < g.N[kJ];
}

}  // namespace ppconv::arch
