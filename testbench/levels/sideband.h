// ppconv — the side band decoded: the voxel read an element's tag names (stream cycle t * N_p +
// pipeline p), as the sheared position (i, j, k) of that voxel, from the frame's registers. For
// Tables 2 and 3 and the waves; the model's data path never reads the tag.
#pragma once
#include <cstdint>

#include "driver/driver.h"
#include "modules/register_map.h"

namespace ppconv {

struct ShearedPosition {
  bool valid = false;  // a real read
  int i = 0, j = 0, k = 0;
  long t = 0;          // the stream cycle of the read
  int p = 0;           // the pipeline's position in the row
};

class SideBandDecoder {
 public:
  SideBandDecoder() = default;
  SideBandDecoder(const FrameProgram& prog, int Np)
      : Np_(Np),
        ext_i_(int(prog.get(hw::EXT_I))),
        ext_j_(int(prog.get(hw::EXT_J))),
        row_(prog.get(hw::ROW_CYCLES)),
        slice_(prog.get(hw::SLICE_CYCLES)),
        d_(prog.get(hw::ORDER) & 1 ? -1 : 1),
        c0_(int((ext_i_ - prog.get(hw::ADDR_VI0)) % ext_i_)),
        k0_(prog.first_slice) {}
  ShearedPosition at(int32_t id) const {
    ShearedPosition s;
    if (id < 0 || Np_ == 0) return s;
    s.valid = true;
    s.t = id / Np_;
    s.p = id % Np_;
    const int k = int(s.t / slice_), r = int((s.t % slice_) / row_), g = int(s.t % row_);
    int vi = (g * Np_ + s.p - (r + k + c0_)) % ext_i_;
    if (vi < 0) vi += ext_i_;
    s.i = d_ > 0 ? vi : ext_i_ - 1 - vi;
    s.j = d_ > 0 ? r : ext_j_ - 1 - r;
    s.k = k + k0_;  // (the frame's slice: a stream from a later slice counts from first_slice)
    return s;
  }

 private:
  int Np_ = 0, ext_i_ = 1, ext_j_ = 1;
  long row_ = 1, slice_ = 1;
  int d_ = 1, c0_ = 0, k0_ = 0;
};

}  // namespace ppconv
