// The numerical extremes (CTest label `extremes`; the full-size runs are test_extremes_slow.cpp,
// label `slow`): near-transparent data over 1024 slices, fully opaque data, shear near 1 and both
// sides of a 45-degree principal-axis switch, extreme perspective (M = 8 with an aa- kernel), the
// offset delta at 0 and just below 1, saturated voxels with lagrange3's overshoot, V = N_p,
// N_p = 1, V = 1024. For each: golden-fixed stays within the bounds the format analysis derives
// (golden/fixed_error.h: every sample within E_s of the exact model of its schedule, every
// base-plane channel within its compositing bound), and the tlm and cycle levels are bit-exact
// with golden-fixed where the size allows. Narrowing the format below the documented minimum
// (format.preset = "min40db") breaks the 40 dB the preset promises (Extremes.Narrowing...).
#include <cmath>

#include "extremes_common.h"
#include "golden/dda.h"

using namespace ppconv;
using namespace ppconv::test;

namespace {

// golden-fixed within its bounds at the scene's format and at the narrowest documented preset
// (the bounds follow the format: they hold at every width).
void golden_fixed_within_bounds(const std::string& scene, const std::vector<std::string>& sets, const std::string& what) {
  expect_within_bounds(fixed_error(prepared(scene, sets)), what);
  expect_within_bounds(fixed_error(prepared(scene, with(sets, {"format.preset=min40db"}))), what + " at min40db");
}

}  // namespace

// 1024 near-transparent slices (alpha 0.001..0.002): the compositing error accumulates over the
// whole column; golden-fixed within its bounds, the tlm and cycle levels bit-exact, at V = 1024.
TEST(Extremes, NearTransparentOver1024Slices) {
  const Prepared p = prepared("builtin:transparent-deep", {});
  ASSERT_EQ(p.fz.Nk, 1024);
  ASSERT_EQ(p.cfg.V, 1024);
  const FixedError e = fixed_error(p);
  expect_within_bounds(e, "transparent-deep");
  expect_within_bounds(fixed_error(prepared("builtin:transparent-deep", {"format.preset=min40db"})),
                       "transparent-deep at min40db");
  // the accumulated opacity is the 1024-sample product's: 1 - (1 - alpha)^1024 is about 0.64..0.87
  double amax = 0;
  for (const auto& px : e.baseplane.px) amax = std::max(amax, double(px[3]));
  EXPECT_GT(amax, 0.6);
  expect_tlm_bit_exact("builtin:transparent-deep", {}, "transparent-deep");
}

TEST(Extremes, FullyOpaque) {
  golden_fixed_within_bounds("builtin:opaque", {}, "opaque 64^3");
  expect_tlm_bit_exact("builtin:opaque", {"volume.size=32"}, "opaque 32^3");
  expect_cycle_bit_exact("builtin:opaque", {"volume.size=32"}, "opaque 32^3");
}

// Shear near 1 (yaw 44.9, pitch 44) and both sides of the 45-degree switch of the principal axis.
TEST(Extremes, ShearNearOneAndBothSidesOfThe45DegreeSwitch) {
  golden_fixed_within_bounds("builtin:grazing", {}, "grazing 64^3");
  int axis[2];
  int n = 0;
  for (const char* yaw : {"44.95", "45.05"}) {
    const std::vector<std::string> sets = {"view.yaw=" + std::string(yaw), "view.pitch=0", "volume.size=32"};
    const Prepared p = prepared("builtin:grazing", sets);
    axis[n++] = p.fz.axis_k;
    EXPECT_GT(std::max(std::fabs(p.fz.Bi(1) - p.fz.Bi(0)), std::fabs(p.fz.Bj(1) - p.fz.Bj(0))), 0.99) << "shear near 1";
    golden_fixed_within_bounds("builtin:grazing", sets, std::string("grazing yaw ") + yaw);
    expect_tlm_bit_exact("builtin:grazing", sets, std::string("grazing yaw ") + yaw);
    expect_cycle_bit_exact("builtin:grazing", sets, std::string("grazing yaw ") + yaw);
  }
  EXPECT_NE(axis[0], axis[1]) << "the principal axis switches at 45 degrees";
}

