// ppconv — the address generator (Fig. 9 "Address Gen", Fig. 3, equation 8) as a loosely-timed
// TLM-2.0 initiator (the tlm level, SPEC section 4).
//
// Transaction granularity is one row: for each row (r, k) of the stream (slices k = 0 .. V-1,
// rows r = 0 .. V-1, the cycle level's order and virtual coordinates, arch.h) it sends every bank
// one generic-payload READ of the row's V/N_p words (of the banks' width), the burst the cycle level's address
// generator spreads over V/N_p cycles: beat g of bank n reads the word of skew index
// m = g N_p + p (p = the bank's virtual pipeline), i.e. voxel i = (m - rot(r, k)) mod V, at the
// bank index of equation 11 (Geometry::index_of of its storage coordinates). When those indices
// are consecutive (the sheared i axis is storage x) the READ is a plain burst; otherwise it
// carries the beats' indices in a GatherExtension. The N_p banks run in parallel: every bank's
// READ of a row starts at the same local time, the row ends when the slowest is done.
//
// The row, in stream order (word m = g N_p + p, as the pipelines see it), then goes to the
// convolution block as one WRITE at byte address ((k V + r) V) * 2, its data available
// TlmBank::kAccessLatency after the last request.
//
// Timing is annotated and kept by a tlm_quantumkeeper (global quantum: one slice by default):
// the preamble (-off_vk slices and -off_v rows of requests without reads, as the cycle level's),
// then V/N_p T_m per row from the banks, then the drain the convolution block annotates on the
// frame's last row. frame_end() is the simulated end of the frame: the cycle estimate.
#pragma once
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <memory>
#include <string>
#include <vector>

#include "modules/address_generator.h"
#include "modules/arch.h"
#include "modules/tlm_bank.h"

namespace ppconv::arch {

// The bank indices of row (r, k) for physical bank n, beat g = 0 .. V/N_p - 1: equation 11 of the
// storage coordinates of virtual voxel ((g N_p + p - rot(r, k)) mod V, r, k), computed
// as runs of a linear function of g (the same value as Geometry::index_of(Geometry::storage(...))).
// row() once per row, then indices() for each bank: true when the indices are consecutive, and
// then only index[0] is written (the burst is plain); otherwise all V/N_p (a gather).
class RowAddress {
 public:
  explicit RowAddress(const Geometry& g);
  void row(int r, int k);
  bool indices(int n, int64_t* index) const;

 private:
  const Geometry& g_;
  StreamRow row_;  // the row's terms of equation 11, as the cycle level's address generator has them
  std::vector<int> pipe_of_;
  int np_shift_ = -1;  // log2 N_p when N_p is a power of 2: x / N_p as a shift
  int div_np(int x) const { return np_shift_ >= 0 ? x >> np_shift_ : x / g_.Np; }
};

// The same, for one row and bank (tests).
void tlm_row_indices(const Geometry& g, int r, int k, int n, int64_t* index);

class TlmAddressGenerator : public sc_core::sc_module {
 public:
  using Socket = tlm_utils::simple_initiator_socket<TlmAddressGenerator>;
  std::vector<std::unique_ptr<Socket>> bank;  // by physical bank
  Socket rows{"rows"};                        // the row stream, to the convolution block

  // word_bytes: the banks' word width (TlmBank::word_bytes_for the volume's voxel bits).
  TlmAddressGenerator(sc_core::sc_module_name name, const Geometry& g, const sc_core::sc_time& memory_cycle,
                      const sc_core::sc_time& quantum, int word_bytes = 2);

  sc_core::sc_time frame_end() const { return frame_end_; }
  bool done() const { return done_; }
  long read_cycles() const { return read_cycles_; }  // annotated bank occupancy, in T_m
  long preamble_cycles() const { return preamble_; }
  uint64_t bank_transactions() const { return bank_transactions_; }
  uint64_t row_transactions() const { return row_transactions_; }
  uint64_t gather_transactions() const { return gather_transactions_; }
  uint64_t syncs() const { return syncs_; }
  const sc_core::sc_time& quantum() const { return quantum_; }

 private:
  void run();
  const Geometry& geo_;
  sc_core::sc_time tm_, quantum_;
  int wb_;
  sc_core::sc_time frame_end_ = sc_core::SC_ZERO_TIME;
  bool done_ = false;
  long read_cycles_ = 0, preamble_ = 0;
  uint64_t bank_transactions_ = 0, row_transactions_ = 0, gather_transactions_ = 0, syncs_ = 0;
};

}  // namespace ppconv::arch
