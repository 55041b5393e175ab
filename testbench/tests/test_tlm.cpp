// The tlm level: the architecture's blocks as loosely-timed TLM-2.0, on the core's own arithmetic.
// Its base plane is bit-exact with golden-fixed, its sample count is golden-fixed's, its cycle
// estimate equals the cycle level's measured count, it raises no SystemC report, and the image
// really comes out of the bank targets. Every simulation runs in a child process of its own
// (in_child): SystemC elaborates once per process.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <iostream>
#include <thread>

#include "golden/shearwarp.h"
#include "frontend/render.h"
#include "border_util.h"
#include "levels/cycle_level.h"
#include "levels/child.h"
#include "levels/tlm_level.h"

using namespace ppconv;
using nlohmann::json;

namespace {

const std::vector<std::string> kBlobs = {"volume.name=blobs", "volume.size=[24,16,20]", "kernel.name=box"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

json tlm_result_json(const TlmResult& t) {
  return json{{"estimate", t.cycles_estimate},
              {"reads", t.reads},
              {"latency", t.latency},
              {"samples", t.samples},
              {"errors", t.sc_errors},
              {"warnings", t.sc_warnings},
              {"transactions", t.transactions},
              {"bank_transactions", t.bank_transactions},
              {"row_transactions", t.row_transactions},
              {"gathers", t.gather_transactions},
              {"words_read", t.words_read},
              {"bank_words", t.bank_words},
              {"failure", t.failure},
              {"frame_done", t.frame_done},
              {"wall_s", t.wall_s}};
}

// Runs the tlm level and golden-fixed on one scene, in a child, and compares their base planes.
json tlm_vs_golden(const std::string& scene, const std::vector<std::string>& sets, const TlmOptions& opt = {},
                   const std::function<void(Prepared&)>& tweak = {}) {
  return in_child([&] {
    Prepared p = prepare(load_scene(scene, sets));
    if (tweak) tweak(p);
    const TlmResult t = run_tlm_level(p, opt);
    const auto gold = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border);
    const ImageError e = compare_images(t.baseplane, gold.baseplane);
    json j = tlm_result_json(t);
    j["max_abs"] = e.max_abs;
    j["golden_samples"] = gold.samples;
    j["Np"] = p.cfg.Np;
    j["voxels"] = p.cfg.frame_voxels(p.fz);
    j["rows"] = long(p.cfg.layout.ext[size_t(p.fz.axis_j)]) * p.fz.Nk;  // the streamed rows
    j["layout_bank_words"] = p.cfg.layout.bank_words();
    return j;
  });
}

// 16-bit voxels (the banks' words are then 2 bytes): the volume scaled to 0..65535.
void sixteen_bits(Prepared& p) {
  for (auto& v : p.volume.data) v = uint16_t(v * 257);
  p.volume.bits = 16;
  p.cfg = elaborate(p.volume.dims, 16, p.cfg.kernel, p.cfg.fmt, p.cfg.Np, p.cfg.memory_cycle_ns, p.source, p.cfg.V,
                    std::max(p.fz.base_w, p.fz.base_h), p.cfg.border);
}

void expect_tlm_bit_exact(const std::string& scene, const std::vector<std::string>& sets,
                          const std::function<void(Prepared&)>& tweak = {}) {
  const json j = tlm_vs_golden(scene, sets, {}, tweak);
  const long Np = j["Np"], voxels = j["voxels"], rows = j["rows"];
  EXPECT_EQ(j["failure"], "") << scene;
  EXPECT_TRUE(j["frame_done"].get<bool>()) << scene;
  EXPECT_EQ(j["max_abs"].get<double>(), 0.0) << scene << ": the base plane differs from golden-fixed";
  EXPECT_GT(j["samples"].get<uint64_t>(), 0u) << scene;
  EXPECT_EQ(j["samples"], j["golden_samples"]) << scene;
  EXPECT_EQ(j["errors"], 0u) << scene;
  EXPECT_EQ(j["warnings"], 0u) << scene;
  // the access order: the streamed rows, one READ per bank and row, voxels/N_p read cycles, each
  // word once
  EXPECT_EQ(j["reads"].get<long>(), voxels / Np) << scene;
  EXPECT_EQ(j["bank_transactions"].get<long>(), rows * Np) << scene;
  EXPECT_EQ(j["row_transactions"].get<long>(), rows) << scene;
  EXPECT_EQ(j["words_read"].get<long>(), voxels) << scene;
  EXPECT_EQ(j["bank_words"], j["layout_bank_words"]) << scene;
  std::cout << scene << ": " << j["samples"] << " samples bit-exact, estimate " << j["estimate"] << " = " << j["reads"]
            << " reads + L " << j["latency"] << " + register writes, " << j["transactions"] << " transactions ("
            << j["gathers"] << " gathers), " << j["wall_s"].get<double>() * 1e3 << " ms\n";
}

json cycle_level(const std::string& scene, const std::vector<std::string>& sets) {
  return in_child([&] {
    const Prepared p = prepare(load_scene(scene, sets));
    const CycleResult r = run_cycle_level(p);
    const CycleFrame& f = r.frame();
    return json{{"cycles", f.cycles},     {"reads", f.read_cycles},      {"latency", f.latency},
                {"mismatch", r.mismatch}, {"message", r.first_mismatch}, {"samples", f.samples},
                {"wall_s", r.wall_s}};
  });
}

}  // namespace

