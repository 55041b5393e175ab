// ppconv — the cycle level: elaborates the architecture's SystemC system (ppconv_core between the
// voxel banks and the base-plane memory) from a scene, programs it through the host's driver, runs
// frames, and in cross-check mode steps the golden-fixed checker (cosim/cosim.h) with every sample
// the core's trace port shows and every base-plane write, bit-exact, stopping at the first mismatch.
// SystemC elaborates once per process: call this once per process.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "golden/image.h"
#include "levels/job.h"
#include "levels/wave_probe.h"
#include "modules/convolution_group.h"
#include "modules/register_map.h"

namespace ppconv::hw {
class System;
}
namespace ppconv {
class Host;
}

namespace ppconv {

struct CycleOptions {
  // the core between the banks and the base-plane memory: "cycle" (the SystemC core) or "rtl"
  // (the verilated Verilog core of the configuration that serves the scene, rtl_select.h)
  std::string core = "cycle";
  bool lockstep = false;     // rtl: the SystemC cycle core beside it, outputs compared every cycle
  std::string coverage;      // rtl: write Verilator's line and toggle coverage here
  bool cross_check = true;
  long max_cycles = -1;  // stop early (tables); -1: until the frames are done
  hw::Fault fault = hw::FAULT_NONE;  // a fault of the catalogue in the core (--fault)
  bool side_band = true;             // false: the observation side band cleared at its source
  WaveOptions waves;  // opt-in: --waves FILE.fst [--waves-scope ...] [--waves-window FIRST:LAST]
  bool progress = false;  // progress lines on stderr for frames of over a million cycles
  hw::TableMode table;    // Tables 1 and 2: identifier weights, no rounding, no compositing
  // --window-slices FIRST:LAST (sheared k of a one-part view; -1: the whole frame): the level
  // simulates the stream of the slices the window's k-taps read and composites the window's
  // slices onto golden-fixed's base plane of the slices before it; golden-fixed composites the
  // slices after it onto the base plane the core leaves (ARCHITECTURE.md "A window of slices").
  // Cycle numbers (the cross-check's, the waves' and --waves-window's) are the full run's.
  int window_first = -1, window_last = -1;
  // Called once the system is elaborated, before the simulation starts (the tables attach their
  // recorders here); the host's frame 0 starts at its edge host.frames()[0].start.
  std::function<void(hw::System&, Host&)> on_elaborate;
  // Called once everything is checked and built, just before the simulation starts (the front
  // door prints its "rendering..." line here, so that an input error stays one line).
  std::function<void()> on_simulate;
};

struct CycleFrame {
  Image baseplane;
  uint64_t samples = 0;
  long cycles = 0;                 // the whole frame: its register writes, the stream, the drain
  long register_write_cycles = 0;  // the register writes and the frame_start cycle
  long stream_cycles = 0;          // from the core's start to frame_done
  long read_cycles = 0;            // cycles in which the banks were read (the voxels streamed / N_p)
  long preamble = 0;               // cycles before the first read
  long latency = 0;                // stream_cycles - read_cycles: the fixed latency L
  uint64_t voxels = 0;             // streamed: EXT_I EXT_J N_k
  long row_cycles = 0, slice_cycles = 0;  // the delays this frame programmed (j-, k-delay)
  uint64_t golden_samples = 0;  // golden-fixed's, as the checker rendered the frame
  Image golden_baseplane;
  bool mismatch = false;
  // A window of slices: cycles, register_write_cycles, stream_cycles and read_cycles above are the
  // whole frame's (the simulated run's plus the writes and reads of the slices it did not stream,
  // by the frame formula); baseplane is the frame's, after golden-fixed's slices past the window.
  struct Window {
    bool on = false;
    int first = 0, last = 0;              // the slices composited by the core
    int stream_first = 0, stream_last = 0;  // the slices streamed
    long simulated_cycles = 0;            // the run's own: its register writes, its stream, the drain
    long edge_offset = 0;                 // a full run's clock edge of this run's edge 0 (from its frame start on)
    long stream_offset = 0;               // a full run's stream cycle of this run's stream cycle 0
    uint64_t samples = 0;                 // the core's (the window's slices)
    uint64_t golden_samples_before = 0, golden_samples_after = 0;
    double golden_s = 0;                  // golden-fixed's slices before and after
  } window;
  std::string first_mismatch;  // "rendering pipeline 2 sample (i,j,k)=(5,7,3) cycle 1234: expected 0x1a3, got 0x1a4"
};

struct CycleResult {
  std::vector<CycleFrame> frames;
  const CycleFrame& frame() const { return frames.front(); }
  bool mismatch = false;
  std::string first_mismatch;
  uint64_t sc_errors = 0, sc_warnings = 0;
  double wall_s = 0;
  double sim_s = 0;  // sc_start alone
  std::string waves, gtkw;  // the dump and its GTKWave save file, if waves were asked for
  uint64_t wave_signals = 0;
  nlohmann::json resources;  // counted from the elaborated modules
  std::string rtl_config;    // rtl: the verilated configuration that ran
  nlohmann::json core;       // the elaboration parameters the run used (rtl: the configuration's)
  uint64_t lockstep_cycles = 0;  // rtl: cycles compared with the cycle core
};

// One frame, or several views of one volume back to back in one elaboration (the core built for
// the largest of them).
CycleResult run_cycle_level(const Prepared& p, const CycleOptions& opt = {});
CycleResult run_cycle_frames(const std::vector<const Prepared*>& frames, const CycleOptions& opt = {});

}  // namespace ppconv

namespace ppconv {
struct RenderRun;
// The cycle level for the front door (levels.h).
RenderRun cycle_render_run(const Prepared& p, const CycleOptions& opt);
}  // namespace ppconv
