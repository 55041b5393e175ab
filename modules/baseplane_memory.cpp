#include "modules/baseplane_memory.h"

#include <algorithm>

namespace ppconv::hw {

BaseplaneMemory::BaseplaneMemory(sc_core::sc_module_name name, int ports, size_t words)
    : sc_module(name), mem_(words) {
  rreq_i.init(size_t(ports));
  rdata_o.init(size_t(ports));
  wreq_i.init(size_t(ports));
  SC_HAS_PROCESS(BaseplaneMemory);
  SC_METHOD(tick);
  sensitive << clk_i.pos();
  dont_initialize();
}

void BaseplaneMemory::clear(int w, int h) {
  w_ = w;
  h_ = h;
  std::fill(mem_.begin(), mem_.begin() + std::min(mem_.size(), size_t(w) * size_t(h)), Accum{});
}

void BaseplaneMemory::load(int w, int h, const std::vector<Accum>& words) {
  const size_t n = size_t(w) * size_t(h);
  if (words.size() != n || n > mem_.size()) {
    SC_REPORT_ERROR("ppconv/baseplane_memory", "a load of the wrong size");
    return;
  }
  w_ = w;
  h_ = h;
  std::copy(words.begin(), words.end(), mem_.begin());
}

void BaseplaneMemory::end_of_elaboration() {
  rreq_ = links(rreq_i);
  rdata_ = links(rdata_o);
  wreq_ = links(wreq_i);
}

void BaseplaneMemory::tick() {
  const size_t n = size_t(w_) * size_t(h_);
  for (const auto* p : wreq_) {
    const BaseWrite& w = p->read();
    if (!w.we) continue;
    if (w.addr >= n) {
      SC_REPORT_ERROR("ppconv/baseplane_memory", "a write past the base plane");
      continue;
    }
    mem_[w.addr] = w.data;
    ++writes_;
  }
  for (size_t i = 0; i < rreq_.size(); ++i) {
    const uint32_t r = rreq_[i]->read();
    Accum a;
    if (r & kReqValid) {
      const uint32_t addr = r & ~kReqValid;
      if (addr < n) a = mem_[addr];
      else SC_REPORT_ERROR("ppconv/baseplane_memory", "a read past the base plane");
    }
    rdata_[i]->write(a);
  }
}

}  // namespace ppconv::hw
