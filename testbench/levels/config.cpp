#include "levels/config.h"
#include "levels/job.h"

#include <algorithm>

#include "golden/error.h"

namespace ppconv {

Config elaborate(const std::array<int, 3>& dims, int voxel_bits, const Kernel& kernel, const Formats& fmt,
                 int pipelines, double memory_cycle_ns, const std::string& file, int V, int base_max, bool border,
                 double sigma_max) {
  Config c;
  c.dims = dims;
  if (pipelines < 1 || pipelines > 64 || (pipelines & (pipelines - 1)) != 0)
    throw InputError(file, "hardware.pipelines",
                     std::to_string(pipelines) + " is not a power of two from 1 to 64 (the address generator and the "
                                                 "deskew divide by N_p with shifts)");
  if (!(memory_cycle_ns > 0) || memory_cycle_ns > 1e6)
    throw InputError(file, "hardware.memory_cycle_ns", "must be a positive number of ns");
  c.Np = pipelines;
  c.M = kernel.M;
  c.kernel = kernel;
  c.border = border;
  c.layout = Layout::for_volume(dims, pipelines, kernel.M, border);
  const int side = *std::max_element(c.layout.ext.begin(), c.layout.ext.end());
  c.V = V ? V : side;
  if (c.V < side)
    throw InputError(file, "hardware.V", "V = " + std::to_string(c.V) + " is smaller than the volume's largest stored side " +
                                             std::to_string(side));
  if (c.V > 1024) throw InputError(file, "hardware.V", "V = " + std::to_string(c.V) + " is out of range (at most 1024)");
  if (c.V % c.Np != 0)
    throw InputError(file, "hardware.pipelines", "N_p = " + std::to_string(c.Np) + " does not divide V = " +
                                                     std::to_string(c.V));
  if (fmt.stage_width != 0 &&
      (fmt.stage_width < voxel_bits + 1 || fmt.stage_width > voxel_bits + fmt.guard_bits + 2))
    throw InputError(file, "format.stage_bits",
                     std::to_string(fmt.stage_width) + " is out of range " + std::to_string(voxel_bits + 1) + ".." +
                         std::to_string(voxel_bits + fmt.guard_bits + 2) + " (0: voxel_bits + guard_bits + 2)");
  hw::CoreRequest req;
  req.pipelines = pipelines;
  req.taps = std::min(kernel.M, hw::kMaxTaps);
  req.max_side = c.V;
  req.max_base = std::max(1, base_max);
  req.formats = fmt;
  req.formats.voxel_bits = voxel_bits;
  req.formats.dda_frac_bits = fmt.dda_bits(c.V, kernel.M);  // with the kernel's own M (the golden levels take M > 9)
  req.weight_table = kernel.antialiasing();
  req.max_sigma = sigma_max;
  try {
    c.core = hw::derive_core_params(req);
  } catch (const hw::ParamError& e) {
    throw InputError(file, e.field(), e.what());
  }
  c.fmt = c.core.fmt;
  c.memory_cycle_ns = memory_cycle_ns;
  return c;
}

FrameProgram program_scene(const Prepared& p, const hw::CoreParams& params, hw::Fault fault, int window_first,
                           int window_last) {
  FrameSpec fs;
  fs.core = &params;
  fs.layout = p.cfg.layout;
  fs.fz = &p.fz;
  fs.kernel = p.cfg.kernel;
  fs.transfer = &p.transfer;
  fs.border = p.cfg.border;
  fs.fault = fault;
  fs.window_first = window_first;
  fs.window_last = window_last;
  try {
    return program_frame(fs);
  } catch (const DriverError& e) {
    throw InputError(p.source, e.field(), e.what());
  }
}

}  // namespace ppconv
