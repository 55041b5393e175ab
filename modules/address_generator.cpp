#include "modules/address_generator.h"

namespace ppconv::arch {

StreamRow::StreamRow(const Geometry& g)
    : g_(g), skew_fault_(g.mutation == "skew"), coef_{0, long(g.cycles_per_row), g.cycles_per_slice}, q_(size_t(g.V)) {
  ci_ = coef_[g.axis_obj[kI]];
  for (int s = 0; s < g.V; ++s) q_[size_t(s)] = s / g.Np;
}

void StreamRow::start(int r, int k) {
  const int rj = g_.real(r);
  const int zk = g_.mirror_k ? mod(long(g_.N[kK]) - 1 - k, g_.V) : k;
  base_ = coef_[g_.axis_obj[kJ]] * rj + coef_[g_.axis_obj[kK]] * zk;
  c_ = mod(long(rj) + zk, g_.V);
  rot_ = g_.rot(r, k);
}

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
    StreamRow a(g);
    a.start(row, k);
    r.read = true;
    r.index = a.index(m);
  }
  return r;
}

AddressGenerator::AddressGenerator(sc_core::sc_module_name name, const Geometry& g)
    : sc_module(name), geo_(g), t_(-g.preamble_cycles()), reads_(long(g.read_cycles())), addr_(g) {
  req.init(g.Np);
  for (int p = 0; p < g.Np; ++p) bank_of_pipe_.push_back(g.bank_of_pipe(p));
  SC_HAS_PROCESS(AddressGenerator);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

void AddressGenerator::tick() {
  const int Np = geo_.Np;
  if (t_ >= 0 && t_ < reads_) {
    // the stream's counters: g steps along the row, then the row, then the slice
    if (g_ == 0) addr_.start(row_, k_);
    for (int p = 0; p < Np; ++p) req[size_t(bank_of_pipe_[size_t(p)])].write(addr_.index(g_ * Np + p));
    if (++g_ == geo_.cycles_per_row) {
      g_ = 0;
      if (++row_ == geo_.V) row_ = 0, ++k_;
    }
  } else {
    for (int n = 0; n < Np; ++n) req[size_t(n)].write(-1);  // preamble and drain: no reads
  }
  frame_start.write(t_ == -geo_.preamble_cycles());
  ++t_;
}

}  // namespace ppconv::arch