// ------------------------------------------------------------------------ bit-exactness

TEST(TlmBitExact, Fig11aOpaqueCubePerspectiveLagrange2) { expect_tlm_bit_exact("builtin:fig11a", {}); }
TEST(TlmBitExact, Fig11cCheckerboardPerspectiveBox) { expect_tlm_bit_exact("builtin:fig11c", {}); }
TEST(TlmBitExact, PerspectiveBoxKernelBlobs) {
  expect_tlm_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=32", "view.projection=perspective",
                                             "view.yaw=17", "view.pitch=-9", "view.distance=3", "kernel.name=box"});
}
TEST(TlmBitExact, MirroredViewYaw160) {
  expect_tlm_bit_exact("builtin:sphere256", with(kBlobs, {"view.yaw=160", "view.pitch=10"}));
}
TEST(TlmBitExact, MirroredSliceOrdersAndEveryAxis) {
  for (auto [y, pch] : {std::pair{-100.0, 20.0}, {80.0, -30.0}, {10.0, 70.0}, {10.0, -70.0}, {200.0, 5.0}})
    expect_tlm_bit_exact("builtin:sphere256",
                         with(kBlobs, {"view.yaw=" + std::to_string(y), "view.pitch=" + std::to_string(pch)}));
}
TEST(TlmBitExact, VolumesThatFillTheirBoxAlongEveryAxis) {
  using namespace ppconv::border_test;
  for (const View& v : axis_views())
    for (bool persp : {false, true}) {
      const Case c{persp ? "lagrange2" : "lagrange3", v, persp, persp};
      expect_tlm_bit_exact("builtin:sphere256", sets(c, true), [&](Prepared& p) { fill(p, c.checker); });
    }
}
TEST(TlmBitExact, NonCubicVolume) { expect_tlm_bit_exact("builtin:sphere256", kBlobs); }
TEST(TlmBitExact, OnePipeline) { expect_tlm_bit_exact("builtin:fig11a", {"hardware.pipelines=1"}); }
TEST(TlmBitExact, EightPipelines) { expect_tlm_bit_exact("builtin:fig11a", {"hardware.pipelines=8"}); }
TEST(TlmBitExact, PipelineCountsFrom1To16) {
  for (int np : {1, 2, 8, 16})
    expect_tlm_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=16", "kernel.name=lagrange3",
                                               "view.yaw=33", "hardware.pipelines=" + std::to_string(np)});
}
TEST(TlmBitExact, EveryKernelPerspective) {
  for (const char* k : {"nearest", "lagrange2", "lagrange3", "box", "aa-box", "aa-tent"})
    expect_tlm_bit_exact("builtin:sphere256",
                         {"volume.name=blobs", "volume.size=32", "view.projection=perspective", "view.yaw=17",
                          "view.pitch=-9", "view.distance=3", "kernel.name=" + std::string(k)});
}
TEST(TlmBitExact, VEqualsNpAndPaddedV) {
  expect_tlm_bit_exact("builtin:sphere256",
                       {"volume.name=blobs", "volume.size=8", "kernel.name=box", "hardware.pipelines=8"});
  expect_tlm_bit_exact("builtin:sphere256", with(kBlobs, {"hardware.V=32", "view.yaw=160"}));
}
TEST(TlmBitExact, SixteenBitVoxels) {
  expect_tlm_bit_exact("builtin:sphere256", with(kBlobs, {"view.yaw=160", "view.pitch=10", "kernel.name=lagrange3"}),
                       sixteen_bits);
  expect_tlm_bit_exact("builtin:sphere256", with(kBlobs, {"view.yaw=10", "view.pitch=70"}), sixteen_bits);
}
// The formats change the passes' arithmetic (32-bit sums where the weights bound them, 64-bit
// otherwise) and the compositor's shortcuts: every one bit-exact.
TEST(TlmBitExact, NarrowWideTruncatingAndWrappingFormats) {
  for (const std::vector<std::string>& fmt :
       {std::vector<std::string>{"format.weight_frac_bits=8", "format.phase_bits=6", "format.guard_bits=2"},
        {"format.weight_frac_bits=14", "format.phase_bits=12", "format.guard_bits=6"},
        {"format.rounding=truncate", "format.lut_bits=8", "format.alpha_bits=12", "format.color_bits=10"},
        {"format.saturation=wrap"}}) {
    expect_tlm_bit_exact("builtin:sphere256", with(with(kBlobs, {"view.yaw=160", "kernel.name=lagrange3"}), fmt));
    expect_tlm_bit_exact("builtin:sphere256", with(with(kBlobs, {"view.yaw=30", "kernel.name=box"}), fmt),
                         sixteen_bits);
  }
}
TEST(TlmBitExact, Fig11dEngine256Lagrange3) { expect_tlm_bit_exact("builtin:fig11d", {}); }
TEST(TlmBitExact, BrainsmallNonCubic) { expect_tlm_bit_exact("builtin:brainsmall", {}); }

