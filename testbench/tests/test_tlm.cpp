// The tlm level (SPEC section 4): the architecture's blocks as loosely-timed TLM-2.0. Its base
// plane is bit-exact with golden-fixed, its sample count is golden-fixed's, its cycle estimate is
// V^3/N_p + L and equals the cycle level's measured count, it raises no SystemC report, the
// banks hold the cycle level's skewed layout, and the image really comes out of the bank
// targets. Every simulation runs in a child process of its own (in_child): SystemC elaborates
// once per process.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <iostream>
#include <thread>

#include "golden/shearwarp.h"
#include "modules/tlm_initiator.h"
#include "modules/tlm_top.h"
#include "frontend/render.h"
#include "levels/cycle_level.h"
#include "levels/tables.h"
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
              {"latency_derived", t.latency_derived},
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
    const auto gold = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer);
    const ImageError e = compare_images(t.baseplane, gold.baseplane);
    const arch::Geometry g = arch::make_geometry(p.cfg, p.fz);
    json j = tlm_result_json(t);
    j["max_abs"] = e.max_abs;
    j["golden_samples"] = gold.samples;
    j["V"] = g.V;
    j["Np"] = g.Np;
    j["read_cycles"] = long(g.read_cycles());
    j["preamble"] = g.preamble_cycles();
    // L derived independently here: preamble + 3 + the three groups' A + (M - 1)(1 + period) + 1
    j["L"] = g.preamble_cycles() + 3 + 3 * (g.A + 1) + long(g.M - 1) * (3 + g.cycles_per_row + g.cycles_per_slice);
    return j;
  });
}

// 16-bit voxels (the banks' words are then 2 bytes): the volume scaled to 0..65535.
void sixteen_bits(Prepared& p) {
  for (auto& v : p.volume.data) v = uint16_t(v * 257);
  p.volume.bits = 16;
  p.cfg.fmt.voxel_bits = 16;
}

void expect_tlm_bit_exact(const std::string& scene, const std::vector<std::string>& sets,
                          const std::function<void(Prepared&)>& tweak = {}) {
  const json j = tlm_vs_golden(scene, sets, {}, tweak);
  const long V = j["V"], Np = j["Np"];
  EXPECT_EQ(j["failure"], "") << scene;
  EXPECT_TRUE(j["frame_done"].get<bool>()) << scene;
  EXPECT_EQ(j["max_abs"].get<double>(), 0.0) << scene << ": the base plane differs from golden-fixed";
  EXPECT_GT(j["samples"].get<uint64_t>(), 0u) << scene;
  EXPECT_EQ(j["samples"], j["golden_samples"]) << scene;
  EXPECT_EQ(j["errors"], 0u) << scene;
  EXPECT_EQ(j["warnings"], 0u) << scene;
  // the access order: V^2 rows, one READ per bank and row, V^3/N_p read cycles, each word once
  EXPECT_EQ(j["reads"].get<long>(), V * V * V / Np) << scene;
  EXPECT_EQ(j["bank_transactions"].get<long>(), V * V * Np) << scene;
  EXPECT_EQ(j["row_transactions"].get<long>(), V * V) << scene;
  EXPECT_EQ(j["words_read"].get<long>(), V * V * V) << scene;
  EXPECT_EQ(j["bank_words"].get<long>(), V * V * V / Np) << scene;
  // the cycle estimate: V^3/N_p + L
  EXPECT_EQ(j["latency_derived"], j["L"]) << scene;
  EXPECT_EQ(j["estimate"].get<long>(), V * V * V / Np + j["L"].get<long>()) << scene;
  std::cout << scene << ": " << j["samples"] << " samples bit-exact, estimate " << j["estimate"] << " = " << j["reads"]
            << " + L " << j["L"] << ", " << j["transactions"] << " transactions (" << j["gathers"] << " gathers), "
            << j["wall_s"].get<double>() * 1e3 << " ms\n";
}

