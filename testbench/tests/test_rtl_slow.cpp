// The rtl level on the configurations the default build leaves out (cmake -DPPCONV_RTL_SLOW=ON,
// CTest label rtl-slow): one pipeline and one tap, lagrange2 and N_p = 8 with lagrange3 at 256^3,
// the narrow formats on four pipelines, 16-bit voxels, the saturating formats; each run in lock-step with the SystemC
// cycle core and bit-exact against golden-fixed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "arch_common.h"

using namespace ppconv;
using namespace ppconv::test;
using nlohmann::json;

namespace {

json rtl_run(const std::string& scene, const std::vector<std::string>& sets) {
  return in_child([&] {
    Prepared p = prepare(load_scene(scene, sets));
    CycleOptions o;
    o.core = "rtl";
    o.lockstep = true;
    const CycleResult r = run_cycle_level(p, o);
    return json{{"mismatch", r.mismatch}, {"message", r.first_mismatch}, {"config", r.rtl_config},
                {"lockstep_cycles", r.lockstep_cycles}, {"cycles", r.frame().cycles}};
  });
}

void expect_clean(const json& r, const std::string& config) {
  EXPECT_FALSE(r["mismatch"].get<bool>()) << config << ": " << r["message"].get<std::string>();
  EXPECT_EQ(r["config"], config);
  EXPECT_GT(r["lockstep_cycles"].get<uint64_t>(), r["cycles"].get<uint64_t>());
}

const std::vector<std::string> kNarrow = {"format.weight_frac_bits=8", "format.phase_bits=6", "format.guard_bits=2",
                                          "format.lut_bits=10",        "format.color_bits=12", "format.alpha_bits=12",
                                          "format.rounding=truncate",  "format.saturation=wrap"};

}  // namespace

TEST(RtlSlow, OnePipelineNearest) {
  for (const char* v : {"view.yaw=20", "view.yaw=200"})
    expect_clean(rtl_run("builtin:fig11a", {"volume.size=32", "hardware.pipelines=1", "kernel.name=nearest", v}),
                 "np1_m1_v32");
}

TEST(RtlSlow, Sphere256Lagrange2OnFourPipelines) {
  expect_clean(rtl_run("builtin:sphere256", {"hardware.pipelines=4"}), "np4_m2_v256");
}

TEST(RtlSlow, Demo256Lagrange3OnEightPipelines) {
  expect_clean(rtl_run("builtin:demo", {"volume.size=256", "hardware.pipelines=8"}), "np8_m3_v256");
}

TEST(RtlSlow, NarrowFormatsOnFourPipelines) {
  expect_clean(rtl_run("builtin:demo", with({"volume.size=64", "view.image=[128,128]"}, kNarrow)), "np4_m3_v64n");
}

TEST(RtlSlow, SixteenBitVoxelsFourTaps) {
  // a 32^3 raw volume of 16-bit voxels: a sphere with a radial ramp over the whole range
  const std::string path = std::filesystem::temp_directory_path() / ("ppconv_rtl16_" + std::to_string(::getpid()) + ".raw");
  {
    std::ofstream out(path, std::ios::binary);
    for (int z = 0; z < 32; ++z)
      for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
          const double r = std::sqrt((x - 15.5) * (x - 15.5) + (y - 15.5) * (y - 15.5) + (z - 15.5) * (z - 15.5));
          const uint16_t v = r < 14 ? uint16_t(65535 * (1 - r / 14)) : 0;
          out.write(reinterpret_cast<const char*>(&v), 2);
        }
  }
  expect_clean(rtl_run("builtin:fig11a", with({"volume.source=raw", "volume.path=" + path, "volume.dims=[32,32,32]",
                                               "volume.type=uint16", "hardware.pipelines=2", "kernel.name=box",
                                               "kernel.width=4"},
                                              kNarrow)),
               "np2_m4_v32n");
  std::filesystem::remove(path);
}

// The stages' saturation on the Verilog core: 13-bit stage registers (the saturating format set)
// under lagrange3's overshoot of a 0/255 checkerboard. Clean, it is bit-exact in lock-step; with
// the saturation-off fault (the FAULT register) the stages wrap and the cross-check fails.
TEST(RtlSlow, SaturationIsReachedAndItsFaultFails) {
  const std::vector<std::string> sets = {"format.stage_bits=13"};
  expect_clean(rtl_run("builtin:saturated", sets), "np4_m3_v64s");
  const json f = in_child([&] {
    Prepared p = prepare(load_scene("builtin:saturated", sets));
    CycleOptions o;
    o.core = "rtl";
    o.fault = hw::FAULT_SATURATION_OFF;
    const CycleResult r = run_cycle_level(p, o);
    return json{{"mismatch", r.mismatch}, {"config", r.rtl_config}};
  });
  EXPECT_EQ(f["config"], "np4_m3_v64s");
  EXPECT_TRUE(f["mismatch"].get<bool>()) << "saturation-off went unnoticed at the rtl level";
}
