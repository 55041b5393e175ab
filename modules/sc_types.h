// ppconv — the payloads of the SystemC signals between blocks, with what sc_signal needs
// (==, <<, sc_trace).
#pragma once
#include <systemc>

#include <array>
#include <cstring>
#include <ostream>

#include "modules/arch.h"

namespace ppconv::arch {

// The lateral link of one pipeline: the chain values it passes to its neighbour, per group.
constexpr int kMaxLateral = 9;  // M <= 9 at the cycle level
struct Lateral {
  // group a's M entries at e[a M .. a M + M - 1]: one block, copied and compared at once
  std::array<Element, 3 * kMaxLateral> e{};
  int n = 0;  // entries used per group (M)
  Lateral() = default;
  Lateral(const Lateral& o) { *this = o; }
  Element* group(int a) { return e.data() + size_t(a) * size_t(n); }
  const Element* group(int a) const { return e.data() + size_t(a) * size_t(n); }
  // sc_signal copies and compares its value at every write and update: only the entries in use
  Lateral& operator=(const Lateral& o) {
    if (this == &o) return *this;
    n = o.n;
    std::memcpy(e.data(), o.e.data(), size_t(3 * n) * sizeof(Element));
    return *this;
  }
  bool operator==(const Lateral& o) const {
    if (n != o.n) return false;
    for (int x = 0; x < 3 * n; ++x)  // (entries differ in their first bytes, the value and tag, as a rule)
      if (!(e[size_t(x)] == o.e[size_t(x)])) return false;
    return true;
  }
};

// A memory request of the address generator to one bank: the index to read (equation 11) and
// the coordinates of the voxel, which travel with the data as its sheared position.
struct BankRequest {
  bool read = false;
  int64_t index = 0;
  Element coords;
};

inline std::ostream& operator<<(std::ostream& os, const Element& e) {
  return os << "{v=" << e.v << " at=(" << e.vi << "," << e.vr << "," << e.vk << ")}";
}
inline std::ostream& operator<<(std::ostream& os, const Lateral&) { return os << "{lateral}"; }
inline void sc_trace(sc_core::sc_trace_file* tf, const Element& e, const std::string& n) {
  sc_core::sc_trace(tf, e.v, n + ".v");
}
inline void sc_trace(sc_core::sc_trace_file*, const Lateral&, const std::string&) {}

}  // namespace ppconv::arch
