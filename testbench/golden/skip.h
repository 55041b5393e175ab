// ppconv — golden-float's empty-space skipping: a min-max structure of the volume's bricks (built
// once per volume) and, from it, a map of the bricks around which every sample is transparent
// (built once per volume, transfer function and kernel). Exact: a brick is marked only when every
// sample whose taps come within reach of it classifies to alpha 0, so skipping those samples (and
// the convolution sums only they need) leaves every bit of the image as it is.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "golden/kernel.h"
#include "golden/options.h"
#include "golden/transfer.h"
#include "golden/volume.h"

namespace ppconv {

// The voxel range of each B x B x B brick (object space, x fastest; the last brick of an axis
// may be partial).
struct MinMaxBricks {
  static constexpr int B = 4;
  std::array<int, 3> dims{0, 0, 0};  // the volume's
  std::array<int, 3> nb{0, 0, 0};    // bricks per axis
  std::vector<uint16_t> mn, mx;      // per brick, index bx + nb[0] (by + nb[1] bz)
  // threads: 0 for every hardware thread (the result is the same for any number)
  static MinMaxBricks build(const Volume& vol, int threads = 0);
};

// Per brick: 1 when every sample whose taps lie within `reach` voxels of one of its voxels is
// transparent (alpha 0 after classification), given the transfer function, the classification
// (post: the sample's range, widened by the kernel's overshoot, against the table's entries; pre:
// the voxels' own alphas) and the kernel.
struct SkipMap {
  std::array<int, 3> nb{0, 0, 0};
  std::array<long, 3> stride{0, 0, 0};  // brick index strides per object axis
  int reach = 0;                        // voxels: 3M + 1 (taps, clamping and the k-pass's drift)
  std::vector<uint8_t> transparent;
  // Per voxel row along axis a: its first and last voxel that is not 0 (first > last: none). The
  // row of the other two coordinates (b, c), b < c the other axes, is at b + dims[b] c.
  std::array<std::vector<int16_t>, 3> row_first, row_last;
  std::array<int, 3> dims{0, 0, 0};
  size_t row_of(int a, int coord_j_axis, int j, int k) const {  // (j along coord_j_axis, k the third axis)
    const int third = 3 - a - coord_j_axis;
    return coord_j_axis < third ? size_t(j) + size_t(dims[size_t(coord_j_axis)]) * size_t(k)
                                : size_t(k) + size_t(dims[size_t(third)]) * size_t(j);
  }
  uint64_t transparent_bricks = 0;
  double overshoot = 0;  // the kernel's: the sum of its negative 3D weights' magnitudes

  static SkipMap build(const MinMaxBricks& mm, const Volume& vol, const TransferFunction& tf, const Kernel& kernel,
                       const RenderOptions& opts, int threads = 0);
  // brick index along each object axis of a voxel coordinate
  static int brick_of(int v) { return v / MinMaxBricks::B; }
};

// The largest sum of the negative weights of one axis over the kernel's phases (and, for the aa-
// kernels, the given 1/sigma values); 0 for kernels with non-negative weights.
double negative_weight_sum(const Kernel& k, const std::vector<double>& inv_sigmas);

}  // namespace ppconv
