// ppconv — the format sets the Verilog core is built with (a description, no arithmetic): the
// defaults, and a narrow set that truncates, wraps and keeps fewer bits everywhere, so that the
// regression covers the other rounding and overflow modes, and a saturating set (the defaults with
// 13-bit stage registers, narrower than lagrange3's overshoot of a 0/255 checkerboard needs) so
// that the stages' saturation, and the fault that turns it off, are reached. A scene selects a
// set with the same format.* keys (README "The rtl level").
#pragma once
#include <cstring>

#include "modules/formats.h"

namespace ppconv::hw {

inline bool rtl_formats(const char* name, Formats& f) {
  f = Formats{};
  if (std::strcmp(name, "default") == 0) return true;
  if (std::strcmp(name, "narrow") == 0) {
    f.weight_frac_bits = 8;
    f.phase_bits = 6;
    f.guard_bits = 2;
    f.lut_bits = 10;
    f.color_bits = 12;
    f.alpha_bits = 12;
    f.rounding = Rounding::truncate;
    f.saturate = false;
    return true;
  }
  if (std::strcmp(name, "saturating") == 0) {
    f.stage_width = 13;
    return true;
  }
  return false;
}

// The largest streamed side a configuration's core is built for (its V_MAX): a configuration
// named for sides up to max_side serves them with the border slots (ARCHITECTURE.md §6), which
// stream M - 1 more voxels per side, padded up to a multiple of N_p; the table mode streams the
// paper's (V_MAX = max_side).
inline int rtl_core_side(int max_side, int taps, int pipelines, bool table_mode) {
  if (table_mode) return max_side;
  const int need = max_side + taps - 1;
  return (need + pipelines - 1) / pipelines * pipelines;
}

}  // namespace ppconv::hw