// M = 8 with an aa- kernel: the eye 27 voxels before a 16 x 16 x 64 engine (the nearest it may be
// with every ray on one principal axis is 8), sigma_max 3.29, aa-tent's ceil(2 sigma_max) + 1 = 8
// taps. (aa-tent, not aa-box: the box's weights jump where a tap leaves its footprint, so a phase
// error of 2^-P can move a whole tap, and the bound is the range's, E_s > 255; the test below
// shows that too.)
TEST(Extremes, ExtremePerspectiveEightTapsAntialiasing) {
  const std::vector<std::string> sets = {"volume.size=[16,16,64]", "kernel.name=aa-tent", "view.distance=0.922"};
  const Prepared p = prepared("builtin:extreme-perspective", sets);
  ASSERT_EQ(p.cfg.M, 8) << "sigma_max " << p.fz.sigma_max();
  golden_fixed_within_bounds("builtin:extreme-perspective", sets, "extreme-perspective aa-tent M = 8");
  expect_tlm_bit_exact("builtin:extreme-perspective", sets, "extreme-perspective M = 8");
  expect_cycle_bit_exact("builtin:extreme-perspective", sets, "extreme-perspective M = 8");
  // aa-box at M = 8 (sigma_max 6.47): within its bound, which is vacuous (above the voxel range)
  const Prepared b = prepared("builtin:extreme-perspective", {"volume.size=[16,16,64]", "view.distance=0.672"});
  ASSERT_EQ(b.cfg.M, 8);
  const FixedError eb = fixed_error(b);
  expect_within_bounds(eb, "extreme-perspective aa-box M = 8");
  EXPECT_GT(eb.sb.s, 255.0);
}

// The offset delta of a ray in its cell at exactly 0 (an axis-aligned parallel view: every
// sample on a voxel, the weights one-hot: golden-fixed is exact) and just below 1 (a tiny
// negative shear: the top phase 2^P - 1, exact offsets within 2^-P of 1).
TEST(Extremes, DeltaAtZeroAndJustBelowOne) {
  const std::vector<std::string> base = {"volume.name=blobs", "volume.size=32", "kernel.name=lagrange2",
                                         "view.image=[64,64]", "view.pitch=0"};
  {
    const std::vector<std::string> sets = with(base, {"view.yaw=0"});
    const Prepared p = prepared("builtin:sphere256", sets);
    const FixedError e = fixed_error(p);
    expect_within_bounds(e, "delta = 0");
    EXPECT_EQ(e.sample_err, 0.0) << "on the voxels the samples are exact";
    for (int k : {0, p.fz.Nk / 2, p.fz.Nk - 1}) {
      const SliceDDA s = slice_dda(p.fz, p.cfg.kernel, p.cfg.fmt.dda_frac_bits, k);
      for (int n = 0; n < p.fz.Ni; ++n) {
        const SlotRay r = slot_ray(s, s.T0i, n, p.cfg.fmt.phase_bits);
        if (r.enabled) {
          EXPECT_EQ(r.phase, 0) << "slice " << k << " slot " << n;
        }
      }
    }
    expect_tlm_bit_exact("builtin:sphere256", sets, "delta = 0");
  }
  {
    const std::vector<std::string> sets = with(base, {"view.yaw=-0.02"});
    const Prepared p = prepared("builtin:sphere256", sets);
    const int top = (1 << p.cfg.fmt.phase_bits) - 1;
    int at_top = 0;
    double max_exact = 0;
    for (int k = 0; k < p.fz.Nk; ++k) {
      const SliceDDA s = slice_dda(p.fz, p.cfg.kernel, p.cfg.fmt.dda_frac_bits, k);
      for (int n = 0; n < p.fz.Ni; ++n) {
        const SlotRay r = slot_ray(s, s.T0i, n, p.cfg.fmt.phase_bits);
        if (!r.enabled) continue;
        const double x = p.fz.A(k) * double(r.ray) + p.fz.Bi(k) - p.cfg.kernel.phi() - n;
        if (r.phase == top) {
          ++at_top;
          max_exact = std::max(max_exact, x);
        }
      }
    }
    EXPECT_GT(at_top, 0) << "no ray just below the cell's end";
    EXPECT_GT(max_exact, 1 - std::ldexp(1.0, -p.cfg.fmt.phase_bits));
    EXPECT_LT(max_exact, 1.0);
    std::cout << "delta just below 1: " << at_top << " slots at phase " << top << ", exact offsets up to " << max_exact
              << "\n";
    golden_fixed_within_bounds("builtin:sphere256", sets, "delta just below 1");
    expect_tlm_bit_exact("builtin:sphere256", sets, "delta just below 1");
    expect_cycle_bit_exact("builtin:sphere256", sets, "delta just below 1");
  }
}

// Saturated voxels (a 0/255 checkerboard) with lagrange3: the exact samples overshoot the voxel
// range (up to 9/8 of it and below 0), the stage registers hold it (two bits of headroom), the
// final sample is clamped; within the bound, bit-exact at tlm and cycle.
TEST(Extremes, SaturatedVoxelsWithLagrange3Overshoot) {
  const Prepared p = prepared("builtin:saturated", {});
  const FixedError e = fixed_error(p);
  expect_within_bounds(e, "saturated");
  expect_within_bounds(fixed_error(prepared("builtin:saturated", {"format.preset=min40db"})), "saturated at min40db");
  EXPECT_GT(e.exact_max, 255.5) << "the overshoot is there";
  std::cout << "saturated: the exact model's samples reach " << e.exact_max << "\n";
  expect_tlm_bit_exact("builtin:saturated", {}, "saturated");
  expect_cycle_bit_exact("builtin:saturated", {"volume.size=32"}, "saturated 32^3");
}