// ------------------------------------------------------------------------ cycle estimate

// The estimate (the sum of the annotated delays) against the cycle level's measured count, each
// in its own child. Prints the difference; it is 0 when the derivation of L is right.
TEST(TlmCycleEstimate, EqualsTheCycleLevelsMeasuredCount) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> scenes = {
      {"builtin:fig11a", {}},
      {"builtin:sphere256", {"volume.name=blobs", "volume.size=16", "kernel.name=lagrange2", "view.yaw=25"}},
      {"builtin:sphere256", with(kBlobs, {"view.yaw=160", "view.pitch=10"})},
      {"builtin:sphere256",
       {"volume.name=blobs", "volume.size=16", "kernel.name=lagrange3", "view.yaw=33", "hardware.pipelines=8"}},
      {"builtin:sphere256", {"volume.name=blobs", "volume.size=16", "kernel.name=nearest", "hardware.pipelines=1"}},
      {"builtin:sphere256",
       {"volume.name=blobs", "volume.size=16", "view.projection=perspective", "view.distance=3", "kernel.name=aa-tent",
        "hardware.pipelines=2"}},
  };
  for (const auto& [scene, sets] : scenes) {
    const json t = tlm_vs_golden(scene, sets);
    const json c = cycle_level(scene, sets);
    ASSERT_FALSE(c["mismatch"].get<bool>()) << c["message"];
    const long diff = t["estimate"].get<long>() - c["cycles"].get<long>();
    std::cout << scene << " " << json(sets).dump() << ": tlm estimate " << t["estimate"] << ", cycle level measured "
              << c["cycles"] << " (difference " << diff << "); L " << t["latency"] << " vs " << c["latency"] << "\n";
    EXPECT_EQ(diff, 0) << "the tlm cycle estimate is " << diff << " cycles off the cycle level's count";
    EXPECT_EQ(t["reads"], c["reads"]);
    EXPECT_EQ(t["samples"], c["samples"]);
  }
}

