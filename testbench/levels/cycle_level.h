// ppconv — the cycle level (SPEC section 4): elaborates the architecture's SystemC top from a
// scene, runs one frame, and in cross-check mode compares every enabled sample at the deskew
// output and every base-plane pixel with golden-fixed, bit-exact, stopping at the first mismatch.
// SystemC elaborates once per process: call this once per process.
#pragma once
#include <cstdint>
#include <string>

#include "golden/image.h"
#include "levels/job.h"
#include "levels/wave_probe.h"

namespace ppconv {

struct CycleOptions {
  bool cross_check = true;
  long max_cycles = -1;  // stop early (tables); -1: the whole frame
  // Mutations for the regression that must fail (arch_mutation): lengthen or shorten one delay
  // line, or rotate the skew wrongly. Empty: none.
  std::string mutation;
  WaveOptions waves;  // opt-in: --waves FILE.fst [--waves-scope ...] [--waves-window FIRST:LAST]
  bool progress = false;  // progress lines on stderr for frames of over a million cycles
};

struct CycleResult {
  Image baseplane;
  uint64_t samples = 0;
  long cycles = 0;         // first request to last composited sample, + 1
  long read_cycles = 0;    // V^3 / N_p
  long preamble = 0;       // cycles before the first read
  long latency = 0;        // cycles - read_cycles: the fixed latency L
  bool mismatch = false;
  std::string first_mismatch;  // "pipe 2 sample (i,j,k)=(5,7,3) cycle 1234: expected 0x1a3, got 0x1a4"
  uint64_t sc_errors = 0, sc_warnings = 0;
  double wall_s = 0;
  double sim_s = 0;  // sc_start alone
  std::string waves, gtkw;  // the dump and its GTKWave save file, if waves were asked for
  uint64_t wave_signals = 0;
  nlohmann::json resources;  // counted from the elaborated modules
};

CycleResult run_cycle_level(const Prepared& p, const CycleOptions& opt = {});

}  // namespace ppconv

namespace ppconv {
struct RenderRun;
// The cycle level for the front door (levels.h).
RenderRun cycle_render_run(const Prepared& p, const CycleOptions& opt);
}  // namespace ppconv
