// The cycle level: ppconv_core between the voxel banks and the base-plane memory, programmed by
// the host's driver, bit-exact with golden-fixed (every sample on the trace port, every base-plane
// write, the base plane), with zero SystemC errors and warnings, its frame timing the named sums
// of core_timing.h, its ring and its address generator's requests. Every simulation runs in a
// child process of its own (in_child): SystemC elaborates once per process.
#include <gtest/gtest.h>

#include <iostream>

#include "arch_common.h"
#include "border_util.h"
#include "levels/host.h"
#include "modules/system.h"

using namespace ppconv;
using namespace ppconv::test;
using nlohmann::json;

namespace {

void expect_bit_exact(const std::string& scene, const std::vector<std::string>& sets,
                      const std::function<void(Prepared&)>& adjust = {}) {
  const json o = cycle_run(scene, sets, {}, adjust);
  EXPECT_FALSE(o["mismatch"].get<bool>()) << scene << ": " << o["message"];
  EXPECT_GT(o["samples"].get<uint64_t>(), 0u);
  EXPECT_EQ(o["errors"], 0u);
  EXPECT_EQ(o["warnings"], 0u);
  // The frame: its register writes and frame_start, then the stream; the stream reads each voxel
  // once (the banks' reads, counted), and lasts the named sums of core_timing.h.
  EXPECT_EQ(o["register_write_cycles"].get<long>(), o["writes"].get<long>() + 1);
  EXPECT_EQ(o["cycles"].get<long>(), o["register_write_cycles"].get<long>() + o["stream_cycles"].get<long>());
  EXPECT_EQ(o["reads"].get<long>() * o["Np"].get<long>(), o["voxels"].get<long>()) << "each voxel read once";
  EXPECT_EQ(o["stream_cycles"], o["stream_formula"]) << scene;
  std::cout << scene << ": " << o["samples"] << " samples bit-exact, " << o["cycles"] << " cycles = "
            << o["register_write_cycles"] << " register writes + " << o["reads"] << " reads + L " << o["latency"]
            << "\n";
}

}  // namespace

TEST(CycleBitExact, Fig11aOpaqueCubePerspectiveLagrange2) { expect_bit_exact("builtin:fig11a", {}); }
TEST(CycleBitExact, Fig11bCheckerboardPerspectiveNearest) { expect_bit_exact("builtin:fig11b", {}); }
TEST(CycleBitExact, Fig11cCheckerboardPerspectiveBox) { expect_bit_exact("builtin:fig11c", {}); }
TEST(CycleBitExact, Fig11dEnginePerspectiveLagrange3) { expect_bit_exact("builtin:fig11d", {}); }
TEST(CycleBitExact, Fig11eEngineParallelLagrange3) { expect_bit_exact("builtin:fig11e", {}); }
TEST(CycleBitExact, BrainsmallNonCubic) { expect_bit_exact("builtin:brainsmall", {}); }
TEST(CycleBitExact, EveryKernelPerspectiveFolding) {
  for (const char* k : {"nearest", "lagrange2", "lagrange3", "box", "aa-box", "aa-tent"})
    expect_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=32", "view.projection=perspective",
                                           "view.yaw=17", "view.pitch=-9", "view.distance=3", "kernel.name=" + std::string(k)});
}
TEST(CycleBitExact, MirroredSliceOrdersAndEveryAxis) {
  for (auto [y, pch] : {std::pair{160.0, 10.0}, {-100.0, 20.0}, {80.0, -30.0}, {10.0, 70.0}, {10.0, -70.0}})
    expect_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=[24,16,20]", "kernel.name=box",
                                           "view.yaw=" + std::to_string(y), "view.pitch=" + std::to_string(pch)});
}
TEST(CycleBitExact, RandomVoxelsEveryAxisBothOrders) {
  // every voxel different: a tap from the wrong voxel, row or slice shows
  for (auto [y, pch] : {std::pair{20.0, 10.0}, {200.0, 10.0}, {-100.0, 20.0}, {80.0, -30.0}, {10.0, 70.0}, {10.0, -70.0}})
    for (const char* k : {"lagrange3", "box"})
      expect_bit_exact("builtin:sphere256", {"volume.size=[24,16,20]", "kernel.name=" + std::string(k),
                                             "view.yaw=" + std::to_string(y), "view.pitch=" + std::to_string(pch)},
                       [](Prepared& p) {
                         uint32_t x = 12345;
                         for (auto& v : p.volume.data) v = uint16_t((x = x * 1103515245u + 12345u) >> 24);
                       });
}
TEST(CycleBitExact, PipelineCountsFrom1To16) {
  for (int np : {1, 2, 8, 16})
    expect_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=16", "kernel.name=lagrange3",
                                           "view.yaw=33", "hardware.pipelines=" + std::to_string(np)});
}
TEST(CycleBitExact, TheNumericalExtremes) {
  // the builtin extreme scenes (sizes reduced where the cycle level would take minutes)
  expect_bit_exact("builtin:saturated", {});
  expect_bit_exact("builtin:saturated", {"format.stage_bits=13"});                       // saturating a and b
  expect_bit_exact("builtin:saturated", {"format.stage_bits=13", "format.saturation=wrap"});  // wrapping them
  expect_bit_exact("builtin:opaque", {"volume.size=32"});
  expect_bit_exact("builtin:grazing", {"volume.size=32"});
  expect_bit_exact("builtin:extreme-perspective", {"volume.size=32"});
}
TEST(CycleBitExact, SixteenBitVoxelsAndNarrowTruncatingFormats) {
  expect_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=24", "kernel.name=lagrange3"}, [](Prepared& p) {
    for (auto& v : p.volume.data) v = uint16_t(v * 257);  // 0..65535
    p.volume.bits = 16;
    p.cfg = elaborate(p.volume.dims, 16, p.cfg.kernel, p.cfg.fmt, p.cfg.Np, p.cfg.memory_cycle_ns, p.source, 0,
                      std::max(p.fz.base_w, p.fz.base_h));
  });
  expect_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=24", "kernel.name=box", "view.yaw=150",
                                         "format.weight_frac_bits=8", "format.phase_bits=6", "format.guard_bits=2",
                                         "format.rounding=truncate", "format.lut_bits=8", "format.alpha_bits=12",
                                         "format.color_bits=10"});
}
TEST(CycleBitExact, VEqualsNp) {
  expect_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=8", "kernel.name=box", "hardware.pipelines=8"});
}

