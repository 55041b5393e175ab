#include "modules/memory_bank.h"

namespace ppconv::arch {

MemoryBank::MemoryBank(sc_core::sc_module_name name, int bank, const Geometry& g)
    : sc_module(name), n_(bank), mem_(size_t(g.read_cycles()), 0) {
  SC_HAS_PROCESS(MemoryBank);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

void MemoryBank::load(std::vector<MemoryBank*>& banks, const Geometry& g, const Volume& vol) {
  for (auto* b : banks) std::fill(b->mem_.begin(), b->mem_.end(), 0);
  int xyz[3];
  for (int z = 0; z < vol.dims[2]; ++z)
    for (int y = 0; y < vol.dims[1]; ++y)
      for (int x = 0; x < vol.dims[0]; ++x) {
        xyz[0] = x;
        xyz[1] = y;
        xyz[2] = z;
        banks[size_t(g.bank_of(xyz))]->mem_[size_t(g.index_of(xyz))] = vol.at(x, y, z);
      }
}

void MemoryBank::tick() {
  const int64_t index = req.read();
  if (index >= 0) {
    data.write(mem_[size_t(index)]);
    ++reads_;
  } else {
    data.write(0);
  }
}

}  // namespace ppconv::arch
