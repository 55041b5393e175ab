// ppconv — the payloads of the SystemC signals, with what sc_signal needs (==, <<, sc_trace).
//
// The core's ports (core.h) carry one payload per rendering pipeline or bank; each corresponds to
// one packed Verilog port of the same name, fields from the most significant end in the order
// they are declared here (ARCHITECTURE.md "Ports").
#pragma once
#include <systemc>

#include <array>
#include <cstdint>
#include <cstring>
#include <ostream>

#include "modules/core_params.h"
#include "modules/element.h"

namespace ppconv::hw {

// The model's signals. Each has exactly one writer by construction (one output port bound to
// it), so the kernel's one-writer check, a dynamic_cast at every write, is not paid.
template <class T>
using Signal = sc_core::sc_signal<T, sc_core::SC_UNCHECKED_WRITERS>;

// A bank request: bit 31 valid, bits 30..0 the word address (equation 11).
constexpr uint32_t kReqValid = 0x80000000u;
inline uint32_t bank_req(bool valid, uint32_t addr) { return valid ? (kReqValid | addr) : 0u; }

// A base-plane accumulator word: Q1.A opacity, Q1.C colour (Verilog {a, r, g, b}).
struct Accum {
  uint32_t a = 0, r = 0, g = 0, b = 0;
  bool operator==(const Accum& o) const { return a == o.a && r == o.r && g == o.g && b == o.b; }
};

// A base-plane write (Verilog bp_wreq_o {we, addr, a, r, g, b}).
struct BaseWrite {
  bool we = false;
  uint32_t addr = 0;  // w * BASE_W + u
  Accum data;
  bool operator==(const BaseWrite& o) const { return we == o.we && addr == o.addr && data == o.data; }
};

// The sample trace port (observation, as Ibex's RVFI): the sample that enters rendering pipeline
// n this cycle (Verilog smp_o {valid, i, j, k, u, w, s}).
struct SampleTrace {
  bool valid = false;
  int16_t i = 0, j = 0, k = 0;  // its slot
  int16_t u = 0, w = 0;         // its ray
  uint32_t s = 0;               // the sample
  bool operator==(const SampleTrace& o) const {
    return valid == o.valid && i == o.i && j == o.j && k == o.k && u == o.u && w == o.w && s == o.s;
  }
};

// The lateral link of one pipeline: the taps it passes to its left neighbour, per group.
struct Lateral {
  // group a's M entries at e[a M .. a M + M - 1]: one block, copied and compared at once
  std::array<Tap, 3 * kMaxTaps> e{};
  int n = 0;  // entries used per group (M)
  Lateral() = default;
  Lateral(const Lateral& o) { *this = o; }
  Tap* group(int a) { return e.data() + size_t(a) * size_t(n); }
  const Tap* group(int a) const { return e.data() + size_t(a) * size_t(n); }
  // sc_signal copies and compares its value at every write and update: only the entries in use
  Lateral& operator=(const Lateral& o) {
    if (this == &o) return *this;
    n = o.n;
    std::memcpy(e.data(), o.e.data(), size_t(3 * n) * sizeof(Tap));
    return *this;
  }
  bool operator==(const Lateral& o) const {
    return n == o.n && std::memcmp(e.data(), o.e.data(), size_t(3 * n) * sizeof(Tap)) == 0;
  }
};

inline std::ostream& operator<<(std::ostream& os, const Element& e) {
  return os << "{v=" << e.v << " slot=(" << e.si << "," << e.sj << "," << e.k << ")}";
}
inline std::ostream& operator<<(std::ostream& os, const Lateral&) { return os << "{lateral}"; }
inline std::ostream& operator<<(std::ostream& os, const Accum& a) {
  return os << "{a=" << a.a << " r=" << a.r << " g=" << a.g << " b=" << a.b << "}";
}
inline std::ostream& operator<<(std::ostream& os, const BaseWrite& w) {
  return os << "{we=" << w.we << " addr=" << w.addr << " " << w.data << "}";
}
inline std::ostream& operator<<(std::ostream& os, const SampleTrace& s) {
  return os << "{valid=" << s.valid << " slot=(" << s.i << "," << s.j << "," << s.k << ") ray=(" << s.u << ","
            << s.w << ") s=" << s.s << "}";
}
// (The waves come from the testbench's wave probe, which reads the blocks' registers by name.)
inline void sc_trace(sc_core::sc_trace_file*, const Element&, const std::string&) {}
inline void sc_trace(sc_core::sc_trace_file*, const Lateral&, const std::string&) {}
inline void sc_trace(sc_core::sc_trace_file*, const Accum&, const std::string&) {}
inline void sc_trace(sc_core::sc_trace_file*, const BaseWrite&, const std::string&) {}
inline void sc_trace(sc_core::sc_trace_file*, const SampleTrace&, const std::string&) {}

}  // namespace ppconv::hw
