#include "levels/host.h"

#include <cmath>

namespace ppconv {

Host::Host(sc_core::sc_module_name name, hw::System& sys, std::vector<Frame> frames, long bound,
           const sc_core::sc_time& period)
    : sc_module(name), sys_(sys), frames_(std::move(frames)), bound_(bound), period_(period) {
  SC_HAS_PROCESS(Host);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

Image Host::read_baseplane(int w, int h) const {
  const hw::CoreParams& P = sys_.core.params();
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const hw::Accum& a = sys_.baseplane.at(x, y);
      auto& px = img.px[size_t(y) * size_t(w) + size_t(x)];
      px[0] = float(std::ldexp(double(a.r), -P.fmt.color_bits));
      px[1] = float(std::ldexp(double(a.g), -P.fmt.color_bits));
      px[2] = float(std::ldexp(double(a.b), -P.fmt.color_bits));
      px[3] = float(std::ldexp(double(a.a), -P.fmt.alpha_bits));
    }
  return img;
}

void Host::tick() {
  const long e = long(std::llround(sc_core::sc_time_stamp() / period_));  // this edge
  edge_ = e + 1;
  if (state_ == kRun && !clk.posedge()) {
    // frame_done rose at edge e: the memory takes the last write at e + 1; read it out at e + 2
    frames_[size_t(f_)].done = e;
    state_ = kReadout;
    next_trigger(2 * period_);
    return;
  }
  if (e > bound_ && state_ != kIdle) {
    timed_out_ = true;
    state_ = kIdle;
    sc_core::sc_stop();
    return;
  }
  uint64_t reads = 0;
  for (const auto& b : sys_.bank) reads += b.reads();
  switch (state_) {
    case kReset:  // the core saw rst_n low at this edge; it runs from the next
      sys_.rst_n.write(true);
      state_ = kWrite;
      w_ = 0;
      break;
    case kWrite: {
      Frame& fr = frames_[size_t(f_)];
      if (w_ == 0) {
        fr.first_write = e;
        if (fr.preload.empty()) sys_.baseplane.clear(fr.base_w, fr.base_h);
        else sys_.baseplane.load(fr.base_w, fr.base_h, fr.preload);
      }
      if (w_ < fr.program.writes.size()) {
        const auto& [addr, data] = fr.program.writes[w_++];
        sys_.reg_we.write(true);
        sys_.reg_addr.write(addr);
        sys_.reg_wdata.write(data);
      } else {
        sys_.reg_we.write(false);
        sys_.frame_start.write(true);
        fr.start = e;
        fr.reads_before = reads;
        state_ = kRun;
        if (on_start) on_start(f_);
      }
      break;
    }
    case kRun:  // sleep until frame_done (nothing to do in between)
      sys_.frame_start.write(false);
      next_trigger(sys_.frame_done.posedge_event());
      break;
    case kReadout: {  // the memory took the last write at the edge before
      Frame& fr = frames_[size_t(f_)];
      fr.reads_after = reads;
      fr.baseplane = read_baseplane(fr.base_w, fr.base_h);
      if (on_end) on_end(f_);
      if (++f_ < int(frames_.size())) {
        state_ = kWrite;
        w_ = 0;
      } else {
        state_ = kIdle;
        finished_ = true;
        sc_core::sc_stop();
      }
      break;
    }
    case kIdle:
      break;
  }
}

}  // namespace ppconv