json cycle_level(const std::string& scene, const std::vector<std::string>& sets) {
  return in_child([&] {
    const Prepared p = prepare(load_scene(scene, sets));
    const CycleResult r = run_cycle_level(p);
    return json{{"cycles", r.cycles},     {"reads", r.read_cycles},      {"latency", r.latency},
                {"mismatch", r.mismatch}, {"message", r.first_mismatch}, {"samples", r.samples},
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

// Loosely timed: the quantum changes how often the initiator syncs, never the estimate or the image.
TEST(TlmCycleEstimate, IndependentOfTheGlobalQuantum) {
  const std::vector<std::string> sets = {"volume.name=blobs", "volume.size=16", "kernel.name=lagrange3", "view.yaw=33"};
  json ref;
  for (double q : {1.0, 7.0, 0.0, 1e9}) {
    TlmOptions o;
    o.quantum_cycles = q;
    const json j = tlm_vs_golden("builtin:sphere256", sets, o);
    EXPECT_EQ(j["max_abs"].get<double>(), 0.0) << "quantum " << q;
    if (ref.is_null()) ref = j;
    EXPECT_EQ(j["estimate"], ref["estimate"]) << "quantum " << q;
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
        const auto gold = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer);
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

TEST(TlmBanks, HoldTheCycleLevelsSkewedLayout) {
  // MemoryBank::load's layout: voxel (x, y, z) in bank bank_of(x, y, z) at index_of(x, y, z),
  // every other word (the padding of the V^3 cube) 0. Read back over the debug ports.
  for (int bits : {8, 16}) {
    for (const auto& sets :
         {with(kBlobs, {"view.yaw=160", "view.pitch=10"}), with(kBlobs, {"view.yaw=80", "view.pitch=-30"}),
          std::vector<std::string>{"volume.name=blobs", "volume.size=16", "hardware.pipelines=8"}}) {
      const json j = in_child([&] {
        Prepared p = prepare(load_scene("builtin:sphere256", sets));
        if (bits == 16) sixteen_bits(p);
        arch::TlmTop top("tlm_top", p);
        const arch::Geometry& g = top.geo;
        std::vector<std::vector<int>> want(size_t(g.Np), std::vector<int>(size_t(g.read_cycles()), 0));
        long placed = 0;
        for (int z = 0; z < p.volume.dims[2]; ++z)
          for (int y = 0; y < p.volume.dims[1]; ++y)
            for (int x = 0; x < p.volume.dims[0]; ++x) {
              const int xyz[3] = {x, y, z};
              int& w = want[size_t(g.bank_of(xyz))][size_t(g.index_of(xyz))];
              placed += w == 0 ? 1 : 0;
              w = 1 + p.volume.at(x, y, z);  // 0: padding
            }
        long differ = 0, words = 0, padding = 0;
        for (int n = 0; n < g.Np; ++n)
          for (size_t i = 0; i < want[size_t(n)].size(); ++i, ++words) {
            const int w = want[size_t(n)][i];
            padding += w == 0;
            differ += top.peek(n, long(i)) != (w == 0 ? 0 : w - 1);
          }
        return json{{"differ", differ},
                    {"words", words},
                    {"padding", padding},
                    {"placed", placed},
                    {"voxels", long(p.volume.voxels())},
                    {"loaded", top.loaded_bytes()},
                    {"bank_words", long(top.bank[0].size())},
                    {"V", g.V},
                    {"Np", g.Np},
                    {"word_bytes", top.word_bytes}};
      });
      const long V = j["V"], Np = j["Np"];
      EXPECT_EQ(j["differ"], 0) << json(sets).dump() << " " << bits << "-bit";
      EXPECT_EQ(j["word_bytes"], bits / 8);
      EXPECT_EQ(j["placed"], j["voxels"]) << "two voxels share a word";
      EXPECT_EQ(j["words"].get<long>(), V * V * V);
      EXPECT_EQ(j["bank_words"].get<long>(), V * V * V / Np);
      EXPECT_EQ(j["padding"].get<long>(), V * V * V - j["voxels"].get<long>());
      EXPECT_EQ(j["loaded"].get<long>(), j["word_bytes"].get<long>() * j["words"].get<long>());
    }
  }
}

// The initiator's incremental addresses are equation 11 of the voxel's storage coordinates, in
// the bank of equation 10, for every row and bank of several views.
TEST(TlmAddressGenerator, RowIndicesAreEquation11InTheRightBank) {
  for (const auto& sets :
       {with(kBlobs, {"view.yaw=160", "view.pitch=10"}), with(kBlobs, {"view.yaw=-100", "view.pitch=20"}),
        with(kBlobs, {"view.yaw=10", "view.pitch=70"}), with(kBlobs, {"view.yaw=10", "view.pitch=-70"}),
        with(kBlobs, {"hardware.pipelines=4"})}) {
    const Prepared p = prepare(load_scene("builtin:sphere256", sets));
    const arch::Geometry g = arch::make_geometry(p.cfg, p.fz);
    std::vector<int64_t> ix(size_t(g.cycles_per_row));
    long wrong_index = 0, wrong_bank = 0;
    for (int k = 0; k < g.V; ++k)
      for (int r = 0; r < g.V; ++r)
        for (int n = 0; n < g.Np; ++n) {
          arch::tlm_row_indices(g, r, k, n, ix.data());
          const int pp = g.bank_of_pipe(n);
          for (int b = 0; b < g.cycles_per_row; ++b) {
            const int m = b * g.Np + pp, vi = arch::mod(long(m) - g.rot(r, k), g.V);
            int xyz[3];
            g.storage(g.real(vi), g.real(r), k, xyz);
            wrong_index += ix[size_t(b)] != g.index_of(xyz);
            wrong_bank += g.bank_of(xyz) != n;
          }
        }
    EXPECT_EQ(wrong_index, 0) << json(sets).dump();
    EXPECT_EQ(wrong_bank, 0) << json(sets).dump();
  }
}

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
        const arch::Geometry g = arch::make_geometry(p.cfg, p.fz);
        // a voxel that shows in golden-fixed's image when changed to a value far from its own
        const auto clean = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer);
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
          dirty = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer);
          v = old;
          effect = compare_images(clean.baseplane, dirty.baseplane).max_abs;
        }
        TlmOptions o;
        o.pokes.push_back({g.bank_of(xyz), g.index_of(xyz), now});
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
  EXPECT_EQ(j["extra"]["tlm"]["cycle_level_formula"]["estimate_minus_formula"], 0);
  EXPECT_GT(j["extra"]["tlm"]["transactions"].get<long>(), 0);
  EXPECT_GT(j["extra"]["tlm"]["quantum_ns"].get<double>(), 0.0);
}
