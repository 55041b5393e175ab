#include "modules/tlm_initiator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace ppconv::arch {

RowAddress::RowAddress(const Geometry& g) : g_(g), row_(g), pipe_of_(size_t(g.Np)) {
  for (int n = 0; n < g.Np; ++n) pipe_of_[size_t(n)] = g.bank_of_pipe(n);  // the mapping is its own inverse
  for (int b = 0; b < 31; ++b)
    if (g.Np == 1 << b) np_shift_ = b;
}

void RowAddress::row(int r, int k) { row_.start(r, k); }

bool RowAddress::indices(int n, int64_t* index) const {
  const int V = g_.V, Np = g_.Np, Q = g_.cycles_per_row, d = g_.d;
  // Beat b: virtual vi = (b N_p + p - rot) mod V, real ri (= vi, or V - 1 - vi), skew index
  // s = (ri + rj + zk) mod V of bank n, word q = s / N_p. Along the row ri steps by d N_p and q
  // by d, both modulo the row (N_p divides V), so the index q + base + ci ri is linear in b with
  // step d (1 + ci N_p) but for two wraps: q's (by -d Q) and ri's (by -d ci V).
  const int vi = row_.vi(pipe_of_[size_t(n)]);
  const int ri = d > 0 ? vi : V - 1 - vi;
  int s = ri + row_.c();  // < 2V
  if (s >= V) s -= V;
  const int q = div_np(s);
  const long ci = row_.ci();
  int64_t v = q + row_.base() + ci * ri;
  index[0] = v;
  // consecutive words: step 1 (d > 0, ci = 0: i is storage x, whose index has no ri term) and
  // no wrap of q inside the row (q starts at 0)
  if (Q == 1 || (d > 0 && ci == 0 && q == 0)) return true;
  const int64_t step = d * (1 + ci * Np);
  // first beats past each wrap
  const int bq = d > 0 ? Q - q : q + 1;
  const int br = d > 0 ? div_np(V - ri + Np - 1) : div_np(ri) + 1;
  const int64_t jq = -int64_t(d) * Q, jr = -int64_t(d) * ci * V;
  const int b1 = std::min(std::min(bq, br), Q), b2 = std::min(std::max(bq, br), Q);
  for (int b = 1; b < b1; ++b) index[b] = v + b * step;
  v += b1 == bq ? jq : 0;
  v += b1 == br ? jr : 0;
  for (int b = b1; b < b2; ++b) index[b] = v + b * step;
  v += b2 == bq && b1 != bq ? jq : 0;
  v += b2 == br && b1 != br ? jr : 0;
  for (int b = b2; b < Q; ++b) index[b] = v + b * step;
  return false;
}

void tlm_row_indices(const Geometry& g, int r, int k, int n, int64_t* index) {
  RowAddress a(g);
  a.row(r, k);
  if (a.indices(n, index))
    for (int b = 1; b < g.cycles_per_row; ++b) index[b] = index[0] + b;
}

TlmAddressGenerator::TlmAddressGenerator(sc_core::sc_module_name name, const Geometry& g,
                                         const sc_core::sc_time& memory_cycle, const sc_core::sc_time& quantum,
                                         int word_bytes)
    : sc_module(name), geo_(g), tm_(memory_cycle), quantum_(quantum), wb_(word_bytes == 1 ? 1 : 2) {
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

  const size_t np = static_cast<size_t>(Np), nb = static_cast<size_t>(beats);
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
    pipe_of[size_t(n)] = g.bank_of_pipe(n);
  }
  std::vector<uint16_t> row(static_cast<size_t>(V));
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

  RowAddress address(g);
  sc_core::sc_time reading = sc_core::SC_ZERO_TIME;  // the banks' annotations: whole T_m each
  for (int k = 0; k < V; ++k)
    for (int r = 0; r < V; ++r) {
      address.row(r, k);
      const sc_core::sc_time issue = qk.get_local_time();
      sc_core::sc_time done = issue;
      for (int n = 0; n < Np; ++n) {
        auto& t = rd[size_t(n)];
        int64_t* ix = index[size_t(n)].data();
        if (address.indices(n, ix)) {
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
  read_cycles_ = std::lround(reading / tm_);
  // The drain: wait until the last sample has been composited.
  qk.set(end - sc_core::sc_time_stamp());
  qk.sync();
  ++syncs_;
  frame_end_ = sc_core::sc_time_stamp();
  done_ = true;
}

}  // namespace ppconv::arch
