// ppconv — what moves through the convolution pipelines each cycle: a voxel, a partial result
// of one group (a, b) or a sample, with the resampling position of the chain it belongs to (the
// slots, rays, phases and enable flags the shear block generated, Table 2's "resampling
// position"), and a side band for observation only.
//
// The data path is what the hardware carries and what the output depends on. The side band
// (the voxel read's tag and its sheared position) is there for Tables 2 and 3 and the waves;
// a run can clear it at its source (CoreOptions::side_band) and the tests show that no output bit
// changes.
#pragma once
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace ppconv::hw {

struct SideBand {
  int32_t id = -1;                 // the voxel read that started the element: stream cycle * N_p + pipeline
  int16_t vi = 0, vr = 0, vk = 0;  // its sheared position: virtual i, row, slice of the stream
  bool valid = false;              // from a real read (not the preamble or the drain): "-" in Tables 1 and 2
};

struct Element {
  int64_t v = 0;            // value: voxel, a, b or the sample
  int16_t si = 0, sj = 0;   // the chain's slot along i and along j (signed: border slots are < 0)
  int16_t k = 0;            // the chain's slice: of the read (i-chains), of the j-slot (j-chains), the k-slot (k-chains)
  int16_t u = 0, w = 0;     // the base-plane rays of the i- and j-slots
  uint16_t pi = 0, pj = 0;  // the weight phases of the i- and j-slots
  int16_t m = 0;            // the skew index of the chain's own element (the folding selectors' control)
  // side band (observation only)
  int32_t id = -1;
  int16_t vi = 0, vr = 0, vk = 0;
  // flags
  bool live = false;   // on the stream (the preamble and the drain included)
  bool last = false;   // started by the frame's last read: its exit ends the frame
  bool ei = false, ej = false, ek = false;  // slot enabled along i, j; k in range
  bool jnext = false;  // the j-slot of the chain this element starts lies in the next slice
  bool valid = false;  // side band: from a real read
  uint8_t ts = 0;      // j-chains: the stage whose tap gives the chain its i-slot (the tap in the slot's own slice)
  uint8_t reserved[6] = {0, 0, 0, 0, 0, 0};

  SideBand side_band() const { return {id, vi, vr, vk, valid}; }
  void set_side_band(const SideBand& s) {
    id = s.id;
    vi = s.vi;
    vr = s.vr;
    vk = s.vk;
    valid = s.valid;
  }
  // 48 bytes without padding: the delay lines and the lateral links copy and compare elements as
  // plain bytes (the model's hot path)
  bool operator==(const Element& o) const { return std::memcmp(this, &o, sizeof(Element)) == 0; }
};
static_assert(sizeof(Element) == 48 && std::is_trivially_copyable_v<Element>, "Element: 48 bytes, no padding");

}  // namespace ppconv::hw
