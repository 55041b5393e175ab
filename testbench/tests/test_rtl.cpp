// The rtl level: the Verilog core, verilated, in the SystemC netlist in place of the cycle core.
// Each run here is one frame with the lock-step comparison on (the SystemC cycle core beside the
// verilated one, every output port compared at every edge) and the cross-check against
// golden-fixed (every sample, every base-plane write, the base plane), over the configurations
// the default build verilates: N_p 2, 4 and 8; M 2, 3 and 4; the default and the narrow formats;
// parallel and perspective, mirrored views, every principal axis, the extremes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "arch_common.h"
#include "golden/error.h"
#include "levels/rtl_select.h"
#include "levels/vectors.h"
#include "modules/rtl/rtl_configs.h"
#include "modules/rtl/rtl_formats.h"

using namespace ppconv;
using namespace ppconv::test;
using nlohmann::json;

namespace {

json rtl_run(const std::string& scene, const std::vector<std::string>& sets, CycleOptions o = {}) {
  return in_child([&] {
    Prepared p = prepare(load_scene(scene, sets));
    o.core = "rtl";
    const CycleResult r = run_cycle_level(p, o);
    const CycleFrame& f = r.frame();
    return json{{"mismatch", r.mismatch},  {"message", r.first_mismatch}, {"cycles", f.cycles},
                {"samples", f.samples},    {"golden_samples", f.golden_samples},
                {"hash", image_hash(f.baseplane)}, {"golden_hash", image_hash(f.golden_baseplane)},
                {"config", r.rtl_config}, {"lockstep_cycles", r.lockstep_cycles}};
  });
}

CycleOptions lockstep() {
  CycleOptions o;
  o.lockstep = true;
  return o;
}

// The scene keys that select the narrow formats (modules/rtl/rtl_formats.h).
const std::vector<std::string> kNarrow = {"format.weight_frac_bits=8", "format.phase_bits=6", "format.guard_bits=2",
                                          "format.lut_bits=10",        "format.color_bits=12", "format.alpha_bits=12",
                                          "format.rounding=truncate",  "format.saturation=wrap"};

// Views: parallel and perspective, near each principal axis and both slice orders (mirrored).
const std::vector<std::vector<std::string>> kViews = {
    {"view.projection=parallel", "view.yaw=20", "view.pitch=10"},
    {"view.projection=perspective", "view.yaw=25", "view.pitch=15", "view.distance=3"},
    {"view.projection=perspective", "view.yaw=200", "view.pitch=-20", "view.distance=3"},  // mirrored, z
    {"view.projection=parallel", "view.yaw=95", "view.pitch=5"},                           // x
    {"view.projection=perspective", "view.yaw=-80", "view.pitch=10", "view.distance=4"},   // x, mirrored
    {"view.projection=parallel", "view.yaw=10", "view.pitch=80"},                          // y
    {"view.projection=perspective", "view.yaw=0", "view.pitch=-75", "view.distance=4"},    // y, mirrored
};

void expect_clean(const json& r, const std::string& what, const std::string& config) {
  EXPECT_FALSE(r["mismatch"].get<bool>()) << what << ": " << r["message"].get<std::string>();
  EXPECT_EQ(r["config"], config) << what;
  EXPECT_GT(r["lockstep_cycles"].get<uint64_t>(), r["cycles"].get<uint64_t>()) << what << ": lock-step compared too few";
  EXPECT_GT(r["samples"].get<uint64_t>(), 0u) << what;
  EXPECT_EQ(r["hash"], r["golden_hash"]) << what << ": the base plane differs from golden-fixed's";
}

}  // namespace

TEST(RtlConfigs, EachWasVerilatedWithTheParametersTheModelDerives) {
  ASSERT_GE(hw::rtl_configs().size(), 4u);
  for (const auto& c : hw::rtl_configs()) {
    const hw::CoreParams p = hw::derive_core_params(rtl_request(c));
    EXPECT_EQ(hw::verilog_parameters(p, c.table_mode), std::string(c.gparams)) << c.name;
    EXPECT_NE(std::string(c.gparams).find("-GN_P=" + std::to_string(c.pipelines) + " "), std::string::npos) << c.name;
  }
}

