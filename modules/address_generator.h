// ppconv — the address generator (Fig. 9 "Address Gen", Fig. 3, equation 8): steps i by N_p
// from (0, 0, 0), then j, then k, to (V-1, V-1, V-1); each cycle it sends every bank the
// internal index of equation 11 and the voxel's coordinates. V^3/N_p read cycles a frame,
// after a preamble (-off_vk slices and -off_v rows) without reads (the chains of the first slots start there)
// and followed by the pipeline's drain.
#pragma once
#include <systemc>

#include <vector>

#include "modules/arch.h"
#include "modules/sc_types.h"

namespace ppconv::arch {

// The coordinates and request of pipeline p (virtual) at stream cycle t (may be < 0: preamble,
// or >= V^3/N_p: drain; neither reads).
BankRequest address_of(const Geometry& g, long t, int p);

// The bank words of one row of the stream (slice k, row r): for skew index m, the internal
// index of equation 11, with the row's terms computed once and no division per read.
class StreamRow {
 public:
  explicit StreamRow(const Geometry& g);
  void start(int r, int k);
  int vi(int m) const {  // the virtual i that skew index m holds
    const int v = m - rot_;
    return v < 0 ? v + g_.V : v;
  }
  // the row's terms: index = q + base() + ci() ri, s = (ri + c()) mod V, rot()
  long base() const { return base_; }
  long ci() const { return ci_; }
  int c() const { return c_; }
  int rot() const { return rot_; }
  int64_t index(int m) const {
    int v = vi(m);
    if (skew_fault_) v = v == 0 ? g_.V - 1 : v - 1;  // the skew mutation: one rotation step off
    const int ri = g_.real(v);
    int s = ri + c_;
    if (s >= g_.V) s -= g_.V;
    return q_[size_t(s)] + base_ + ci_ * ri;
  }

 private:
  const Geometry& g_;
  bool skew_fault_;
  long coef_[3];         // index weight of object axis x, y, z: 0, V/N_p, V^2/N_p
  long ci_ = 0, base_ = 0;
  int c_ = 0, rot_ = 0;  // (rj + zk) mod V, the row's rotation
  std::vector<int> q_;   // s / N_p
};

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
  long reads_ = 0;         // V^3/N_p
  int row_ = 0, k_ = 0, g_ = 0;  // the read's row, slice and cycle in the row (t_ >= 0)
  StreamRow addr_;
  std::vector<int> bank_of_pipe_;
};

}  // namespace ppconv::arch
