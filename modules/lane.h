// ppconv — one rendering pipeline's input at the compute core's boundary, packed into two
// plain 64-bit signals (compute_core.h).
#pragma once
#include <cstdint>

namespace ppconv::arch {

struct Lane {
  bool en = false;
  int i = 0, j = 0, k = 0;  // the slot (0 .. 1023)
  int u = 0, w = 0;         // its base-plane ray
  uint32_t s = 0;           // the sample
  uint64_t slot_word() const {
    return (uint64_t(en) << 63) | (uint64_t(uint16_t(k)) << 32) | (uint64_t(uint16_t(j)) << 16) | uint16_t(i);
  }
  uint64_t sample_word() const { return (uint64_t(s) << 32) | (uint64_t(uint16_t(w)) << 16) | uint16_t(u); }
  static Lane unpack(uint64_t slot, uint64_t sample) {
    Lane l;
    l.en = slot >> 63;
    l.i = int(slot & 0xffff);
    l.j = int((slot >> 16) & 0xffff);
    l.k = int((slot >> 32) & 0xffff);
    l.u = int(sample & 0xffff);
    l.w = int((sample >> 16) & 0xffff);
    l.s = uint32_t(sample >> 32);
    return l;
  }
};

}  // namespace ppconv::arch
