#include "levels/config.h"

#include <algorithm>

#include "golden/error.h"

namespace ppconv {

Config elaborate(const std::array<int, 3>& dims, int voxel_bits, const Kernel& kernel, const Formats& fmt,
                 int pipelines, double memory_cycle_ns, const std::string& file, int V) {
  Config c;
  c.dims = dims;
  if (pipelines < 1 || pipelines > 256)
    throw InputError(file, "hardware.pipelines", std::to_string(pipelines) + " is out of range 1..256");
  if (!(memory_cycle_ns > 0) || memory_cycle_ns > 1e6)
    throw InputError(file, "hardware.memory_cycle_ns", "must be a positive number of ns");
  c.Np = pipelines;
  const int side = std::max({dims[0], dims[1], dims[2]});
  c.V = V ? V : (side + pipelines - 1) / pipelines * pipelines;
  if (c.V < side)
    throw InputError(file, "hardware.V", "V = " + std::to_string(c.V) + " is smaller than the volume's largest side " +
                                             std::to_string(side));
  if (c.V > 1024) throw InputError(file, "hardware.V", "V = " + std::to_string(c.V) + " is out of range (at most 1024)");
  if (c.V % c.Np != 0)
    throw InputError(file, "hardware.pipelines", "N_p = " + std::to_string(c.Np) + " does not divide the padded V = " +
                                                     std::to_string(c.V));
  c.M = kernel.M;
  c.kernel = kernel;
  c.fmt = fmt;
  c.fmt.voxel_bits = voxel_bits;
  c.fmt.dda_frac_bits = fmt.dda_bits(c.V, c.M);
  c.memory_cycle_ns = memory_cycle_ns;
  if (c.fmt.dda_frac_bits > 30)
    throw InputError(file, "format.dda_frac_bits", "auto value " + std::to_string(c.fmt.dda_frac_bits) +
                                                       " exceeds 30 (V or M too large)");
  return c;
}

}  // namespace ppconv
