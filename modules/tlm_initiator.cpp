#include "modules/tlm_initiator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "modules/core_timing.h"

namespace ppconv::hw {

TlmAddressGenerator::TlmAddressGenerator(sc_core::sc_module_name name, const CoreParams& params,
                                         const RegisterFile& regs, const sc_core::sc_event& frame_start,
                                         const sc_core::sc_time& memory_cycle, int word_bytes)
    : sc_module(name), P_(params), regs_(regs), start_(frame_start), tm_(memory_cycle), wb_(word_bytes == 1 ? 1 : 2),
      unit_(params) {
  for (int n = 0; n < params.Np; ++n) bank.push_back(std::make_unique<Socket>(("bank_" + std::to_string(n)).c_str()));
  SC_HAS_PROCESS(TlmAddressGenerator);
  SC_THREAD(run);
}

namespace {

void check_response(const tlm::tlm_generic_payload& t, const char* what, int k, int r, int n) {
  if (!t.is_response_error()) return;
  std::ostringstream os;
  os << what << " of row " << r << " slice " << k;
  if (n >= 0) os << " bank " << n;
  os << ": " << t.get_response_string();
  SC_REPORT_ERROR("ppconv/tlm/address_generator", os.str().c_str());
}

}  // namespace

void TlmAddressGenerator::run() {
  for (;;) {
    wait(start_);
    frame();
  }
}

void TlmAddressGenerator::frame() {
  const int Np = P_.Np;
  const int ext_i = int(regs_.get(EXT_I)), ext_j = int(regs_.get(EXT_J)), ext_k = int(regs_.get(EXT_K));
  const int beats = int(regs_.get(ROW_CYCLES));
  done_ = false;
  if (on_frame_start) on_frame_start();
  quantum_ = tm_ * double(regs_.get(SLICE_CYCLES));
  tlm::tlm_global_quantum::instance().set(quantum_);
  tlm_utils::tlm_quantumkeeper qk;
  qk.reset();
  unit_.start_frame(regs_);

  const size_t np = size_t(Np), nb = size_t(beats);
  std::vector<std::vector<int64_t>> index(np, std::vector<int64_t>(nb));
  const unsigned wb = unsigned(wb_);
  std::vector<std::vector<unsigned char>> data(np, std::vector<unsigned char>(nb * wb));
  std::vector<GatherExtension> gather(np);
  std::vector<tlm::tlm_generic_payload> rd(np);
  std::vector<int> pipe_of(np);
  // The gather extensions belong to this thread, not to the payloads: detach them before the
  // payloads go, however the loop ends (a payload frees the extensions it still holds).
  struct Detach {
    std::vector<tlm::tlm_generic_payload>& rd;
    std::vector<GatherExtension>& gather;
    ~Detach() {
      for (size_t n = 0; n < rd.size(); ++n) rd[n].clear_extension(&gather[n]);
    }
  } detach{rd, gather};
  for (int n = 0; n < Np; ++n) {
    auto& t = rd[size_t(n)];
    t.set_command(tlm::TLM_READ_COMMAND);
    t.set_data_ptr(data[size_t(n)].data());
    t.set_data_length(unsigned(beats) * wb);
    t.set_streaming_width(unsigned(beats) * wb);
    t.set_byte_enable_ptr(nullptr);
    gather[size_t(n)].index = index[size_t(n)].data();
    gather[size_t(n)].beats = size_t(beats);
    pipe_of[size_t(n)] = unit_.bank_of_pipe(n);  // the mapping is its own inverse
  }
  std::vector<uint16_t> row(static_cast<size_t>(ext_i));
  tlm::tlm_generic_payload wr;
  wr.set_command(tlm::TLM_WRITE_COMMAND);
  wr.set_data_ptr(reinterpret_cast<unsigned char*>(row.data()));
  wr.set_data_length(unsigned(2 * ext_i));
  wr.set_streaming_width(unsigned(2 * ext_i));
  wr.set_byte_enable_ptr(nullptr);

  // frame_start's cycle and the preamble: requests without reads, while the first chains start
  preamble_ = long(regs_.get(PREAMBLE));
  qk.inc(tm_ * double(kFrameStart + preamble_));
  sc_core::sc_time end = sc_core::SC_ZERO_TIME;  // absolute: the frame's last composited sample
  sc_core::sc_time reading = sc_core::SC_ZERO_TIME;  // the banks' annotations: whole T_m each
  for (int k = 0; k < ext_k; ++k)
    for (int r = 0; r < ext_j; ++r) {
      // the row's words, cycle by cycle as the cycle level's address generator forms them
      unit_.row_start();
      for (int g = 0; g < beats; ++g) {
        for (int p = 0; p < Np; ++p) index[size_t(unit_.bank_of_pipe(p))][size_t(g)] = unit_.word(p);
        unit_.step();
      }
      unit_.end_row(r + 1 == ext_j);
      const sc_core::sc_time issue = qk.get_local_time();
      sc_core::sc_time done = issue;
      for (int n = 0; n < Np; ++n) {
        auto& t = rd[size_t(n)];
        const int64_t* ix = index[size_t(n)].data();
        bool plain = true;
        for (int g = 1; g < beats && plain; ++g) plain = ix[g] == ix[0] + g;
        if (plain) {
          t.clear_extension(&gather[size_t(n)]);
        } else {
          t.set_extension(&gather[size_t(n)]);
          ++gather_transactions_;
        }
        t.set_address(uint64_t(ix[0]) * wb);
        t.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        sc_core::sc_time d = issue;  // the banks run in parallel
        (*bank[size_t(n)])->b_transport(t, d);
        ++bank_transactions_;
        check_response(t, "READ", k, r, n);
        done = std::max(done, d);
      }
      reading += done - issue;
      // The pipelines' view of the row: word m = g N_p + p from the bank of virtual pipeline p.
      for (int n = 0; n < Np; ++n) {
        const unsigned char* src = data[size_t(n)].data();
        uint16_t* dst = row.data() + pipe_of[size_t(n)];
        if (wb == 1) {
          for (int b = 0; b < beats; ++b) dst[size_t(b) * Np] = src[b];
        } else {
          for (int b = 0; b < beats; ++b) std::memcpy(&dst[size_t(b) * Np], src + 2 * b, 2);
        }
      }
      wr.set_address((uint64_t(k) * uint64_t(ext_j) + uint64_t(r)) * uint64_t(ext_i) * 2);
      wr.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
      sc_core::sc_time d = done;  // the row's last word is asked for (the drain counts the access)
      rows->b_transport(wr, d);
      ++row_transactions_;
      check_response(wr, "WRITE", k, r, -1);
      end = std::max(end, sc_core::sc_time_stamp() + d);
      qk.set(done);  // the next row is requested as this one's last beat is
      if (qk.need_sync()) {
        qk.sync();
        ++syncs_;
      }
    }
  read_cycles_ = std::lround(reading / tm_);
  // The drain: wait until the last sample has been composited.
  qk.set(end - sc_core::sc_time_stamp());
  qk.sync();
  ++syncs_;
  frame_end_ = sc_core::sc_time_stamp();
  done_ = true;
  done_event_.notify();
}

}  // namespace ppconv::hw
