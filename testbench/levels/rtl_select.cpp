#include "levels/rtl_select.h"

#include <sstream>

#include "golden/error.h"
#include "modules/rtl/rtl_formats.h"

namespace ppconv {
namespace {

bool same_formats(const Formats& a, const Formats& b) {
  // every field but F (dda_frac_bits), which follows the configuration's V_max
  return a.voxel_bits == b.voxel_bits && a.weight_frac_bits == b.weight_frac_bits && a.phase_bits == b.phase_bits &&
         a.guard_bits == b.guard_bits && a.lut_bits == b.lut_bits && a.lut_index() == b.lut_index() &&
         a.color_bits == b.color_bits && a.alpha_bits == b.alpha_bits && a.rounding == b.rounding &&
         a.saturate == b.saturate && a.stage_bits() == b.stage_bits();
}

}  // namespace

hw::CoreRequest rtl_request(const hw::RtlConfig& c) {
  hw::CoreRequest r;
  r.pipelines = c.pipelines;
  r.taps = c.taps;
  r.max_side = hw::rtl_core_side(c.max_side, c.taps, c.pipelines, c.table_mode);
  r.max_base = c.max_base;
  hw::rtl_formats(c.formats, r.formats);
  r.formats.voxel_bits = c.voxel_bits;
  return r;
}

std::string rtl_config_list() {
  std::ostringstream os;
  for (const auto& c : hw::rtl_configs())
    os << c.name << " (N_p " << c.pipelines << ", M " << c.taps << ", sides up to " << c.max_side << ", base plane up to "
       << c.max_base << ", " << c.voxel_bits << "-bit voxels, " << c.formats << " formats"
       << (c.table_mode ? ", table mode" : "") << (c.coverage ? ", coverage" : "") << ")\n";
  return os.str();
}

RtlChoice select_rtl_config(const std::vector<const Prepared*>& frames, int base_max, bool table_mode) {
  const Prepared& p = *frames.front();
  std::string why;  // why the nearest configuration does not serve the scene
  for (const auto& c : hw::rtl_configs()) {
    std::string no;
    hw::CoreRequest r = rtl_request(c);
    if (c.pipelines != p.cfg.Np) no = "hardware.pipelines";
    else if (c.taps != p.cfg.M) no = "kernel.name";
    else if (c.voxel_bits != p.cfg.fmt.voxel_bits) no = "volume.type";
    else if (!same_formats(r.formats, p.cfg.fmt)) no = "format";
    else if (p.cfg.V > r.max_side) no = "volume.size";
    else if (base_max > c.max_base) no = "view.image";
    else if (p.cfg.kernel.antialiasing()) no = "kernel.name";
    else if (c.table_mode != table_mode) no = "table mode";
    if (!no.empty()) {
      if (why.empty() || c.pipelines == p.cfg.Np) why = std::string(c.name) + " differs in " + no;
      continue;
    }
    RtlChoice ch;
    ch.config = &c;
    ch.params = hw::derive_core_params(r);
    // the build derived its -G list from the same function: a mismatch is a stale build
    if (hw::verilog_parameters(ch.params, c.table_mode) != c.gparams)
      throw std::logic_error(std::string("rtl configuration ") + c.name +
                             " was verilated with other parameters than it derives now (rebuild)");
    return ch;
  }
  std::ostringstream os;
  os << "no verilated configuration of the Verilog core serves this scene (N_p " << p.cfg.Np << ", M " << p.cfg.M
     << ", side " << p.cfg.V << ", base plane " << base_max << "; " << why << "); this build has: ";
  bool first = true;
  for (const auto& c : hw::rtl_configs()) os << (first ? "" : ", ") << c.name, first = false;
  os << " (ppconv rtl-configs); add one with cmake -DPPCONV_RTL_CONFIGS=NAME:PIPELINES:TAPS:MAX_SIDE:MAX_BASE:"
        "VOXEL_BITS:FORMATS:TABLE_MODE:COVERAGE, or the regression's set with -DPPCONV_RTL_SLOW=ON";
  throw InputError(p.source, "hardware", os.str());
}

}  // namespace ppconv
