#include "modules/address_generator.h"

namespace ppconv::arch {

BankRequest address_of(const Geometry& g, long t, int p) {
  BankRequest r;
  const long per_slice = g.cycles_per_slice;
  const int k = floordiv(t, per_slice);
  const long in_slice = t - long(k) * per_slice;
  const int row = int(in_slice / g.cycles_per_row);
  const int cyc = int(in_slice % g.cycles_per_row);
  const int m = cyc * g.Np + p;
  const int vi = mod(long(m) - g.rot(row, k), g.V);
  Element& e = r.coords;
  e.m = int16_t(m);
  e.vi = int16_t(vi);
  e.vr = int16_t(row);
  e.vk = int16_t(k);
  e.live = true;
  e.valid = t >= 0 && uint64_t(t) < g.read_cycles();
  if (e.valid) {
    e.id = int32_t(t * g.Np + p);
    e.last = uint64_t(t) + 1 == g.read_cycles();
    int xyz[3];
    // (the skew mutation reads the voxel one rotation step off: the wrong bank contents)
    const int vread = g.mutation == "skew" ? mod(long(m) - g.rot(row, k) - 1, g.V) : vi;
    g.storage(g.real(vread), g.real(row), k, xyz);
    r.read = true;
    r.index = g.index_of(xyz);
  }
  return r;
}

AddressGenerator::AddressGenerator(sc_core::sc_module_name name, const Geometry& g)
    : sc_module(name), geo_(g), t_(-g.preamble_cycles()) {
  req.init(g.Np);
  SC_HAS_PROCESS(AddressGenerator);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

void AddressGenerator::tick() {
  for (int p = 0; p < geo_.Np; ++p) {
    const BankRequest r = address_of(geo_, t_, p);
    req[size_t(geo_.bank_of_pipe(p))].write(r.read ? r.index : -1);
  }
  frame_start.write(t_ == -geo_.preamble_cycles());
  ++t_;
}

}  // namespace ppconv::arch