// The transparent column of 1024 slices streams its real extents, 16 x 16 x 1024, not a 1024^3 cube:
// its frame reads voxels / N_p cycles.
TEST(CycleBitExact, TransparentDeepRunsItsRealExtents) {
  const json o = cycle_run("builtin:transparent-deep", {});
  EXPECT_FALSE(o["mismatch"].get<bool>()) << o["message"];
  EXPECT_EQ(o["voxels"].get<long>(), 16L * 16 * 1024);
  EXPECT_EQ(o["reads"].get<long>(), 16L * 16 * 1024 / o["Np"].get<long>());
  EXPECT_LT(o["cycles"].get<long>(), 2 * o["reads"].get<long>());
  std::cout << "transparent-deep: " << o["cycles"] << " cycles for " << o["voxels"] << " voxels / N_p = " << o["reads"]
            << " reads (" << o["sim_s"] << " s)\n";
}

// The border slots (every sample whose taps touch the volume): the core serves them, bit-exact
// with golden-fixed's border rule, along every axis and in both slice orders.
TEST(CycleBitExact, BorderSlots) {
  for (auto [y, pch] : {std::pair{20.0, 10.0}, {200.0, 10.0}, {-100.0, 20.0}, {80.0, -30.0}})
    for (const char* k : {"lagrange2", "lagrange3", "box"})
      expect_bit_exact("builtin:sphere256", {"volume.name=cube", "volume.size=[20,16,12]", "kernel.name=" + std::string(k),
                                             "view.yaw=" + std::to_string(y), "view.pitch=" + std::to_string(pch)},
                       [](Prepared& p) {
                         for (auto& v : p.volume.data) v = 200;  // fills the volume to its faces
                         p.cfg = elaborate(p.volume.dims, 8, p.cfg.kernel, p.cfg.fmt, p.cfg.Np, p.cfg.memory_cycle_ns,
                                           p.source, 0, std::max(p.fz.base_w, p.fz.base_h), true);
                       });
}

