// ppconv — the address generator (Fig. 9 "Address Gen", Fig. 3, equation 8) as a loosely-timed
// TLM-2.0 initiator (the tlm level).
//
// At frame start (TlmRegisters::frame_start) it waits the preamble, then, row after row of the
// stream (slices k = 0 .. EXT_K - 1, rows r = 0 .. EXT_J - 1, the cycle level's order), sends every
// bank one READ of the row's ROW_CYCLES words, the burst the cycle level's address generator spreads
// over ROW_CYCLES cycles: beat g of bank n reads the word the address unit (address_unit.h, the
// cycle level's datapath) gives its pipeline in cycle g. When those words are consecutive (the
// sheared i axis is storage x) the READ is a plain burst; otherwise it carries them in a
// GatherExtension. The banks run in parallel: a row ends when the slowest is done.
//
// The row, in stream order (word m = g N_p + p, as the pipelines see it), then goes to the
// convolution block as one WRITE at byte address (k EXT_J + r) EXT_I 2. Timing is annotated and
// kept by a tlm_quantumkeeper (global quantum: one slice): frame_start's cycle and the preamble,
// then ROW_CYCLES T_m a row from the banks, then the drain the convolution block annotates on the
// frame's last row (core_timing.h). frame_end() is the simulated end of the frame.
#pragma once
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "modules/address_unit.h"
#include "modules/core_params.h"
#include "modules/register_file.h"
#include "modules/tlm_bank.h"
#include "modules/tlm_registers.h"

namespace ppconv::hw {

class TlmAddressGenerator : public sc_core::sc_module {
 public:
  using Socket = tlm_utils::simple_initiator_socket<TlmAddressGenerator>;
  std::vector<std::unique_ptr<Socket>> bank;  // by physical bank
  Socket rows{"rows"};                        // the row stream, to the convolution block

  // word_bytes: the banks' word width (TlmBank::word_bytes_for the volume's voxel bits).
  TlmAddressGenerator(sc_core::sc_module_name name, const CoreParams& params, const RegisterFile& regs,
                      const sc_core::sc_event& frame_start, const sc_core::sc_time& memory_cycle, int word_bytes);
  std::function<void()> on_frame_start;  // the convolution block takes the frame's registers

  sc_core::sc_time frame_end() const { return frame_end_; }
  const sc_core::sc_event& frame_done() const { return done_event_; }
  bool done() const { return done_; }
  long read_cycles() const { return read_cycles_; }  // annotated bank occupancy, in T_m
  long preamble_cycles() const { return preamble_; }
  uint64_t bank_transactions() const { return bank_transactions_; }
  uint64_t row_transactions() const { return row_transactions_; }
  uint64_t gather_transactions() const { return gather_transactions_; }
  uint64_t syncs() const { return syncs_; }
  sc_core::sc_time quantum() const { return quantum_; }

 private:
  void run();
  void frame();
  const CoreParams& P_;
  const RegisterFile& regs_;
  const sc_core::sc_event& start_;
  sc_core::sc_time tm_, quantum_;
  int wb_;
  AddressUnit unit_;
  sc_core::sc_event done_event_;
  sc_core::sc_time frame_end_ = sc_core::SC_ZERO_TIME;
  bool done_ = false;
  long read_cycles_ = 0, preamble_ = 0;
  uint64_t bank_transactions_ = 0, row_transactions_ = 0, gather_transactions_ = 0, syncs_ = 0;
};

}  // namespace ppconv::hw
