// ppconv — the cross-checker: the golden model behind one small interface that every model level
// reuses (as Ibex's dv/cosim: set the frame, step per observed event, read the errors). The model
// under test never knows it is checked: a monitor of the testbench watches the core's sample trace
// port and base-plane writes and steps the checker with what it saw.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "golden/image.h"
#include "golden/kernel.h"
#include "golden/transfer.h"
#include "golden/view.h"
#include "golden/volume.h"
#include "modules/formats.h"

namespace ppconv {

class FixedCompositor;

// A sample entering rendering pipeline `lane`: its slot (i, j, k), its ray (u, w) and its value.
struct ObservedSample {
  int lane = 0;
  int i = 0, j = 0, k = 0, u = 0, w = 0;
  int64_t s = 0;
};
// A base-plane write of rendering pipeline `lane`: the pixel's address and its accumulators.
struct ObservedWrite {
  int lane = 0;
  uint32_t addr = 0;
  int64_t a = 0, r = 0, g = 0, b = 0;
};

class Cosim {
 public:
  virtual ~Cosim() = default;
  // Each returns false at a mismatch (and records it); `cycle` is for the message.
  virtual bool step_sample(const ObservedSample& s, long cycle) = 0;
  virtual bool step_write(const ObservedWrite& w, long cycle) = 0;
  // The frame's end: the base plane the core wrote and the samples it composited.
  virtual bool end_frame(const Image& baseplane, uint64_t samples) = 0;
  virtual const std::vector<std::string>& errors() const = 0;
  virtual uint64_t checked_samples() const = 0;
  virtual uint64_t checked_writes() const = 0;
  virtual uint64_t golden_samples() const = 0;
  virtual const Image& golden_baseplane() const = 0;  // golden-fixed's base plane of the frame
};

// What golden-fixed needs for a frame.
struct CosimFrame {
  const Volume* volume = nullptr;
  const Factorization* fz = nullptr;
  Kernel kernel;
  Formats fmt;
  const TransferFunction* transfer = nullptr;
  bool border = false;
  int Np = 1;  // the deskew's contract: slot i goes to rendering pipeline i mod N_p
  // A window of slices (--window-slices): the core composites the slices first .. last only, onto
  // `start` (golden-fixed's base plane of the slices before); -1: the whole frame onto a clear one.
  int window_first = -1, window_last = -1;
  const FixedCompositor* start = nullptr;
};

// The golden-fixed checker: renders the frame with golden-fixed, then expects every enabled sample
// at its slot with its ray and value exactly once, and every base-plane write to hold what
// golden-fixed's compositing of that sample gives.
std::unique_ptr<Cosim> make_golden_fixed_cosim(const CosimFrame& f);

}  // namespace ppconv
