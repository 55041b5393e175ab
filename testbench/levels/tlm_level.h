// ppconv — the tlm level: the architecture's blocks as loosely-timed TLM-2.0 (modules/tlm_top.h:
// the register file behind a target, the N_p skewed banks as targets, the address generator as
// initiator, one transaction per row and bank), bit-exact values, annotated timing. A host writes
// the driver's registers through the register target (one T_m each) and starts the frame; the
// frame's cycle estimate is the annotated time at its end (modules/core_timing.h), which the tests
// compare with the cycle level's measured count. SystemC elaborates once per process: call
// run_tlm_level once per process.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "golden/image.h"
#include "levels/job.h"
#include "modules/register_map.h"

namespace ppconv {

struct TlmOptions {
  // Host threads of the convolution block's arithmetic (the SystemC thread and a worker): 1 or
  // 2; 0: 2 when the host has two cores and the frame at least 2^21 slots (about 128^3). The
  // image and every count are the same either way.
  int threads = 0;
  hw::Fault fault = hw::FAULT_NONE;  // a fault of the catalogue (one the tlm level has the block for)
  // Timing only: the transactions and their annotations, no arithmetic and no load (the banks stay
  // empty); the cycle estimate is the same. (Table 4's whole frames at large V.)
  bool timing_only = false;
  bool progress = false;  // the progress line on stderr (support/progress.h), cycles simulated
  // Words written through a bank target's debug transport after the host's load (the test that
  // the data really come from the banks).
  struct Poke {
    int bank = 0;
    long index = 0;
    uint16_t value = 0;
  };
  std::vector<Poke> pokes;
};

// One frame of a run (a part of a view whose rays span several principal axes).
struct TlmFrame {
  Image baseplane;
  uint64_t samples = 0;
  long cycles_estimate = 0, register_write_cycles = 0, stream_cycles = 0, reads = 0, preamble = 0, latency = 0;
};

struct TlmResult {
  std::vector<TlmFrame> frames;  // each frame's (one, or a view's parts in sequence)
  Image baseplane;
  uint64_t samples = 0;
  long cycles_estimate = 0;  // the frame's end / T_m: its register writes, frame_start, the stream
  long register_write_cycles = 0;
  long stream_cycles = 0;    // from frame_start to the end of the drain
  long reads = 0;            // read cycles annotated by the banks: the voxels streamed / N_p
  long preamble = 0;         // cycles of the preamble (requests without reads)
  long latency = 0;          // stream_cycles - reads: the fixed latency L
  double wall_s = 0;         // elaboration (with the host's load) + simulation
  double elaborate_s = 0, simulate_s = 0;
  uint64_t sc_errors = 0, sc_warnings = 0;
  uint64_t transactions = 0;  // b_transport calls: register writes, bank READs, row WRITEs
  uint64_t register_transactions = 0, bank_transactions = 0, row_transactions = 0, gather_transactions = 0,
           syncs = 0;
  uint64_t words_read = 0;    // every bank's words
  uint64_t bank_words = 0;    // per bank
  uint64_t loaded_bytes = 0;  // the host's load over the debug ports
  double quantum_ns = 0;
  int threads = 1;  // host threads the convolution block used
  double memory_cycle_ns = 0;
  bool frame_done = false;
  std::string failure;  // a TLM error response or an unfinished frame
};

TlmResult run_tlm_level(const Prepared& p, const TlmOptions& opt = {});
// Frames in sequence in one elaboration (the same volume in the banks; the register writes between
// them): the fields of TlmResult are the first frame's, but for samples and cycles_estimate, the
// sum over the frames.
TlmResult run_tlm_frames(const std::vector<const Prepared*>& frames, const TlmOptions& opt = {});

struct RenderRun;
// The tlm level for the front door (levels.h), cross-checked against golden-fixed.
RenderRun tlm_render_run(const Prepared& p, const TlmOptions& opt = {});

}  // namespace ppconv
