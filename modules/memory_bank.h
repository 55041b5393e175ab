// ppconv — one bank of the skewed voxel memory (section 5.1, equations 10-12): V^3/N_p words,
// one access per T_m; the data leave one cycle after the request.
#pragma once
#include <systemc>

#include <vector>

#include "golden/volume.h"
#include "modules/arch.h"
#include "modules/sc_types.h"

namespace ppconv::arch {

class MemoryBank : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_in<int64_t> req{"req"};  // the index to read, -1: none
  sc_core::sc_out<uint32_t> data{"data"};

  MemoryBank(sc_core::sc_module_name name, int bank, const Geometry& g);
  // Stores the volume once across the banks (the host's load): voxel (x, y, z) of the V^3 cube
  // goes to bank n_p at index i_p; the padding is 0.
  static void load(std::vector<MemoryBank*>& banks, const Geometry& g, const Volume& vol);
  uint64_t words_count() const { return mem_.size(); }
  uint64_t reads() const { return reads_; }

 private:
  void tick();
  int n_;
  std::vector<uint16_t> mem_;
  uint64_t reads_ = 0;
};

}  // namespace ppconv::arch
