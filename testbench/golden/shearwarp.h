// ppconv — the golden shear-warp renderers (ARCHITECTURE.md §1) and the image reference.
//
// golden-float is the exact reference: for each base-plane ray and slice it forms the sample
// at the ray's own position in each of the M slices of the k-pass (ray-consistent, ARCHITECTURE.md §1),
// in float. golden-fixed is what the hardware computes (format.h), slot by slot: the k-pass
// combines the values of one voxel slot across slices, as the systolic k-delay does; for the
// interpolating kernels (one-hot k-weights) the two coincide up to quantisation.
#pragma once
#include <cstdint>
#include <vector>

#include "golden/image.h"
#include "golden/kernel.h"
#include "golden/transfer.h"
#include "golden/view.h"
#include "golden/volume.h"
#include "golden/format.h"
#include "golden/options.h"

namespace ppconv {

struct ShearWarpResult {
  Image baseplane;       // base_w x base_h, premultiplied RGBA
  uint64_t samples = 0;  // enabled samples composited
  uint64_t sums = 0;     // golden-float: the i-pass sums it formed (what the skipping saves)
};

struct SkipMap;

// threads = 0: all hardware threads. opts.empty_space_skipping uses `skip` (SkipMap::build of this
// volume, transfer function, kernel and options: golden/skip.h), or builds it when null.
// opts.early_termination < 1 stops each ray once its opacity reaches it (not exact).
ShearWarpResult shearwarp_float(const Volume& vol, const Factorization& fz, const Kernel& kernel,
                                const TransferFunction& tf, const RenderOptions& opts, int threads = 0,
                                const SkipMap* skip = nullptr);

// Observer of golden-fixed's enabled samples in slot order (used by cross-checks of later
// levels): sheared slot (i, j, k), base-plane ray (u, w), sample scalar s.
struct FixedSampleSink {
  virtual ~FixedSampleSink() = default;
  virtual void sample(int i, int j, int k, int u, int w, int s) = 0;
};

class FixedCompositor;
// A window of slices for golden-fixed: only the samples of slices first .. last (sheared k) are
// composited (and shown to the sink, and counted), onto `onto` when given (a base plane that holds
// the slices before: its accumulators are kept and the result is its image), and the slices past
// last + the kernel's k-taps are not convolved. (The level runners' --window-slices: golden-fixed
// renders the slices before and after the window, ARCHITECTURE.md "A window of slices".)
struct FixedSlices {
  int first = 0, last = 1 << 30;
  FixedCompositor* onto = nullptr;
};

// border: also the slots outside [0, N) whose taps touch the volume (along i and j).
ShearWarpResult shearwarp_fixed(const Volume& vol, const Factorization& fz, const Kernel& kernel, const Formats& fm,
                                const TransferFunction& tf, FixedSampleSink* sink = nullptr, bool border = false,
                                const FixedSlices& slices = {});

// The 2D warp of the base-plane image to the final image (affine or projective, bilinear).
Image warp_to_final(const Image& base, const Factorization& fz, int width, int height);

// The warp of a view's parts (factorize_view): each final pixel from the part that owns its ray.
Image warp_parts_to_final(const std::vector<Image>& bases, const std::vector<Factorization>& parts, int width,
                          int height);
// The parts' base planes side by side (one transparent column between them), for baseplane.exr.
Image baseplane_mosaic(const std::vector<Image>& bases);

// Sample-order ray caster (ARCHITECTURE.md §1): one ray per final pixel (or s x s supersampled), samples
// on the planes of the principal axis (the slices' spacing), trilinear interpolation,
// post-classification; opts.raycast_mipmap selects a mip level by the ray footprint.
Image raycast(const Volume& vol, const Factorization& fz, const TransferFunction& tf, const RenderOptions& opts,
              int width, int height, uint64_t* samples = nullptr, int threads = 0);

}  // namespace ppconv
