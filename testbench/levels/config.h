// ppconv — the one configuration source (PRACTICES 1): everything elaborated from a scene that
// the model levels need: V, N_p, M, the resolved formats and the delay depths of Table 3.
// The golden model, the SystemC modules and the Verilog parameters all read this struct.
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include "golden/format.h"
#include "golden/kernel.h"
#include "golden/view.h"

namespace ppconv {

struct Config {
  std::array<int, 3> dims{0, 0, 0};  // object dims of the real volume
  int V = 0;       // cube side: largest dim, padded up to a multiple of N_p
  int Np = 1;      // pipelines
  int M = 1;       // taps per axis
  Kernel kernel;
  Formats fmt;     // resolved (dda_frac_bits filled in)
  double memory_cycle_ns = 8;
  // Table 3 (units of T_m)
  int j_delay() const { return V / Np; }
  long k_delay() const { return long(V) * V / Np; }
  int left_folding_delay() const { return V / Np; }
  int folding_delay() const { return 1; }
  uint64_t frame_reads() const { return uint64_t(V) * V * V / Np; }  // cycles of V^3/N_p
};

// Elaborates the configuration. V = 0: the largest side padded up to a multiple of N_p;
// otherwise V as given (hardware.V). Throws InputError (naming `file` and the hardware.* field)
// when N_p does not divide V, V is smaller than the volume, or a value is out of range.
Config elaborate(const std::array<int, 3>& dims, int voxel_bits, const Kernel& kernel, const Formats& fmt,
                 int pipelines, double memory_cycle_ns, const std::string& file, int V = 0);

}  // namespace ppconv
