#include "modules/core_params.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ppconv::hw {
namespace {

int clog2(long x) {
  int b = 0;
  while ((1L << b) < x) ++b;
  return b;
}

void check(bool ok, const char* field, const std::string& what) {
  if (!ok) throw ParamError(field, what);
}

}  // namespace

CoreParams derive_core_params(const CoreRequest& r) {
  CoreParams p;
  const Formats& f = r.formats;
  check(r.pipelines >= 1 && r.pipelines <= 64 && (r.pipelines & (r.pipelines - 1)) == 0, "hardware.pipelines",
        "N_p = " + std::to_string(r.pipelines) +
            " is not a power of two from 1 to 64 (the address generator and the deskew divide by N_p with shifts)");
  check(r.taps >= 1 && r.taps <= 9, "kernel.name", "M = " + std::to_string(r.taps) + " is outside the core's 1 .. 9 taps");
  check(r.max_side >= 1 && r.max_side <= 1024, "hardware.V",
        "the largest side " + std::to_string(r.max_side) + " is outside 1 .. 1024");
  check(r.max_side % r.pipelines == 0, "hardware.pipelines",
        "N_p = " + std::to_string(r.pipelines) + " does not divide the largest streamed side " + std::to_string(r.max_side));
  check(r.max_base >= 1 && r.max_base <= 4096, "view.distance",
        "the base plane's side " + std::to_string(r.max_base) + " is outside 1 .. 4096");
  check(f.voxel_bits == 8 || f.voxel_bits == 16, "volume.type", "voxels are 8 or 16 bits");
  p.Np = r.pipelines;
  p.log2_Np = clog2(r.pipelines);
  p.M = r.taps;
  p.V_max = r.max_side;
  p.base_max = r.max_base;
  p.fmt = f;
  p.fmt.dda_frac_bits = f.dda_bits(r.max_side, r.taps);
  p.weight_table = r.weight_table;
  p.below = (p.M - 1) / 2;
  p.above = p.M - 1 - p.below;

  const Formats& g = p.fmt;
  p.voxel_bits = g.voxel_bits;
  p.weight_bits = g.weight_frac_bits + 2;
  p.stage_bits = g.stage_bits();
  p.dda_frac_bits = g.dda_frac_bits;
  check(p.dda_frac_bits <= 30, "format.dda_frac_bits",
        "F = " + std::to_string(p.dda_frac_bits) + " exceeds 30 (V or M too large)");
  // the phase multiplies a remainder (< 2^F) by sigma (< (M + 1) 2^F): 2F + log2(M + 1) bits
  // (or by a larger sigma, r.max_sigma, under a perspective eye close to a slice's plane)
  const double sig = std::min(std::max(1.0, r.max_sigma), 1e12);  // (clamped: the check below refuses it)
  const long sigma_top = std::max<long>(p.M + 1, long(std::ceil(sig)) + 1);
  check(2 * p.dda_frac_bits + clog2(p.M + 1) <= 62, "format.dda_frac_bits",
        "F = " + std::to_string(p.dda_frac_bits) + " is too wide for M = " + std::to_string(p.M) + " taps");
  check(2 * p.dda_frac_bits + clog2(sigma_top) <= 62, "view.distance",
        "the eye is so close to a slice's plane that sigma reaches " + std::to_string(r.max_sigma) +
            ", past the DDA's range at F = " + std::to_string(p.dda_frac_bits) + ": move the eye");
  // the DDA's words hold a base-plane position, a slot's step or sigma 2^F
  p.dda_bits = p.dda_frac_bits + clog2(std::max<long>(long(p.base_max) + p.V_max + p.M + 2, sigma_top)) + 2;
  p.slot_bits = clog2(p.V_max + p.M) + 2;
  p.ray_bits = clog2(p.base_max + 1);
  p.lut_entries = 1 << g.lut_index();
  p.acc_alpha_bits = g.alpha_bits + 1;
  p.acc_color_bits = g.color_bits + 1;
  p.bank_words = long(p.V_max) * p.V_max * p.V_max / p.Np;
  p.bank_addr_bits = clog2(p.bank_words);
  p.bp_addr_bits = clog2(long(p.base_max) * p.base_max);

  p.folds = p.M > 1 ? (p.M - 1 + p.Np - 1) / p.Np : 0;
  p.j_delay_capacity = p.V_max / p.Np;
  p.k_delay_capacity = long(p.V_max) * p.V_max / p.Np;
  p.left_folding_capacity = p.V_max / p.Np;
  p.folding_delay = 1;
  p.slice_table_depth = p.V_max;
  p.weight_table_words = p.weight_table ? long(p.V_max) * (1L << g.phase_bits) * p.weight_words_per_phase() : 0;
  return p;
}

std::string verilog_parameters(const CoreParams& p, bool table_mode) {
  std::ostringstream os;
  const Formats& f = p.fmt;
  os << "-GN_P=" << p.Np << " -GLOG2_N_P=" << p.log2_Np << " -GM=" << p.M << " -GV_MAX=" << p.V_max
     << " -GBASE_MAX=" << p.base_max << " -GVOXEL_W=" << p.voxel_bits << " -GWEIGHT_W=" << p.weight_bits
     << " -GWEIGHT_FRAC=" << f.weight_frac_bits << " -GPHASE_W=" << f.phase_bits << " -GGUARD_W=" << f.guard_bits
     << " -GSTAGE_W=" << p.stage_bits << " -GDDA_FRAC=" << p.dda_frac_bits << " -GDDA_W=" << p.dda_bits
     << " -GSLOT_W=" << p.slot_bits << " -GRAY_W=" << p.ray_bits << " -GLUT_INDEX_W=" << f.lut_index()
     << " -GLUT_W=" << f.lut_bits << " -GACC_A_W=" << p.acc_alpha_bits << " -GACC_C_W=" << p.acc_color_bits
     << " -GBANK_ADDR_W=" << p.bank_addr_bits << " -GBP_ADDR_W=" << p.bp_addr_bits << " -GFOLDS=" << p.folds
     << " -GJ_DELAY_CAP=" << p.j_delay_capacity << " -GK_DELAY_CAP=" << p.k_delay_capacity
     << " -GLEFT_FOLDING_CAP=" << p.left_folding_capacity << " -GROUND_NEAREST=" << (f.rounding == Rounding::nearest)
     << " -GSATURATE=" << (f.saturate ? 1 : 0) << " -GWEIGHT_TABLE=" << (p.weight_table ? 1 : 0) << " -GTABLE_MODE=" << (table_mode ? 1 : 0);
  return os.str();
}

}  // namespace ppconv::hw
