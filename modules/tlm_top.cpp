#include "modules/tlm_top.h"

#include <cstring>

namespace ppconv::hw {

TlmTop::TlmTop(sc_core::sc_module_name name, const CoreParams& p, size_t bank_words, size_t base_words,
               const sc_core::sc_time& tm, int wb, const TlmTopOptions& opt)
    : sc_module(name),
      params(p),
      regs(params),
      memory_cycle(tm),
      word_bytes(wb == 1 ? 1 : 2),
      registers("registers", regs, tm),
      baseplane("baseplane", base_words) {
  const int Np = params.Np;
  unsigned char* words = arena.take(TlmBank::size_bytes(bank_words, word_bytes) * size_t(Np));  // one piece for all
  bank.init(size_t(Np), [&](const char* n, size_t i) {
    return new TlmBank(n, int(i), bank_words, tm, word_bytes, words + i * TlmBank::size_bytes(bank_words, word_bytes));
  });
  address_generator =
      std::make_unique<TlmAddressGenerator>("address_generator", params, regs, registers.frame_start, tm, word_bytes);
  convolution = std::make_unique<TlmConvolution>("convolution", params, regs, tm, arena, opt.threads);
  for (int n = 0; n < Np; ++n) address_generator->bank[size_t(n)]->bind(bank[size_t(n)].socket);
  address_generator->rows.bind(convolution->socket);
  convolution->baseplane.bind(baseplane.socket);
  convolution->set_timing_only(opt.timing_only);
  address_generator->on_frame_start = [this] {
    if (!convolution->timing_only()) baseplane.clear(int(regs.get(BASE_W)), int(regs.get(BASE_H)));
    convolution->start_frame();
    if (!convolution->frame_ok())
      SC_REPORT_ERROR("ppconv/tlm/top", "the convolution block cannot run the frame (WEIGHT_MODE, or no base-plane DMI)");
  };
}

void TlmTop::debug(int bank_n, size_t index, tlm::tlm_command cmd, unsigned char* b, size_t n, const char* what) {
  tlm::tlm_generic_payload t;
  t.set_command(cmd);
  t.set_address(uint64_t(index) * unsigned(word_bytes));
  t.set_data_ptr(b);
  t.set_data_length(unsigned(n * size_t(word_bytes)));
  t.set_streaming_width(unsigned(n * size_t(word_bytes)));
  if (bank.at(size_t(bank_n)).socket.get_base_export()->transport_dbg(t) != n * size_t(word_bytes))
    SC_REPORT_ERROR("ppconv/tlm/top", what);
  if (cmd == tlm::TLM_WRITE_COMMAND) loaded_bytes_ += n * size_t(word_bytes);
}

void TlmTop::write_words(int bank_n, size_t index, const uint16_t* w, size_t n) {
  std::vector<unsigned char> b(n * size_t(word_bytes));
  if (word_bytes == 1)
    for (size_t i = 0; i < n; ++i) b[i] = static_cast<unsigned char>(w[i]);
  else
    std::memcpy(b.data(), w, 2 * n);
  debug(bank_n, index, tlm::TLM_WRITE_COMMAND, b.data(), n, "the host's load of a bank was short");
}

uint16_t TlmTop::peek(int bank_n, long index) {
  unsigned char b[2] = {0, 0};
  debug(bank_n, size_t(index), tlm::TLM_READ_COMMAND, b, 1, "peek out of range");
  uint16_t v = b[0];
  if (word_bytes != 1) std::memcpy(&v, b, 2);
  return v;
}

void TlmTop::poke(int bank_n, long index, uint16_t value) {
  unsigned char b[2];
  if (word_bytes == 1)
    b[0] = static_cast<unsigned char>(value);
  else
    std::memcpy(b, &value, 2);
  debug(bank_n, size_t(index), tlm::TLM_WRITE_COMMAND, b, 1, "poke out of range");
}

}  // namespace ppconv::hw
