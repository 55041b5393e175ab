// ppconv — the tlm level's top: the core's register file behind a TLM target (the register port),
// the N_p skewed memory banks as TLM-2.0 targets, the address generator as the initiator of the
// row stream, the convolution block (the pipelines, the deskew and the rendering pipelines) as its
// target, and the base-plane memory; loosely timed. A testbench host writes the registers and
// starts frames through `registers.socket`.
//
// The frame's cycle estimate is the annotated time at its end: one T_m per register write, one for
// frame_start, the preamble, the banks' ROW_CYCLES per row, and the drain (core_timing.h).
#pragma once
#include <systemc>
#include <tlm>

#include <memory>
#include <vector>

#include "modules/core_params.h"
#include "modules/register_file.h"
#include "modules/tlm_bank.h"
#include "modules/tlm_convolution.h"
#include "modules/tlm_initiator.h"
#include "modules/tlm_registers.h"

namespace ppconv::hw {

struct TlmTopOptions {
  int threads = 0;  // host threads of the convolution block's arithmetic: 1, 2, 0 = TlmConvolution's choice
  bool timing_only = false;  // the convolution block times the rows but computes nothing
};

class TlmTop : public sc_core::sc_module {
 public:
  // bank_words: each bank's words; base_words: the base plane's pixels; word_bytes: the banks'.
  TlmTop(sc_core::sc_module_name name, const CoreParams& params, size_t bank_words, size_t base_words,
         const sc_core::sc_time& memory_cycle, int word_bytes, const TlmTopOptions& opt = {});

  CoreParams params;
  RegisterFile regs;
  sc_core::sc_time memory_cycle;
  int word_bytes = 2;
  HostArena arena;  // the banks' words and the convolution block's buffers
  TlmRegisters registers;
  sc_core::sc_vector<TlmBank> bank{"bank"};
  TlmBaseplane baseplane;
  std::unique_ptr<TlmAddressGenerator> address_generator;
  std::unique_ptr<TlmConvolution> convolution;

  // The host's backdoor to a bank (debug transport, untimed): a slice of words, or one word (a
  // value wider than the bank's word is truncated to it).
  void write_words(int bank_n, size_t index, const uint16_t* words, size_t n);
  uint16_t peek(int bank_n, long index);
  void poke(int bank_n, long index, uint16_t value);
  uint64_t loaded_bytes() const { return loaded_bytes_; }

 private:
  void debug(int bank_n, size_t index, tlm::tlm_command cmd, unsigned char* b, size_t n, const char* what);
  uint64_t loaded_bytes_ = 0;
};

}  // namespace ppconv::hw
