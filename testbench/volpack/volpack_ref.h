// ppconv — VolPack (Lacroute's shear-warp library, Debian libvolpack1-dev) as an outside
// reference: renders a ppconv volume, transfer function and parallel view with VolPack, in
// ppconv's image conventions (golden/view.h), without shading. Used by the comparison test,
// scripts/volpack-compare.sh and the benchmark. Parallel projection only.
#pragma once
#include "golden/image.h"
#include "golden/transfer.h"
#include "golden/view.h"
#include "golden/volume.h"

namespace ppconv {

struct VolpackResult {
  Image image;          // linear float RGBA, premultiplied, same size and orientation as ppconv's final image
  double render_s = 0;  // wall time of the render call(s) alone (best of `repeats`)
  double classify_s = 0;  // classified path: time to build the classified volume (not in render_s)
};

enum class VolpackPath { raw, classified };

// 8-bit volumes only (VolPack's density field). view.perspective must be false.
// max_ray_opacity: VolPack's early ray termination (VP_MAX_RAY_OPACITY; 1: a ray stops only once
// its opacity reaches 1, VolPack's own default is 0.95).
VolpackResult volpack_render(const Volume& vol, const TransferFunction& tf, const ViewSpec& view,
                             VolpackPath path, int repeats = 1, double max_ray_opacity = 1.0);

}  // namespace ppconv