TEST(RtlConfigs, AVerilatedCoreHasThePortWidthsOfItsParameters) {
  // the wrapper checks each packed port's width against the parameters it is given: other
  // parameters (a larger base plane: wider bp_addr and ray fields) are refused at elaboration
  std::string error;
  try {
    in_child([] {
      const auto& c = hw::rtl_configs().front();
      hw::CoreRequest req = rtl_request(c);
      req.max_base *= 4;
      hw::System sys("top", hw::derive_core_params(req), 16, 16, {}, c.make);
      return json{};
    });
  } catch (const std::exception& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("was verilated"), std::string::npos) << error;
}

TEST(RtlConfigs, ASceneNoConfigurationServesIsAnErrorNamingTheBuiltOnes) {
  const Prepared p = prepare(load_scene("builtin:demo", {"hardware.pipelines=8"}));
  try {
    select_rtl_config({&p}, p.fz.base_w, false);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("np4_m3_v256"), std::string::npos) << m;
    EXPECT_NE(m.find("PPCONV_RTL_CONFIGS"), std::string::npos) << m;
    EXPECT_EQ(e.field(), "hardware");
  }
}

TEST(Rtl, TheDemoAtFullSizeIsBitExactAndInLockStep) {
  expect_clean(rtl_run("builtin:demo", {}, lockstep()), "builtin:demo", "np4_m3_v256");
}

TEST(Rtl, TheFig11ScenesReducedOnTwoPipelinesWithLagrange2) {
  for (const char* s : {"fig11a", "fig11b", "fig11c", "fig11d", "fig11e", "fig11f"}) {
    const std::string scene = std::string("builtin:") + s;
    expect_clean(rtl_run(scene, {"volume.size=32", "hardware.pipelines=2", "kernel.name=lagrange2"}, lockstep()), scene,
                 "np2_m2_v32");
  }
}

TEST(Rtl, EveryPrincipalAxisAndSliceOrderOnTwoPipelines) {
  for (const auto& v : kViews)
    expect_clean(rtl_run("builtin:fig11a", with({"volume.name=blobs", "volume.size=32", "hardware.pipelines=2"}, v),
                         lockstep()),
                 json(v).dump(), "np2_m2_v32");
}

TEST(Rtl, EveryPrincipalAxisAndSliceOrderOnFourPipelinesWithLagrange3) {
  for (const auto& v : kViews)
    expect_clean(rtl_run("builtin:demo", with({"volume.name=blobs", "volume.size=48", "view.image=[96,96]"}, v),
                         lockstep()),
                 json(v).dump(), "np4_m3_v256");
}

TEST(Rtl, EightPipelinesFourTapsAndTheNarrowFormats) {
  for (size_t i = 0; i < kViews.size(); i += 2)
    expect_clean(rtl_run("builtin:fig11b", with(with({"volume.size=40", "hardware.pipelines=8", "kernel.name=box",
                                                      "kernel.width=4"},
                                                     kNarrow),
                                                kViews[i]),
                         lockstep()),
                 json(kViews[i]).dump(), "np8_m4_v64");
}

TEST(Rtl, TheExtremesReduced) {
  // opaque data, a grazing view, the strongest perspective, volumes that are not cubes
  for (const char* s : {"opaque", "grazing", "extreme-perspective"}) {
    const std::string scene = std::string("builtin:") + s;
    expect_clean(rtl_run(scene, {"volume.size=32", "hardware.pipelines=2", "kernel.name=lagrange2"}, lockstep()), scene,
                 "np2_m2_v32");
  }
  expect_clean(rtl_run("builtin:fig11a", {"volume.name=blobs", "volume.size=[32,8,20]", "hardware.pipelines=2"},
                       lockstep()),
               "32x8x20", "np2_m2_v32");
}

// A checkerboard that fills its box (the phantom's corner cell is opaque): the border slots at the
// rtl level, along every principal axis from either side.
TEST(Rtl, TheBorderSlotsOfAVolumeThatFillsItsBox) {
  for (const auto& v : kViews)
    expect_clean(rtl_run("builtin:fig11b", with({"volume.size=30", "volume.period=4", "hardware.pipelines=2",
                                                 "kernel.name=lagrange2", "view.image=[64,64]"},
                                                v),
                         lockstep()),
                 json(v).dump(), "np2_m2_v32");
}

