// ppconv — a scene's elaboration: everything the model levels need that is not the view: the
// volume's dims and its layout in the skewed memory, N_p, M and the kernel, the resolved formats,
// T_m, whether the border slots are served, and the core's elaboration parameters (one
// derivation, modules/core_params.h). The view's frame registers come from the driver.
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include "driver/driver.h"
#include "golden/kernel.h"
#include "golden/view.h"
#include "modules/core_params.h"
#include "modules/formats.h"

namespace ppconv {

struct Config {
  std::array<int, 3> dims{0, 0, 0};  // object dims of the real volume
  int V = 0;                         // the largest side the core is built for (V_max)
  int Np = 1;                        // pipelines
  int M = 1;                         // taps per axis
  Kernel kernel;
  Formats fmt;                       // resolved (dda_frac_bits filled in)
  double memory_cycle_ns = 8;
  bool border = false;               // the border slots are served
  Layout layout;                     // the volume in the banks
  hw::CoreParams core;               // the core's elaboration parameters
  // Table 3 as the core's delay lines are built (capacities at V); a frame programs the lengths
  // its extents need (the driver's ROW_CYCLES and SLICE_CYCLES).
  long j_delay() const { return core.j_delay_capacity; }
  long k_delay() const { return core.k_delay_capacity; }
  long left_folding_delay() const { return core.left_folding_capacity; }
  int folding_delay() const { return core.folding_delay; }
  // The voxels a frame streams for this view (a part that starts past the eye: its slices from
  // first_streamed_slice on), and the read cycles: that over N_p.
  uint64_t frame_voxels(const Factorization& fz) const {
    return uint64_t(layout.ext[size_t(fz.axis_i)]) * uint64_t(layout.ext[size_t(fz.axis_j)]) *
           uint64_t(fz.Nk - first_streamed_slice(fz, kernel));
  }
  uint64_t frame_reads(const Factorization& fz) const { return frame_voxels(fz) / uint64_t(Np); }
};

// Elaborates the configuration. V = 0: the largest stored side (each side padded up to a multiple
// of N_p); otherwise V as given (hardware.V, at least that). base_max: the largest base-plane side
// the core serves; sigma_max: the largest sigma(k) of the view's parts (the DDA's words hold it).
// Throws InputError (naming `file` and the field) for what cannot be built.
Config elaborate(const std::array<int, 3>& dims, int voxel_bits, const Kernel& kernel, const Formats& fmt,
                 int pipelines, double memory_cycle_ns, const std::string& file, int V = 0, int base_max = 0,
                 bool border = false, double sigma_max = 1);

}  // namespace ppconv
