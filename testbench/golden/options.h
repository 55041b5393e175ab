// ppconv — what the golden renderers are asked beyond the view and the kernel (the scene's
// render.* keys that change an image).
#pragma once
#include <string>

namespace ppconv {

struct RenderOptions {
  std::string classification = "post";  // post | pre (VolPack-style: classify voxels, then interpolate)
  bool opacity_correction = false;      // alpha' = 1 - (1 - alpha)^(path length through a slice)
  int raycast_mipmap = 0;               // ray caster: 1 = mip-mapped volume by ray footprint (Fig. 11 f)
  int raycast_supersample = 1;          // ray caster: s x s rays per pixel, box-filtered
  int opacity_bits = 0;                 // pre-classification: truncate voxel opacity to n bits (VolPack: 8)
  // golden-float's fast end: empty-space skipping (exact: the same bits without it) and early
  // ray termination (a ray stops once its opacity reaches this; 1 = off: only saturated rays,
  // which add nothing, stop).
  bool empty_space_skipping = true;
  double early_termination = 1.0;
  // Internal (benchmarks): false forms every sum for rays that stopped too, as golden-float did
  // before the skipping (the same image; `ppconv_bench golden`'s "before" row).
  bool skip_stopped_rays = true;
};

}  // namespace ppconv
