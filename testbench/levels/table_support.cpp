#include "levels/table_support.h"

#include <algorithm>

#include "levels/config.h"

namespace ppconv {

Prepared arch_scene(int V, int Np, KernelKind kind, double tm_ns, bool with_volume) {
  Prepared p;
  p.source = "table";
  p.volume.dims = {V, V, V};
  p.volume.bits = 8;
  if (with_volume) p.volume.data.assign(size_t(V) * V * V, 0);
  p.transfer = TransferFunction{};
  p.view.perspective = false;
  p.view.yaw = p.view.pitch = 0;
  p.view.image_w = p.view.image_h = 16;
  Kernel k;
  k.kind = kind;
  k.M = kernel_taps(kind, 3, 1.0);
  p.fz = factorize(p.view, p.volume.dims, k.phi(), p.source);
  p.cfg = elaborate(p.volume.dims, 8, k, Formats{}, Np, tm_ns, p.source, 0, std::max(p.fz.base_w, p.fz.base_h));
  return p;
}

}  // namespace ppconv
