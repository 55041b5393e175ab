// The numerical extremes at full size on the hardware levels (CTest label `slow`; the default
// suite's are test_extremes.cpp): the cycle level bit-exact with golden-fixed on the 64^3
// extremes, the eight-tap aa- kernel and V = 1024 across the slots, golden-fixed within its bounds
// on each.
#include "extremes_common.h"

using namespace ppconv;
using namespace ppconv::test;

namespace {
void full(const std::string& scene, const std::vector<std::string>& sets, const std::string& what) {
  const Prepared p = prepared(scene, sets);
  expect_within_bounds(fixed_error(p), what);
  expect_tlm_bit_exact(scene, sets, what);
  expect_cycle_bit_exact(scene, sets, what);
}
}  // namespace

TEST(ExtremesSlow, OpaqueGrazingSaturatedAtFullSize) {
  full("builtin:opaque", {}, "opaque 64^3");
  full("builtin:grazing", {}, "grazing 64^3");
  full("builtin:saturated", {}, "saturated 64^3");
}

TEST(ExtremesSlow, ExtremePerspectiveEightTapsAtTheCycleLevel) {
  full("builtin:extreme-perspective", {"volume.size=[32,32,128]", "kernel.name=aa-tent", "view.distance=0.922", "view.image=[192,192]"},
       "extreme-perspective M = 8, 32 x 32 x 128");
}

TEST(ExtremesSlow, V1024AcrossTheSlotsAtTheCycleLevel) {
  full("builtin:transparent-deep",
       {"volume.size=[1024,16,16]", "view.yaw=0", "view.pitch=3", "view.projection=perspective", "view.distance=1.5",
        "view.image=[256,64]"},
       "V = 1024 across");
}