// The volumes that fill their box (the border-slot tests' opaque cube and 0/255 checkerboard),
// along every principal axis from either side, parallel and perspective: bit-exact with
// golden-fixed, which renders them as the same volumes padded with empty voxels
// (BorderSlots.GoldenFixedAgreesWithThePaddedVolumeWithinItsFormat).
TEST(CycleBitExact, VolumesThatFillTheirBoxAlongEveryAxis) {
  using namespace ppconv::border_test;
  for (const View& v : axis_views())
    for (bool persp : {false, true}) {
      const Case c{persp ? "box" : "lagrange3", v, persp, !persp};
      expect_bit_exact("builtin:sphere256", sets(c, true), [&](Prepared& p) { fill(p, c.checker); });
    }
}

// The side band (the tags of Tables 2 and 3, the waves' sheared positions) cleared at its source
// changes no output bit.
TEST(CycleSideBand, ClearingItChangesNoOutputBit) {
  for (const auto& sets : {std::vector<std::string>{"volume.name=blobs", "volume.size=16", "kernel.name=lagrange3"},
                           std::vector<std::string>{"volume.name=blobs", "volume.size=[24,16,20]", "kernel.name=box",
                                                    "view.yaw=160", "view.pitch=10"}}) {
    CycleOptions clear;
    clear.side_band = false;
    const json a = cycle_run("builtin:sphere256", sets), b = cycle_run("builtin:sphere256", sets, clear);
    EXPECT_FALSE(a["mismatch"].get<bool>()) << a["message"];
    EXPECT_FALSE(b["mismatch"].get<bool>()) << b["message"];
    EXPECT_EQ(a["hash"], b["hash"]);
    EXPECT_EQ(a["samples"], b["samples"]);
    EXPECT_EQ(a["cycles"], b["cycles"]);
  }
}

// Two frames with different views of one volume run back to back in one elaboration (the core
// built for the larger): each bit-exact, the register writes between them counted in the second.
TEST(CycleFrames, TwoViewsBackToBackInOneElaboration) {
  const json j = in_child([] {
    const Prepared a = prepare(load_scene("builtin:sphere256", {"volume.name=blobs", "volume.size=16", "view.yaw=20"}));
    const Prepared b = prepare(load_scene("builtin:sphere256", {"volume.name=blobs", "volume.size=16", "view.yaw=160",
                                                               "view.pitch=-20", "view.projection=perspective",
                                                               "view.distance=4"}));
    const CycleResult r = run_cycle_frames({&a, &b});
    json frames = json::array();
    for (const auto& f : r.frames)
      frames.push_back({{"cycles", f.cycles}, {"register_write_cycles", f.register_write_cycles},
                        {"stream_cycles", f.stream_cycles}, {"samples", f.samples}, {"mismatch", f.mismatch},
                        {"message", f.first_mismatch}});
    return json{{"frames", frames}, {"errors", r.sc_errors}};
  });
  ASSERT_EQ(j["frames"].size(), 2u);
  for (const auto& f : j["frames"]) {
    EXPECT_FALSE(f["mismatch"].get<bool>()) << f["message"];
    EXPECT_GT(f["samples"].get<long>(), 0);
    EXPECT_GT(f["register_write_cycles"].get<long>(), 1);
    EXPECT_EQ(f["cycles"].get<long>(), f["register_write_cycles"].get<long>() + f["stream_cycles"].get<long>());
  }
  EXPECT_EQ(j["errors"], 0u);
}

