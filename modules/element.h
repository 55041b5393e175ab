// ppconv — what moves through the convolution pipelines each cycle.
//
// An Element is a chain: a partial result of one group (or, entering the i-group, a voxel) with
// the resampling position of the slot it serves (the slots, rays, phases and enable flags the shear
// block generated: Table 2's "resampling position"). A Tap is what the lateral links and the
// folding and left-folding delays carry: a voxel or a group's result on its way to the stages of
// the neighbouring pipelines, with the slot tags a later group takes from it.
//
// Both carry one side-band field for observation only: `id`, the voxel read that started the
// element (stream cycle * N_p + pipeline; -1 for the preamble and the drain), from which the
// testbench derives the sheared position (Tables 2 and 3, the waves). The data path never reads
// it; a run can clear it at its source (CoreOptions::side_band) and the tests show that no output
// bit changes.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace ppconv::hw {

enum ElementFlag : uint8_t {
  kLive = 1,    // on the stream (the preamble and the drain included)
  kLast = 2,    // started by the frame's last read: its exit ends the frame
  kEi = 4,      // the i-slot is enabled (a ray meets it, Fig. 7)
  kEj = 8,      // the j-slot is enabled
  kEk = 16,     // the k-slot lies in the volume
  kJnext = 32,  // the j-slot of the chain this element starts lies in the next slice
};

struct Element {
  // -- what a Tap carries too (the first 24 bytes, in a Tap's layout)
  int64_t v = 0;            // value: voxel, a, b or the sample
  int32_t id = -1;          // side band
  int16_t si = 0, sj = 0;   // the chain's slot along i and along j (signed: border slots are < 0)
  int16_t u = 0, w = 0;     // the base-plane rays of the i- and j-slots
  uint8_t flags = 0;        // ElementFlag
  uint8_t ts = 0;           // j-chains: the stage whose tap gives the chain its i-slot
  uint16_t reserved = 0;
  // -- the chain's own
  int16_t k = 0;            // the chain's slice: of the read (i-chains), of the j-slot (j-chains), the k-slot (k-chains)
  uint16_t pi = 0, pj = 0;  // the weight phases of the i- and j-slots
  int16_t m = 0;            // the skew index of the chain's own element (the folding selectors' control)

  bool has(ElementFlag f) const { return flags & f; }
  void set(ElementFlag f, bool on) { flags = uint8_t(on ? flags | f : flags & ~f); }
  bool live() const { return has(kLive); }
  bool valid() const { return id >= 0; }  // side band: from a real read
  // 32 bytes without padding: the delay lines copy elements as plain bytes (the hot path)
  bool operator==(const Element& o) const { return std::memcmp(this, &o, sizeof(Element)) == 0; }
};
static_assert(sizeof(Element) == 32 && std::is_trivially_copyable_v<Element>, "Element: 32 bytes, no padding");

// A tap: an element's first 24 bytes (its value, tag, slot tags and flags).
struct Tap {
  int64_t v = 0;
  int32_t id = -1;          // side band
  int16_t si = 0, sj = 0;   // the slot tags of the element's chain
  int16_t u = 0, w = 0;
  uint8_t flags = 0;        // of that chain (a later group takes kEi, kEj)
  uint8_t reserved[3] = {0, 0, 0};

  Tap() = default;
  explicit Tap(const Element& e) { std::memcpy(this, &e, sizeof(Tap)); }
  bool valid() const { return id >= 0; }
  bool operator==(const Tap& o) const { return std::memcmp(this, &o, sizeof(Tap)) == 0; }
};
static_assert(sizeof(Tap) == 24 && std::is_trivially_copyable_v<Tap>, "Tap: 24 bytes, no padding");
static_assert(offsetof(Element, flags) == offsetof(Tap, flags) && offsetof(Element, w) == offsetof(Tap, w),
              "a Tap is an Element's first 24 bytes");

}  // namespace ppconv::hw
