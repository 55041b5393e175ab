// ppconv — the address generator (Fig. 9 "Address Gen", Fig. 3, equation 8): steps i by N_p
// from (0, 0, 0), then j, then k, to (V-1, V-1, V-1); each cycle it sends every bank the
// internal index of equation 11 and the voxel's coordinates. V^3/N_p read cycles a frame,
// after a preamble (-off_vk slices and -off_v rows) without reads (the chains of the first slots start there)
// and followed by the pipeline's drain.
#pragma once
#include <systemc>

#include "modules/arch.h"
#include "modules/sc_types.h"

namespace ppconv::arch {

// The coordinates and request of pipeline p (virtual) at stream cycle t (may be < 0: preamble,
// or >= V^3/N_p: drain; neither reads).
BankRequest address_of(const Geometry& g, long t, int p);

class AddressGenerator : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_vector<sc_core::sc_out<int64_t>> req{"req"};  // by physical bank: index, -1 = no read
  sc_core::sc_out<bool> frame_start{"frame_start"};              // with the frame's first request

  AddressGenerator(sc_core::sc_module_name name, const Geometry& g);
  long cycle() const { return t_; }

 private:
  void tick();
  const Geometry& geo_;
  long t_ = 0;  // stream cycle of the next request (starts at -preamble)
};

}  // namespace ppconv::arch
