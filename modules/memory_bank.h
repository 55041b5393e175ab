// ppconv — one bank of the skewed voxel memory (section 5.1, equations 10-12), outside the core
// as external SDRAM: a word per request, one access per T_m; the data leave one cycle after the
// request. The host fills it through its backdoor (the testbench's driver knows the layout).
#pragma once
#include <systemc>

#include <vector>

#include "modules/port_links.h"

namespace ppconv::hw {

class MemoryBank : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};
  sc_core::sc_in<uint32_t> req_i{"req_i"};  // {valid, word} (sc_types.h bank_req)
  sc_core::sc_out<uint32_t> rdata_o{"rdata_o"};

  MemoryBank(sc_core::sc_module_name name, size_t words);
  size_t size() const { return mem_.size(); }
  uint16_t& word(size_t i) { return mem_[i]; }  // the host's backdoor
  uint16_t word(size_t i) const { return mem_[i]; }
  uint64_t reads() const { return reads_; }
  uint64_t out_of_range() const { return bad_; }
  int64_t last_index() const { return last_; }  // the word read at the last edge (-1: none)

 private:
  void end_of_elaboration() override;
  void tick();
  std::vector<uint16_t> mem_;
  uint64_t reads_ = 0, bad_ = 0;
  int64_t last_ = -1;
  // the ports' channels (port_links.h)
  InLink<uint32_t> req_ = nullptr;
  OutLink<uint32_t> rdata_ = nullptr;
};

}  // namespace ppconv::hw