// Watches the address generator's requests against the skewed memory's layout: what a bank sees
// at clock edge E was asked at E - 1, for stream cycle E - 1 - (the frame's first edge) - PREAMBLE.
TEST(AddressGenerator, EveryRequestIsTheLayoutsWordOfItsVoxel) {
  for (const auto& sets : {std::vector<std::string>{"volume.size=[16,12,8]", "view.yaw=150", "view.pitch=-30"},
                           std::vector<std::string>{"volume.size=[16,12,8]", "view.yaw=80", "view.pitch=20"},
                           std::vector<std::string>{"volume.size=[16,12,8]", "view.yaw=10", "view.pitch=70"}}) {
    const json j = in_child([&] {
      const Prepared p = prepare(load_scene("builtin:sphere256", sets));
      const FrameProgram prog = program_of(p);
      const int Np = p.cfg.Np;
      const long ext_i = prog.get(hw::EXT_I), ext_j = prog.get(hw::EXT_J), row = prog.get(hw::ROW_CYCLES),
                 slice = prog.get(hw::SLICE_CYCLES), pre = prog.get(hw::PREAMBLE), reads = prog.read_cycles();
      const int d = p.fz.mirror_k ? -1 : 1;
      const long c0 = (ext_i - prog.get(hw::ADDR_VI0)) % ext_i;
      long checked = 0, wrong = 0, count = 0;
      std::string first;
      std::unique_ptr<sc_core::sc_module> mon;
      struct Mon : sc_core::sc_module {
        sc_core::sc_in<bool> clk{"clk"};
        std::function<void()> f;
        explicit Mon(sc_core::sc_module_name n) : sc_module(n) {
          SC_HAS_PROCESS(Mon);
          SC_METHOD(tick);
          sensitive << clk.pos();
          dont_initialize();
        }
        void tick() { f(); }
      };
      CycleOptions o;
      o.cross_check = false;
      o.on_elaborate = [&](hw::System& sys, Host& host) {
        auto* m = new Mon("request_monitor");
        mon.reset(m);
        m->clk(sys.clk_i);
        m->f = [&, &sys = sys, &host = host] {
          const long start = host.frames()[0].start;
          const long e = long(std::llround(sc_core::sc_time_stamp() / sc_core::sc_time(p.cfg.memory_cycle_ns, sc_core::SC_NS)));
          if (start < 0 || e < start + 2) return;
          const long t = e - 1 - (start + 1) - pre;
          for (int n = 0; n < Np; ++n) {
            const uint32_t got = sys.bank_req[size_t(n)].read();
            if (t < 0 || t >= reads) {
              wrong += got != 0;
              continue;
            }
            // the voxel virtual pipeline p reads in stream cycle t: skew m = g N_p + p of row (r, k)
            const int pv = d > 0 ? n : Np - 1 - n;
            const long k = t / slice, r = (t % slice) / row, g = t % row;
            long vi = (g * Np + pv - (r + k + c0)) % ext_i;
            if (vi < 0) vi += ext_i;
            const long ri = d > 0 ? vi : ext_i - 1 - vi, rj = d > 0 ? r : ext_j - 1 - r;
            const long zk = p.fz.mirror_k ? p.fz.Nk - 1 - k : k;
            int xyz[3];
            xyz[p.fz.axis_i] = int(ri);
            xyz[p.fz.axis_j] = int(rj);
            xyz[p.fz.axis_k] = int(zk);
            ++checked;
            const bool ok = p.cfg.layout.bank(xyz[0], xyz[1], xyz[2]) == n &&
                            got == hw::bank_req(true, uint32_t(p.cfg.layout.word(xyz[0], xyz[1], xyz[2])));
            if (!ok && wrong++ == 0) first = "stream cycle " + std::to_string(t) + " bank " + std::to_string(n);
            count += ok;
          }
        };
      };
      run_cycle_level(p, o);
      return json{{"checked", checked}, {"wrong", wrong}, {"first", first}, {"expected", reads * Np},
                  {"mirrored", p.fz.mirror_k}};
    });
    EXPECT_EQ(j["wrong"], 0) << json(sets).dump() << ": " << j["first"];
    EXPECT_EQ(j["checked"], j["expected"]) << "the whole frame was watched";
  }
}

TEST(Ring, LateralLinksBindOnlyTheTwoNeighbours) {
  const json j = in_child([] {
    const Prepared p = prepare(load_scene("builtin:sphere256", {"volume.size=16", "hardware.pipelines=8"}));
    json links = json::array();
    CycleOptions o;
    o.cross_check = false;
    o.max_cycles = 1;
    o.on_elaborate = [&](hw::System& sys, Host&) {
      for (int n = 0; n < 8; ++n) {
        auto* right = sys.cycle_core().pipe[size_t(n)].from_right_i.get_interface();
        auto* left = sys.cycle_core().pipe[size_t(n)].from_left_i.get_interface();
        int r = -1, l = -1;
        for (int m = 0; m < 8; ++m) {
          if (right == &sys.cycle_core().lateral[size_t(m)]) r = m;
          if (left == &sys.cycle_core().lateral[size_t(m)]) l = m;
        }
        links.push_back({r, l});
      }
    };
    run_cycle_level(p, o);
    return links;
  });
  for (int n = 0; n < 8; ++n) {
    EXPECT_EQ(j[size_t(n)][0], (n + 1) % 8) << "pipe " << n << "'s right neighbour";
    EXPECT_EQ(j[size_t(n)][1], (n + 7) % 8) << "pipe " << n << "'s left neighbour";
  }
}
