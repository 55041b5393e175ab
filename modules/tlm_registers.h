// ppconv — the tlm level's register port and base-plane memory as TLM-2.0 targets.
//
// TlmRegisters wraps the core's register file: a WRITE of 8 bytes at byte address 8 * reg_addr is
// one register write (reg_we_i, reg_addr_i, reg_wdata_i at the cycle level), one T_m; a WRITE at
// kFrameStartAddress is frame_start_i: the frame starts at the transaction's annotated time.
//
// TlmBaseplane is the base-plane memory: the accumulators of w x h pixels, which the convolution
// block composites into through a direct memory pointer (DMI), as the rendering pipelines'
// read-modify-writes would; the host reads the image through the debug transport.
#pragma once
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include <vector>

#include "modules/register_file.h"
#include "modules/sc_types.h"

namespace ppconv::hw {

constexpr uint64_t kFrameStartAddress = 0xFFFFFFF8ull;

class TlmRegisters : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<TlmRegisters> socket;
  TlmRegisters(sc_core::sc_module_name name, RegisterFile& regs, const sc_core::sc_time& memory_cycle);
  // The frame start: notified at the annotated time of the frame_start write.
  sc_core::sc_event frame_start;
  uint64_t writes() const { return writes_; }

 private:
  void b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay);
  RegisterFile& regs_;
  sc_core::sc_time tm_;
  uint64_t writes_ = 0;
};

class TlmBaseplane : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<TlmBaseplane> socket;
  TlmBaseplane(sc_core::sc_module_name name, size_t words);
  void clear(int w, int h);
  Accum* data() { return mem_.data(); }  // the DMI region
  int width() const { return w_; }
  int height() const { return h_; }
  const Accum& at(int u, int w) const { return mem_[size_t(w) * size_t(w_) + size_t(u)]; }

 private:
  bool get_direct_mem_ptr(tlm::tlm_generic_payload& t, tlm::tlm_dmi& dmi);
  void b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay);
  std::vector<Accum> mem_;
  int w_ = 0, h_ = 0;
};

}  // namespace ppconv::hw
