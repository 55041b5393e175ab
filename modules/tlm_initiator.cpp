#include "modules/tlm_initiator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ppconv::arch {

void tlm_row_indices(const Geometry& g, int r, int k, int n, int64_t* index) {
  const int V = g.V, Np = g.Np;
  const long coef[3] = {0, long(V / Np), long(V) * V / Np};  // weights of storage x, y, z in equation 11
  const int p = g.bank_of_pipe(n);  // the mapping is its own inverse
  const int rj = g.real(r);
  const int zk = g.mirror_k ? mod(long(g.N[kK]) - 1 - k, V) : k;
  const long base = coef[g.axis_obj[kJ]] * rj + coef[g.axis_obj[kK]] * zk;
  const long ci = coef[g.axis_obj[kI]];
  const int c = rj + zk;  // in [0, 2V)
  const int rot = g.rot(r, k);
  const int beats = g.cycles_per_row;
  for (int b = 0; b < beats; ++b) {
    int vi = b * Np + p - rot;
    if (vi < 0) vi += V;
    const int ri = g.d > 0 ? vi : V - 1 - vi;
    int s = ri + c;  // (x + y + z), in [0, 3V)
    while (s >= V) s -= V;
    index[b] = s / Np + base + ci * ri;
  }
}

TlmAddressGenerator::TlmAddressGenerator(sc_core::sc_module_name name, const Geometry& g,
                                         const sc_core::sc_time& memory_cycle, const sc_core::sc_time& quantum)
    : sc_module(name), geo_(g), tm_(memory_cycle), quantum_(quantum) {
  for (int n = 0; n < g.Np; ++n) bank.push_back(std::make_unique<Socket>(("bank_" + std::to_string(n)).c_str()));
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
  const Geometry& g = geo_;
  const int V = g.V, Np = g.Np, beats = g.cycles_per_row;
  tlm::tlm_global_quantum::instance().set(quantum_);
  tlm_utils::tlm_quantumkeeper qk;
  qk.reset();

  std::vector<std::vector<int64_t>> index(size_t(Np), std::vector<int64_t>(size_t(beats)));
  std::vector<std::vector<uint16_t>> data(size_t(Np), std::vector<uint16_t>(size_t(beats)));
  std::vector<GatherExtension> gather(size_t(Np));
  std::vector<tlm::tlm_generic_payload> rd(size_t(Np));
  std::vector<int> pipe_of(size_t(Np));
  for (int n = 0; n < Np; ++n) {
    auto& t = rd[size_t(n)];
    t.set_command(tlm::TLM_READ_COMMAND);
    t.set_data_ptr(reinterpret_cast<unsigned char*>(data[size_t(n)].data()));
    t.set_data_length(unsigned(2 * beats));
    t.set_streaming_width(unsigned(2 * beats));
    t.set_byte_enable_ptr(nullptr);
    gather[size_t(n)].index = index[size_t(n)].data();
    gather[size_t(n)].beats = size_t(beats);
    pipe_of[size_t(n)] = g.bank_of_pipe(n);
  }
  std::vector<uint16_t> row(size_t(V));
  tlm::tlm_generic_payload wr;
  wr.set_command(tlm::TLM_WRITE_COMMAND);
  wr.set_data_ptr(reinterpret_cast<unsigned char*>(row.data()));
  wr.set_data_length(unsigned(2 * V));
  wr.set_streaming_width(unsigned(2 * V));
  wr.set_byte_enable_ptr(nullptr);

  // The preamble: requests without reads, while the chains of the first slots start.
  preamble_ = g.preamble_cycles();
  qk.inc(tm_ * double(preamble_));
  sc_core::sc_time end = sc_core::SC_ZERO_TIME;  // absolute: the frame's last composited sample
  const sc_core::sc_time access = tm_ * double(TlmBank::kAccessLatency);

  for (int k = 0; k < V; ++k)
    for (int r = 0; r < V; ++r) {
      const sc_core::sc_time issue = qk.get_local_time();
      sc_core::sc_time done = issue;
      for (int n = 0; n < Np; ++n) {
        auto& t = rd[size_t(n)];
        int64_t* ix = index[size_t(n)].data();
        tlm_row_indices(g, r, k, n, ix);
        bool contiguous = true;
        for (int b = 1; b < beats && contiguous; ++b) contiguous = ix[b] == ix[0] + b;
        if (contiguous) {
          t.clear_extension(&gather[size_t(n)]);
          t.set_address(uint64_t(ix[0]) * 2);
        } else {
          t.set_extension(&gather[size_t(n)]);
          t.set_address(uint64_t(ix[0]) * 2);
          ++gather_transactions_;
        }
        t.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        sc_core::sc_time d = issue;  // the banks run in parallel
        (*bank[size_t(n)])->b_transport(t, d);
        ++bank_transactions_;
        check_response(t, "READ", k, r, n);
        done = std::max(done, d);
      }
      read_cycles_ += std::lround((done - issue) / tm_);
      // The pipelines' view of the row: word m = g N_p + p from the bank of virtual pipeline p.
      for (int n = 0; n < Np; ++n) {
        const uint16_t* src = data[size_t(n)].data();
        uint16_t* dst = row.data() + pipe_of[size_t(n)];
        for (int b = 0; b < beats; ++b) dst[size_t(b) * Np] = src[b];
      }
      wr.set_address((uint64_t(k) * V + r) * uint64_t(V) * 2);
      wr.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
      sc_core::sc_time d = done + access;  // the row's last word leaves its bank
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
  for (auto& t : rd) t.clear_extension(&gather[size_t(&t - rd.data())]);
  // The drain: wait until the last sample has been composited.
  qk.set(end - sc_core::sc_time_stamp());
  qk.sync();
  ++syncs_;
  frame_end_ = sc_core::sc_time_stamp();
  done_ = true;
}

}  // namespace ppconv::arch
