#include "modules/tlm_registers.h"

#include <algorithm>
#include <cstring>

namespace ppconv::hw {

TlmRegisters::TlmRegisters(sc_core::sc_module_name name, RegisterFile& regs, const sc_core::sc_time& memory_cycle)
    : sc_module(name), socket("socket"), regs_(regs), tm_(memory_cycle) {
  socket.register_b_transport(this, &TlmRegisters::b_transport);
}

void TlmRegisters::b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay) {
  if (t.get_command() != tlm::TLM_WRITE_COMMAND) {
    t.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  if (t.get_data_length() != 8 || t.get_byte_enable_ptr() || t.get_address() % 8 != 0) {
    t.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  delay += tm_;  // one write a cycle
  if (t.get_address() == kFrameStartAddress) {
    frame_start.notify(delay);
    t.set_response_status(tlm::TLM_OK_RESPONSE);
    return;
  }
  uint64_t data;
  std::memcpy(&data, t.get_data_ptr(), 8);
  ++writes_;
  t.set_response_status(regs_.write(uint32_t(t.get_address() / 8), data) ? tlm::TLM_OK_RESPONSE
                                                                            : tlm::TLM_ADDRESS_ERROR_RESPONSE);
}

TlmBaseplane::TlmBaseplane(sc_core::sc_module_name name, size_t words) : sc_module(name), socket("socket"), mem_(words) {
  socket.register_get_direct_mem_ptr(this, &TlmBaseplane::get_direct_mem_ptr);
  socket.register_b_transport(this, &TlmBaseplane::b_transport);
}

void TlmBaseplane::clear(int w, int h) {
  w_ = w;
  h_ = h;
  std::fill(mem_.begin(), mem_.begin() + std::min(mem_.size(), size_t(w) * size_t(h)), Accum{});
}

bool TlmBaseplane::get_direct_mem_ptr(tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
  dmi.set_dmi_ptr(reinterpret_cast<unsigned char*>(mem_.data()));
  dmi.set_start_address(0);
  dmi.set_end_address(mem_.size() * sizeof(Accum) - 1);
  dmi.allow_read_write();
  return true;
}

void TlmBaseplane::b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time&) {
  const uint64_t a = t.get_address(), n = t.get_data_length(), bytes = mem_.size() * sizeof(Accum);
  if (a + n > bytes) {
    t.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  unsigned char* base = reinterpret_cast<unsigned char*>(mem_.data()) + a;
  if (t.is_read()) std::memcpy(t.get_data_ptr(), base, n);
  else std::memcpy(base, t.get_data_ptr(), n);
  t.set_dmi_allowed(true);
  t.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace ppconv::hw