// ------------------------------------------------------------------------ host threads

// The convolution block's arithmetic on one host thread or two (the SystemC thread and a worker
// compositing behind it): the same base-plane bits, samples and estimate, run after run.
TEST(TlmHostThreads, OneOrTwoThreadsGiveTheSameBits) {
  const std::vector<std::vector<std::string>> scenes = {
      {"volume.name=blobs", "volume.size=32", "view.projection=perspective", "view.yaw=17", "view.pitch=-9",
       "view.distance=3", "kernel.name=aa-tent"},
      with(kBlobs, {"view.yaw=160", "view.pitch=10", "kernel.name=lagrange3"}),
      {"volume.name=blobs", "volume.size=16", "hardware.pipelines=8", "kernel.name=nearest"},
      {"volume.size=64"},
  };
  for (const auto& sets : scenes) {
    std::vector<json> runs;
    for (int threads : {1, 2, 2, 2}) {
      TlmOptions o;
      o.threads = threads;
      runs.push_back(in_child([&] {
        const Prepared p = prepare(load_scene("builtin:sphere256", sets));
        const TlmResult t = run_tlm_level(p, o);
        const auto gold = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border);
        // every pixel's bits
        uint64_t h = 1469598103934665603ull;
        for (const auto& px : t.baseplane.px)
          for (float f : px) {
            uint32_t u;
            std::memcpy(&u, &f, 4);
            h = (h ^ u) * 1099511628211ull;
          }
        return json{{"threads", t.threads},
                    {"hash", h},
                    {"samples", t.samples},
                    {"estimate", t.cycles_estimate},
                    {"failure", t.failure},
                    {"max_abs", compare_images(t.baseplane, gold.baseplane).max_abs}};
      }));
    }
    EXPECT_EQ(runs[0]["threads"], 1) << json(sets).dump();
    for (const json& r : runs) {
      EXPECT_EQ(r["failure"], "") << json(sets).dump();
      EXPECT_EQ(r["max_abs"].get<double>(), 0.0) << json(sets).dump() << " " << r["threads"] << " threads";
      EXPECT_EQ(r["hash"], runs[0]["hash"]) << json(sets).dump() << " " << r["threads"] << " threads";
      EXPECT_EQ(r["samples"], runs[0]["samples"]) << json(sets).dump();
      EXPECT_EQ(r["estimate"], runs[0]["estimate"]) << json(sets).dump();
    }
    if (std::thread::hardware_concurrency() >= 2) {
      EXPECT_EQ(runs[1]["threads"], 2);
    }
  }
}

// ------------------------------------------------------------------------ the data path

