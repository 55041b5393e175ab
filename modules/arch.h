// ppconv — the architecture's geometry, elaborated from the scene (SPEC section 3): the skewed
// memory (equations 10-12), the access order (Fig. 3), the folding structure (Fig. 8, Table 3)
// and the mapping between the hardware's stream and the golden model's slots.
//
// Stream. The address generator visits slices k = 0 .. V-1 front to back, rows r = 0 .. V-1,
// and in each row V/N_p cycles g; in cycle g pipeline p reads skew index m = g N_p + p of the
// row, i.e. voxel i = (m - rot(r, k)) mod V with rot(r, k) = (r + k + c0) mod V: each row
// arrives rotated (Table 1, Fig. 8(b)). Views whose slice order runs against storage z (the
// eye on the high-k side) are traversed with i and j reversed as well ("virtual" coordinates,
// d = -1): the skew index then still grows by one along i, j and k, so that the same delays
// (Table 3) serve every view, and physical bank n = N_p - 1 - p.
//
// Convolution groups. Each of the i, j and k groups is M multiply-add stages per pipeline. The
// neighbour of an element (the next voxel along i, the same slot in the next row or slice) has
// skew index m + 1: in pipeline p + 1 of the same cycle, in pipeline 0 of the next cycle across
// a fold, or back in the row's first cycle across the row's wrap (m = V - 1 -> 0). Tap s of
// pipeline p comes over s lateral hops from pipeline p + s (mod N_p) and is aligned by a tap
// delay of A - f (f = folds crossed, A = folds of the worst pipeline) plus, across the wrap,
// the left-folding delay V/N_p; partial sums wait the group's period between stages: nothing
// for i, the j-delay V/N_p for j, the k-delay V^2/N_p for k. With M - 1 <= N_p, A = 1 and the
// delays are exactly Table 3's: folding delay 1, left-folding delay V/N_p.
#pragma once
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <string>
#include <vector>

#include "golden/dda.h"
#include "golden/view.h"
#include "levels/config.h"

namespace ppconv::arch {

inline int floordiv(long a, long b) { return int(a >= 0 ? a / b : -((-a + b - 1) / b)); }
inline int mod(long a, long b) { return int(((a % b) + b) % b); }

enum Axis { kI = 0, kJ = 1, kK = 2 };

struct Geometry {
  // From the configuration and the factorisation.
  int V = 0, Np = 1, M = 1;
  int N[3] = {0, 0, 0};     // real sheared dims Ni, Nj, Nk (<= V; the rest is padding)
  int d = 1;                // +1, or -1 when k runs against storage z (mirrored)
  int c0 = 0;               // rotation offset of the virtual stream
  int off = 0;              // first tap offset of the kernel (real)
  int off_v = 0;            // first tap offset in stream order along i and j
  int off_vk = 0;           // ... along k (slices always run forward: off)
  int A = 1;                // folds of the worst pipeline: ceil((M-1)/N_p)
  int cycles_per_row = 1;   // V / N_p
  long cycles_per_slice = 1;  // V^2 / N_p
  int axis_obj[3] = {0, 1, 2};  // object axis of i, j, k
  bool mirror_k = false;
  // A deliberate fault for the regression that must fail (test_arch's mutation tests): one of
  // j_delay+1, j_delay-1, k_delay+1, k_delay-1, left_folding+1, left_folding-1, folding+1,
  // folding-1, skew (the address generator reads with the rotation off by one). Empty: none.
  std::string mutation;
  int mutated(const char* what, int length) const {
    if (mutation == std::string(what) + "+1") return length + 1;
    if (mutation == std::string(what) + "-1") return length > 0 ? length - 1 : 0;
    return length;
  }

  long period(int group) const { return group == kI ? 0 : group == kJ ? cycles_per_row : cycles_per_slice; }
  int rot(int r, int k) const { return mod(long(r) + k + c0, V); }
  // virtual <-> real along i and j (k is never reversed in time)
  int real(int v) const { return d > 0 ? v : V - 1 - v; }
  // real tap index of stage s of a group (k is never reversed)
  int tap_of_stage(int s, int axis) const { return d > 0 || axis == kK ? s : M - 1 - s; }
  int off_stream(int axis) const { return axis == kK ? off_vk : off_v; }
  // real slot from a virtual slot index (in [0, V))
  int real_slot(int vslot) const { return d > 0 ? vslot : V - 1 - vslot; }
  // storage coordinates (object x, y, z in the V^3 cube) of sheared (i, j, k) in [0, V)^3
  void storage(int i, int j, int k, int xyz[3]) const {
    xyz[axis_obj[kI]] = i;
    xyz[axis_obj[kJ]] = j;
    xyz[axis_obj[kK]] = mirror_k ? mod(long(N[kK]) - 1 - k, V) : k;
  }
  // equations 10-12 in storage coordinates
  int bank_of(const int xyz[3]) const { return mod(long(xyz[0]) + xyz[1] + xyz[2], V) % Np; }
  long index_of(const int xyz[3]) const {
    const int m = mod(long(xyz[0]) + xyz[1] + xyz[2], V);
    return m / Np + long(xyz[1]) * (V / Np) + long(xyz[2]) * (long(V) * V / Np);
  }
  int bank_of_pipe(int p) const { return d > 0 ? p : Np - 1 - p; }
  uint64_t read_cycles() const { return uint64_t(V) * V * V / Np; }
  // The chain of slot (i, 0, 0) starts -off_vk slices and -off_v rows before the frame's first
  // read: its own element is the b of row 0 in slice -1, whose j-chain started in slice -2.
  long preamble_cycles() const { return long(-off_vk) * cycles_per_slice + long(-off_v) * cycles_per_row; }
};

Geometry make_geometry(const Config& cfg, const Factorization& fz);

// What moves between blocks: a voxel, a partial result of one group, or a sample, with the
// positions the paper's Table 2 tracks (sheared position: where the element's own voxel is;
// resampling position: the slot it serves) and the slot tags of the groups done so far.
struct Element {
  int64_t v = 0;      // value: voxel, a, b or s
  int32_t id = -1;    // tag of the voxel read that started it (Table 3 tracking)
  int16_t m = 0;      // skew index of the chain's own element
  int16_t vi = 0, vr = 0, vk = 0;  // virtual coordinates (after a group: of its slot)
  uint16_t ph = 0;                 // partial sums: weight phase of the group's slot
  int16_t u = 0, w = 0;            // base-plane ray of the i and j slots
  bool valid = false;  // from a real read (not preamble or drain): "-" in Tables 1 and 2
  bool live = false;   // on the stream (the address generator's, preamble and drain included)
  bool last = false;   // started by the frame's last read: its exit ends the frame
  bool ei = false, ej = false, ek = false;  // slot enabled along i, j; k in range
  // 32 bytes without padding: the delay lines and the lateral links copy and compare elements
  // as plain bytes (the model's hot path)
  bool operator==(const Element& o) const { return std::memcmp(this, &o, sizeof(Element)) == 0; }
};
static_assert(sizeof(Element) == 32 && std::is_trivially_copyable_v<Element>, "Element: 32 bytes, no padding");
// The real slots of a chain's groups (the slot along i, j from the virtual coordinates; k is
// never reversed).
inline int slot_i(const Geometry& g, const Element& e) { return g.real_slot(e.vi); }
inline int slot_j(const Geometry& g, const Element& e) { return g.real_slot(e.vr); }
inline int slot_k(const Element& e) { return e.vk; }

}  // namespace ppconv::arch
