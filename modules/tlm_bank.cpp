#include "modules/tlm_bank.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace ppconv::hw {

HostBytes::HostBytes(size_t bytes) : n_(bytes) {
  if (bytes == 0) return;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr size_t kHuge = size_t(2) << 20;
  if (bytes >= kHuge / 8) {
    // anonymous memory is zero; map a huge page more than needed, keep a 2 MB aligned span
    const size_t span = (bytes + kHuge - 1) / kHuge * kHuge;
    void* m = mmap(nullptr, span + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m != MAP_FAILED) {
      const uintptr_t start = (reinterpret_cast<uintptr_t>(m) + kHuge - 1) / kHuge * kHuge;
      const size_t head = start - reinterpret_cast<uintptr_t>(m), tail = kHuge - head;
      if (head) munmap(m, head);
      if (tail) munmap(reinterpret_cast<void*>(start + span), tail);
      base_ = reinterpret_cast<void*>(start);
      mapped_ = span;
      p_ = static_cast<unsigned char*>(base_);
      madvise(base_, span, MADV_HUGEPAGE);  // advice: without it the memory is still fine
      return;
    }
  }
#endif
  base_ = std::calloc(bytes, 1);
  if (!base_) throw std::bad_alloc();
  p_ = static_cast<unsigned char*>(base_);
}

HostBytes::~HostBytes() {
  if (!base_) return;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (mapped_) {
    munmap(base_, mapped_);
    return;
  }
#endif
  std::free(base_);
}

unsigned char* HostArena::take(size_t bytes) {
  bytes = (bytes + 63) / 64 * 64;
  if (blocks_.empty() || used_ + bytes > blocks_.back().size()) {
    blocks_.emplace_back(std::max(bytes, size_t(2) << 20));
    used_ = 0;
  }
  unsigned char* p = blocks_.back().data() + used_;
  used_ += bytes;
  return p;
}

TlmBank::TlmBank(sc_core::sc_module_name name, int bank, size_t words, const sc_core::sc_time& memory_cycle,
                 int word_bytes, unsigned char* mem)
    : sc_module(name),
      socket("socket"),
      n_(bank),
      tm_(memory_cycle),
      wb_(word_bytes == 1 ? 1 : 2),
      words_(words),
      own_(mem ? 0 : words_ * size_t(wb_)),
      mem_(mem ? mem : own_.data()) {
  socket.register_b_transport(this, &TlmBank::b_transport);
  socket.register_transport_dbg(this, &TlmBank::transport_dbg);
}

void TlmBank::b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay) {
  ++transactions_;
  const tlm::tlm_command cmd = t.get_command();
  const uint64_t addr = t.get_address();
  const unsigned len = t.get_data_length();
  unsigned char* data = t.get_data_ptr();
  if (t.get_byte_enable_ptr()) {
    t.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    return;
  }
  const size_t wb = size_t(wb_), wb_shift = wb_ == 2 ? 1 : 0;  // (a word is 1 or 2 bytes)
  if ((len & (wb - 1)) != 0 || len == 0 || t.get_streaming_width() < len) {
    t.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  if (cmd != tlm::TLM_READ_COMMAND && cmd != tlm::TLM_WRITE_COMMAND) {
    t.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  const size_t beats = len >> wb_shift;
  GatherExtension* gather = nullptr;
  t.get_extension(gather);
  if (gather) {
    if (gather->beats != beats || !gather->index) {
      t.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
      return;
    }
    const int64_t* ix = gather->index;
    int64_t lo = ix[0], hi = ix[0];
    for (size_t b = 1; b < beats; ++b) {
      lo = std::min(lo, ix[b]);
      hi = std::max(hi, ix[b]);
    }
    if (lo < 0 || uint64_t(hi) >= words_) {
      t.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
      return;
    }
    ++gathers_;
    unsigned char* mem = mem_;
    if (cmd == tlm::TLM_READ_COMMAND) {
      if (wb == 1)
        for (size_t b = 0; b < beats; ++b) data[b] = mem[ix[b]];
      else
        for (size_t b = 0; b < beats; ++b) std::memcpy(data + 2 * b, mem + 2 * ix[b], 2);
    } else {
      for (size_t b = 0; b < beats; ++b) std::memcpy(mem + wb * size_t(ix[b]), data + wb * b, wb);
    }
  } else {
    if ((addr & (wb - 1)) != 0 || (addr >> wb_shift) + beats > words_) {
      t.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
      return;
    }
    if (cmd == tlm::TLM_READ_COMMAND)
      std::memcpy(data, mem_ + addr, len);
    else
      std::memcpy(mem_ + addr, data, len);
  }
  if (cmd == tlm::TLM_READ_COMMAND) words_read_ += beats;
  // One access per T_m: the burst occupies the bank for `beats` memory cycles.
  if (beats != burst_beats_) {
    burst_beats_ = beats;
    burst_time_ = tm_ * double(beats);
  }
  delay += burst_time_;
  t.set_dmi_allowed(false);
  t.set_response_status(tlm::TLM_OK_RESPONSE);
}

unsigned int TlmBank::transport_dbg(tlm::tlm_generic_payload& t) {
  const uint64_t addr = t.get_address();
  const size_t bytes = words_ * size_t(wb_);
  if (addr >= bytes) return 0;
  const unsigned len = unsigned(std::min<uint64_t>(t.get_data_length(), bytes - addr));
  unsigned char* base = mem_ + addr;
  if (t.get_command() == tlm::TLM_READ_COMMAND)
    std::memcpy(t.get_data_ptr(), base, len);
  else if (t.get_command() == tlm::TLM_WRITE_COMMAND)
    std::memcpy(base, t.get_data_ptr(), len);
  else
    return 0;
  return len;
}

}  // namespace ppconv::hw
