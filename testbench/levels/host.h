// ppconv — the host of the cycle level: it resets the core, writes each frame's registers through
// the register port (one write a cycle), pulses frame_start, waits for frame_done and reads the
// base plane out of the base-plane memory; frames run back to back in one elaboration, the
// register writes between them counted in the frame's cycles. A testbench block: the core only
// sees its ports.
#pragma once
#include <systemc>

#include <functional>
#include <vector>

#include "driver/driver.h"
#include "golden/image.h"
#include "modules/system.h"

namespace ppconv {

class Host : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};

  struct Frame {
    FrameProgram program;
    int base_w = 0, base_h = 0;
    // the base plane the frame starts from (a window of slices: the slices before it); empty: clear
    std::vector<hw::Accum> preload;
    // measured (clock edges, counted from 0 at the first edge)
    long first_write = -1;  // the edge of the first register write
    long start = -1;        // the edge that raised frame_start (the core starts at the next one)
    long done = -1;         // the edge at which the core raised frame_done
    uint64_t reads_before = 0, reads_after = 0;  // the banks' reads when the frame started and ended
    Image baseplane;
    long cycles() const { return done - first_write + 1; }             // the whole frame
    long register_write_cycles() const { return start - first_write + 1; }  // the writes and frame_start
    long stream_cycles() const { return done - start; }                // from the core's start to frame_done
  };

  // `bound`: the edges after which an unfinished run is stopped.
  Host(sc_core::sc_module_name name, hw::System& sys, std::vector<Frame> frames, long bound,
       const sc_core::sc_time& period);
  std::vector<Frame>& frames() { return frames_; }
  bool finished() const { return finished_; }
  bool timed_out() const { return timed_out_; }
  long edge() const { return edge_; }  // the next edge's number
  int frame_index() const { return f_; }
  // Called at every frame start (the core starts at the next edge) and end.
  std::function<void(int frame)> on_start, on_end;

 private:
  void tick();
  Image read_baseplane(int w, int h) const;
  hw::System& sys_;
  std::vector<Frame> frames_;
  long bound_, edge_ = 0;
  sc_core::sc_time period_;
  int f_ = 0;
  size_t w_ = 0;
  enum State { kReset, kWrite, kRun, kReadout, kIdle } state_ = kReset;
  bool finished_ = false, timed_out_ = false;
};

}  // namespace ppconv