// Corrupting one word of one bank through the target's debug port changes the image, and
// exactly into golden-fixed's image of the volume with that voxel changed: the data the
// convolution block uses come out of the bank targets, from the voxel's skewed address.
TEST(TlmBanks, TheImageComesFromTheBankTargets) {
  for (const auto& sets : {with(kBlobs, {"view.yaw=160", "view.pitch=10"}), with(kBlobs, {"view.yaw=30"}),
                           std::vector<std::string>{"volume.name=blobs", "volume.size=16", "hardware.pipelines=8",
                                                    "kernel.name=lagrange3"}}) {
    for (int bits : {8, 16}) {
      const json j = in_child([&] {
        Prepared p = prepare(load_scene("builtin:sphere256", sets));
        if (bits == 16) sixteen_bits(p);
        // a voxel that shows in golden-fixed's image when changed to a value far from its own
        const auto clean = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border);
        const int vmax = p.volume.max_value();
        int xyz[3] = {0, 0, 0};
        uint16_t now = 0;
        ShearWarpResult dirty;
        double effect = 0;
        for (int c = 1; c < 8 && effect == 0; ++c) {
          for (int a = 0; a < 3; ++a) xyz[a] = p.volume.dims[size_t(a)] * c / 8;
          uint16_t& v = p.volume.at(xyz[0], xyz[1], xyz[2]);
          const uint16_t old = v;
          now = uint16_t(old > vmax / 2 ? 0 : vmax);
          v = now;
          dirty = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border);
          v = old;
          effect = compare_images(clean.baseplane, dirty.baseplane).max_abs;
        }
        TlmOptions o;
        o.pokes.push_back({p.cfg.layout.bank(xyz[0], xyz[1], xyz[2]), p.cfg.layout.word(xyz[0], xyz[1], xyz[2]), now});
        const TlmResult t = run_tlm_level(p, o);
        return json{{"vs_clean", compare_images(t.baseplane, clean.baseplane).max_abs},
                    {"vs_dirty", compare_images(t.baseplane, dirty.baseplane).max_abs},
                    {"golden_effect", effect},
                    {"errors", t.sc_errors},
                    {"warnings", t.sc_warnings}};
      });
      ASSERT_GT(j["golden_effect"].get<double>(), 0.0) << "the chosen voxel does not show in the image";
      EXPECT_GT(j["vs_clean"].get<double>(), 0.0) << "corrupting a bank word did not change the tlm image";
      EXPECT_EQ(j["vs_dirty"].get<double>(), 0.0) << "the tlm image is not golden-fixed's of the corrupted volume";
      EXPECT_EQ(j["errors"], 0u);
      EXPECT_EQ(j["warnings"], 0u);
    }
  }
}

// Both kinds of READ are exercised: plain bursts when the sheared i axis is storage x and the
// slices run forward, gathers otherwise.
TEST(TlmBanks, PlainBurstsAndGathers) {
  const json fwd = tlm_vs_golden("builtin:sphere256", with(kBlobs, {"view.yaw=0", "view.pitch=0"}));
  const json other = tlm_vs_golden("builtin:sphere256", with(kBlobs, {"view.yaw=10", "view.pitch=70"}));
  EXPECT_EQ(fwd["max_abs"].get<double>(), 0.0);
  EXPECT_EQ(other["max_abs"].get<double>(), 0.0);
  EXPECT_LT(fwd["gathers"].get<long>(), fwd["bank_transactions"].get<long>());
  EXPECT_GT(other["gathers"].get<long>(), 0);
}

// The front door: the registered level fills the report's fields.
TEST(TlmLevel, RegisteredWithTheFrontDoor) {
  const json j = in_child([] {
    const Prepared p = prepare(load_scene("builtin:sphere256", {"volume.name=blobs", "volume.size=16"}));
    const RenderRun r = render_level(p, "tlm", false, 1);
    const json rep = make_report(p, r);
    return json{{"failure", r.failure ? *r.failure : ""},
                {"cycles", r.cycles ? *r.cycles : -1},
                {"extra", r.extra},
                {"report_cycles", rep["cycles"]}};
  });
  EXPECT_EQ(j["failure"], "");
  EXPECT_GT(j["cycles"].get<long>(), 0);
  EXPECT_EQ(j["report_cycles"], j["cycles"]);
  EXPECT_EQ(j["extra"]["cross_check"]["result"], "bit-exact");
  EXPECT_EQ(j["extra"]["tlm"]["cycle_estimate"], j["cycles"]);
  EXPECT_GT(j["extra"]["tlm"]["transactions"].get<long>(), 0);
  EXPECT_GT(j["extra"]["tlm"]["quantum_ns"].get<double>(), 0.0);
}