TEST(Rtl, EveryFaultFailsTheRtlLevelsCrossCheck) {
  // the fault-select register of the Verilog core; saturation-off needs stage registers narrower
  // than the overshoot, which no default configuration has (its fault shows at the cycle level)
  const std::vector<std::string> scene = {"volume.name=blobs", "volume.size=16", "kernel.name=lagrange3",
                                          "view.projection=perspective", "view.yaw=25", "view.pitch=10",
                                          "view.distance=3"};
  const json clean = rtl_run("builtin:demo", scene);
  ASSERT_FALSE(clean["mismatch"].get<bool>()) << clean["message"];
  for (const auto& info : hw::fault_catalogue()) {
    if (info.fault == hw::FAULT_SATURATION_OFF) continue;
    CycleOptions o;
    o.fault = info.fault;
    const json r = rtl_run("builtin:demo", scene, o);
    EXPECT_TRUE(r["mismatch"].get<bool>()) << info.name << " went unnoticed at the rtl level";
    EXPECT_EQ(r["golden_hash"], clean["golden_hash"]) << info.name << ": golden-fixed's image changed";
    std::cout << info.name << ": " << r["message"].get<std::string>() << "\n";
  }
}

TEST(RtlVectors, AFolderReplaysOnTheVerilatedCoreAndAFlippedBitFails) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("ppconv_vectors_" + std::to_string(::getpid()));
  const json w = in_child([&] {
    const Prepared p = prepare(load_scene("builtin:fig11a", {"volume.size=16", "hardware.pipelines=2"}));
    return write_vectors(p, dir.string());
  });
  ASSERT_EQ(w["configuration"], "np2_m2_v32") << w.dump();
  for (const char* f : {"README.md", "params.txt", "meta.txt", "stimulus.hex", "expected.hex", "bank0.hex", "bank1.hex"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_EQ(in_child([&] { return json(check_vectors(dir.string())); }), json("")) << "the replay differs";
  // one output bit flipped somewhere in the frame
  std::vector<std::string> lines;
  {
    std::ifstream in(dir / "expected.hex");
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  ASSERT_GT(lines.size(), 2000u);
  std::string& l = lines[1500];
  l.back() = l.back() == '1' ? '0' : '1';
  {
    std::ofstream out(dir / "expected.hex");
    for (const auto& x : lines) out << x << '\n';
  }
  const json m = in_child([&] { return json(check_vectors(dir.string())); });
  EXPECT_NE(m.get<std::string>().find("cycle 1500"), std::string::npos) << m;
  fs::remove_all(dir);
}

TEST(RtlWaves, AnRtlRunDumpsTheVerilogCoreWithASaveFileGroupedByPipelineAndStage) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("ppconv_rtl_waves_" + std::to_string(::getpid()));
  CycleOptions o = lockstep();
  o.waves.path = (dir / "core.fst").string();
  const json r = rtl_run("builtin:fig11a", {"volume.size=16", "hardware.pipelines=2"}, o);
  EXPECT_FALSE(r["mismatch"].get<bool>()) << r["message"];
  ASSERT_TRUE(fs::exists(dir / "core.fst"));
  EXPECT_GT(fs::file_size(dir / "core.fst"), 10000u);
  std::ifstream in(dir / "core.gtkw");
  const std::string gtkw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // names resolved against the dump (GTKWave's [msb:lsb] suffix): the signals are in it
  EXPECT_NE(gtkw.find("-pipe[1].j_group"), std::string::npos);
  EXPECT_NE(gtkw.find("top.core.rtl.ppconv_core.pipe[1].j_group.stage[1].W_c_v_q[63:0]"), std::string::npos) << gtkw;
  EXPECT_NE(gtkw.find("top.core.rtl.ppconv_core.pipe[0].i_group.W0_D[63:0]"), std::string::npos);
  fs::remove_all(dir);
}
