#include "modules/memory_bank.h"

#include "modules/sc_types.h"

namespace ppconv::hw {

MemoryBank::MemoryBank(sc_core::sc_module_name name, size_t words) : sc_module(name), mem_(words, 0) {
  SC_HAS_PROCESS(MemoryBank);
  SC_METHOD(tick);
  sensitive << clk_i.pos();
  dont_initialize();
}

void MemoryBank::end_of_elaboration() {
  req_ = link(req_i);
  rdata_ = link(rdata_o);
}

void MemoryBank::tick() {
  const uint32_t r = req_->read();
  last_ = -1;
  if (!(r & kReqValid)) {
    rdata_->write(0);
    return;
  }
  const uint32_t i = r & ~kReqValid;
  if (i >= mem_.size()) {
    ++bad_;
    SC_REPORT_ERROR("ppconv/memory_bank", "a read past the bank's words");
    rdata_->write(0);
    return;
  }
  rdata_->write(mem_[i]);
  last_ = i;
  ++reads_;
}

}  // namespace ppconv::hw
