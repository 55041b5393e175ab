// ppconv — the tlm level (SPEC section 4): the architecture's blocks as loosely-timed TLM-2.0
// (modules/tlm_top.h: the N_p skewed banks as targets, the address generator as initiator, one
// transaction per row and bank), bit-exact values, annotated timing. Its cycle estimate is the
// sum of the annotated delays, V^3/N_p + L; the report sets it beside the cycle level's count
// V^3/N_p + preamble + 3 + sum over the i, j, k groups of A + (M - 1)(1 + period) + 1.
// SystemC elaborates once per process: call run_tlm_level once per process.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "golden/image.h"
#include "levels/job.h"

namespace ppconv {

struct TlmOptions {
  double quantum_cycles = 0;  // global quantum in T_m; 0: one slice (V^2/N_p cycles)
  // Host threads of the convolution block's arithmetic (the SystemC thread and a worker): 1 or
  // 2; 0: 2 when the host has two cores and the frame at least 2^21 slots (about 128^3). The
  // image and every count are the same either way.
  int threads = 0;
  // Fault injection through a bank target's debug transport, after the host's load (the test
  // that the data really come from the banks).
  struct Poke {
    int bank = 0;
    long index = 0;
    uint16_t value = 0;
  };
  std::vector<Poke> pokes;
};

struct TlmResult {
  Image baseplane;
  uint64_t samples = 0;
  long cycles_estimate = 0;  // simulated end of the frame / T_m: the sum of the annotated delays
  long reads = 0;            // read cycles annotated by the banks: V^3/N_p
  double wall_s = 0;         // elaboration (with the host's load) + simulation
  double elaborate_s = 0, simulate_s = 0;
  uint64_t sc_errors = 0, sc_warnings = 0;
  uint64_t transactions = 0;  // b_transport calls: bank READs + row WRITEs
  // details
  long preamble = 0;         // cycles of the preamble (requests without reads)
  long latency = 0;          // cycles_estimate - reads: the estimated fixed latency L
  long latency_derived = 0;  // L from Geometry: preamble + 3 + sum of the groups' latencies
  uint64_t bank_transactions = 0, row_transactions = 0, gather_transactions = 0, syncs = 0;
  uint64_t words_read = 0;    // every bank's words, V^3 a frame
  uint64_t bank_words = 0;    // V^3/N_p per bank
  uint64_t loaded_bytes = 0;  // the host's load over the debug ports
  double quantum_ns = 0;
  int threads = 1;  // host threads the convolution block used
  double memory_cycle_ns = 0;
  bool frame_done = false;
  std::string failure;  // a TLM error response or an unfinished frame
};

TlmResult run_tlm_level(const Prepared& p, const TlmOptions& opt = {});

struct RenderRun;
// The tlm level for the front door (levels.h), cross-checked against golden-fixed.
RenderRun tlm_render_run(const Prepared& p);

}  // namespace ppconv