// (the paper's stream: with the border slots a side of 8 streams 8 + M - 1, padded to 16)
TEST(Extremes, VEqualsNp) {
  const std::vector<std::string> sets = {"volume.name=blobs", "volume.size=8", "kernel.name=lagrange3",
                                         "hardware.pipelines=8", "view.image=[32,32]", "hardware.border_slots=false"};
  const Prepared p = prepared("builtin:sphere256", sets);
  ASSERT_EQ(p.cfg.V, p.cfg.Np);
  golden_fixed_within_bounds("builtin:sphere256", sets, "V = N_p = 8");
  expect_tlm_bit_exact("builtin:sphere256", sets, "V = N_p = 8");
  expect_cycle_bit_exact("builtin:sphere256", sets, "V = N_p = 8");
}

TEST(Extremes, OnePipeline) {
  const std::vector<std::string> sets = {"volume.name=blobs", "volume.size=16", "kernel.name=lagrange3",
                                         "hardware.pipelines=1", "view.projection=perspective", "view.distance=3",
                                         "view.image=[48,48]"};
  const Prepared p = prepared("builtin:sphere256", sets);
  ASSERT_EQ(p.cfg.Np, 1);
  golden_fixed_within_bounds("builtin:sphere256", sets, "N_p = 1");
  expect_tlm_bit_exact("builtin:sphere256", sets, "N_p = 1");
  expect_cycle_bit_exact("builtin:sphere256", sets, "N_p = 1");
}

// V = 1024 across the slices' slots: 1024 i-slots per row, perspective, the DDA's error
// accumulated over all of them (its bound (3/2 + 1025 sigma_max/2) 2^-F is in E_s).
TEST(Extremes, V1024AcrossTheSlots) {
  const std::vector<std::string> sets = {"volume.size=[1024,16,16]", "view.yaw=0", "view.pitch=3",
                                         "view.projection=perspective", "view.distance=1.5", "view.image=[256,64]"};
  const Prepared p = prepared("builtin:transparent-deep", sets);
  ASSERT_EQ(p.cfg.V, 1024);
  ASSERT_EQ(p.fz.Ni, 1024);
  const FixedError e = fixed_error(p);
  expect_within_bounds(e, "V = 1024 across");
  EXPECT_LT(e.sb.dda, std::ldexp(1.0, -p.cfg.fmt.phase_bits)) << "the auto rule keeps the DDA below one phase step";
  expect_within_bounds(fixed_error(prepared("builtin:transparent-deep", with(sets, {"format.preset=min40db"}))),
                       "V = 1024 across at min40db");
  expect_tlm_bit_exact("builtin:transparent-deep", sets, "V = 1024 across");
}

// The documented minimum formats hold their promise on the scene that limits them, and narrowing
// one key below the minimum breaks it: min40db on fig11d (40.5 dB; one bit less of alpha, colour or
// LUT entries falls under 40), min50db on fig11e (50.04 dB; one bit less of alpha, colour, LUT
// entries, LUT index or weights falls under 50). (Not every key binds in the combination: one
// phase bit less leaves fig11d at 40.5 dB.)
namespace {
double final_psnr_vs_float(const std::string& scene, const std::vector<std::string>& sets) {
  const Prepared p = prepared(scene, sets);
  const RenderRun r = render_level(p, "golden-fixed", true, 2);
  return r.vs_float->psnr_db;
}
}  // namespace

TEST(Extremes, NarrowingBelowTheDocumentedMinimumFails) {
  struct Case {
    const char* preset;
    const char* scene;
    double target;
    std::vector<std::string> narrower;
  };
  const Case cases[] = {
      {"min40db", "builtin:fig11d", 40, {"format.alpha_bits=9", "format.color_bits=8", "format.lut_bits=7"}},
      {"min50db", "builtin:fig11e", 50,
       {"format.alpha_bits=10", "format.color_bits=10", "format.lut_bits=7", "format.lut_index_bits=6",
        "format.weight_frac_bits=5"}},
  };
  for (const auto& c : cases) {
    const std::string preset = std::string("format.preset=") + c.preset;
    const double at = final_psnr_vs_float(c.scene, {preset});
    std::cout << c.preset << " on " << c.scene << ": " << at << " dB\n";
    EXPECT_GE(at, c.target) << c.preset << " on " << c.scene;
    for (const auto& n : c.narrower) {
      const double below = final_psnr_vs_float(c.scene, {preset, n});
      std::cout << "  with " << n << ": " << below << " dB\n";
      EXPECT_LT(below, c.target) << c.preset << " with " << n << " still meets " << c.target << " dB";
    }
  }
}
