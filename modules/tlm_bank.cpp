#include "modules/tlm_bank.h"

#include <algorithm>
#include <cstring>

namespace ppconv::arch {

TlmBank::TlmBank(sc_core::sc_module_name name, int bank, const Geometry& g, const sc_core::sc_time& memory_cycle)
    : sc_module(name), socket("socket"), n_(bank), tm_(memory_cycle), mem_(size_t(g.read_cycles()), 0) {
  socket.register_b_transport(this, &TlmBank::b_transport);
  socket.register_transport_dbg(this, &TlmBank::transport_dbg);
}

std::vector<std::vector<uint16_t>> TlmBank::skewed_images(const Geometry& g, const Volume& vol) {
  std::vector<std::vector<uint16_t>> img(size_t(g.Np), std::vector<uint16_t>(size_t(g.read_cycles()), 0));
  int xyz[3];
  for (int z = 0; z < vol.dims[2]; ++z)
    for (int y = 0; y < vol.dims[1]; ++y)
      for (int x = 0; x < vol.dims[0]; ++x) {
        xyz[0] = x;
        xyz[1] = y;
        xyz[2] = z;
        img[size_t(g.bank_of(xyz))][size_t(g.index_of(xyz))] = vol.at(x, y, z);
      }
  return img;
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
  if (len % 2 != 0 || len == 0 || t.get_streaming_width() < len) {
    t.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  if (cmd != tlm::TLM_READ_COMMAND && cmd != tlm::TLM_WRITE_COMMAND) {
    t.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  const size_t beats = len / 2;
  GatherExtension* gather = nullptr;
  t.get_extension(gather);
  if (gather) {
    if (gather->beats != beats || !gather->index) {
      t.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
      return;
    }
    for (size_t b = 0; b < beats; ++b)
      if (gather->index[b] < 0 || size_t(gather->index[b]) >= mem_.size()) {
        t.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
      }
    ++gathers_;
    if (cmd == tlm::TLM_READ_COMMAND)
      for (size_t b = 0; b < beats; ++b) std::memcpy(data + 2 * b, &mem_[size_t(gather->index[b])], 2);
    else
      for (size_t b = 0; b < beats; ++b) std::memcpy(&mem_[size_t(gather->index[b])], data + 2 * b, 2);
  } else {
    if (addr % 2 != 0 || addr / 2 + beats > mem_.size()) {
      t.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
      return;
    }
    if (cmd == tlm::TLM_READ_COMMAND)
      std::memcpy(data, &mem_[size_t(addr / 2)], len);
    else
      std::memcpy(&mem_[size_t(addr / 2)], data, len);
  }
  if (cmd == tlm::TLM_READ_COMMAND) words_read_ += beats;
  // One access per T_m: the burst occupies the bank for `beats` memory cycles.
  delay += tm_ * double(beats);
  t.set_dmi_allowed(false);
  t.set_response_status(tlm::TLM_OK_RESPONSE);
}

unsigned int TlmBank::transport_dbg(tlm::tlm_generic_payload& t) {
  const uint64_t addr = t.get_address();
  const size_t bytes = mem_.size() * 2;
  if (addr >= bytes) return 0;
  const unsigned len = unsigned(std::min<uint64_t>(t.get_data_length(), bytes - addr));
  unsigned char* base = reinterpret_cast<unsigned char*>(mem_.data()) + addr;
  if (t.get_command() == tlm::TLM_READ_COMMAND)
    std::memcpy(t.get_data_ptr(), base, len);
  else if (t.get_command() == tlm::TLM_WRITE_COMMAND)
    std::memcpy(base, t.get_data_ptr(), len);
  else
    return 0;
  return len;
}

}  // namespace ppconv::arch
