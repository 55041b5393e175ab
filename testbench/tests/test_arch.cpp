// The architecture at the cycle level (SPEC section 3, issue 3): the paper's Tables 1-4 from
// simulation, the skewed memory, the ring, bit-exactness with golden-fixed, the frame cycle
// count, and a regression that can fail (mutations). Every simulation runs in a child process
// of its own (in_child): SystemC elaborates once per process.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <random>
#include <set>

#include "modules/address_generator.h"
#include "modules/top.h"
#include "frontend/render.h"
#include "levels/cycle_level.h"
#include "levels/tables.h"

using namespace ppconv;
using nlohmann::json;

namespace {

json vector_file(const std::string& name) {
  std::ifstream in(std::string(PPCONV_SOURCE_DIR) + "/vectors/" + name + "/expected.json");
  return json::parse(in);
}

void expect_cells(const json& expected, const json& got, const char* table) {
  ASSERT_FALSE(expected.empty());
  for (const auto& e : expected) {
    bool found = false;
    for (const auto& g : got)
      if (g["time"] == e["time"] && g["location"] == e["location"] && g["pipe"] == e["pipe"]) {
        EXPECT_EQ(g["value"], e["value"]) << table << " at time " << e["time"] << ", " << e["location"] << ", pipe "
                                          << e["pipe"];
        found = true;
      }
    EXPECT_TRUE(found) << table << ": no cell for time " << e["time"] << " " << e["location"] << " pipe " << e["pipe"];
  }
}

struct Outcome {
  bool mismatch;
  std::string message;
  long cycles, reads, latency, preamble, pipe_latency;
  uint64_t samples, errors, warnings;
};

Outcome cross_check(const std::string& scene, const std::vector<std::string>& sets, const std::string& mutation = "",
                    const std::function<void(Prepared&)>& adjust = {}) {
  const json j = in_child([&] {
    Prepared p = prepare(load_scene(scene, sets));
    if (adjust) adjust(p);
    CycleOptions o;
    o.mutation = mutation;
    const CycleResult r = run_cycle_level(p, o);
    const arch::Geometry g = arch::make_geometry(p.cfg, p.fz);
    const int A = g.A, M = g.M;
    // the three groups' latencies, A + (M - 1)(1 + period) + 1 each
    const long lat = 3 * (A + 1) + long(M - 1) * (3 + g.cycles_per_row + g.cycles_per_slice);
    return json{{"mismatch", r.mismatch}, {"message", r.first_mismatch}, {"cycles", r.cycles}, {"reads", r.read_cycles},
                {"latency", r.latency}, {"preamble", r.preamble}, {"pipe_latency", lat}, {"samples", r.samples},
                {"errors", r.sc_errors}, {"warnings", r.sc_warnings}};
  });
  return {j["mismatch"], j["message"], j["cycles"], j["reads"], j["latency"], j["preamble"], j["pipe_latency"],
          j["samples"], j["errors"], j["warnings"]};
}

void expect_bit_exact(const std::string& scene, const std::vector<std::string>& sets,
                      const std::function<void(Prepared&)>& adjust = {}) {
  const Outcome o = cross_check(scene, sets, "", adjust);
  EXPECT_FALSE(o.mismatch) << o.message;
  EXPECT_GT(o.samples, 0u);
  EXPECT_EQ(o.errors, 0u);
  EXPECT_EQ(o.warnings, 0u);
  // Frame cycle count = V^3/N_p + L (the frame ends when the chains of its last read, tracked by
  // their tag, have been composited), with L derived independently here: the preamble + the
  // bank, the deskew and the compositor (1 cycle each) + the three groups' latencies.
  EXPECT_EQ(o.reads, o.cycles - o.latency);
  EXPECT_EQ(o.latency, o.preamble + 3 + o.pipe_latency) << scene;
  std::cout << scene << ": " << o.samples << " samples bit-exact, " << o.cycles << " cycles = " << o.reads
            << " + L = " << o.latency << "\n";
}

}  // namespace

TEST(Table1, EveryCellMatchesThePaperAtTimes1To5) { expect_cells(vector_file("table1"), table1(), "Table 1"); }

TEST(Table1, Time5FollowsEquation12) {  // the row the copy of the paper prints rotated
  const json t = table1();
  int seen = 0;
  for (const auto& c : t)
    if (c["time"] == 5 && c["location"] == "W0-D" && c["pipe"] == 1) {
      EXPECT_EQ(c["value"][0], "v001");
      ++seen;
    }
  EXPECT_EQ(seen, 1);
}

TEST(Table2, EveryCellMatchesThePaperAtTimes1To4) { expect_cells(vector_file("table2"), table2(), "Table 2"); }

TEST(Table3, DelaysMeasuredOnTheSignalsAreThePapersForTheSweep) {
  const json t = table3();
  EXPECT_EQ(t.size(), 27u);  // V in {4, 8, 16, 32, 64, 256}, N_p in {1, 2, 4, 8, 16}, N_p <= V
  for (const auto& r : t) {
    const long V = r["V"], Np = r["Np"];
    EXPECT_EQ(r["j_delay"].get<long>(), V / Np) << "the j-delay is V/N_p at V " << V << " N_p " << Np;
    EXPECT_EQ(r["k_delay"].get<long>(), V * V / Np) << "the k-delay is V^2/N_p at V " << V << " N_p " << Np;
    EXPECT_EQ(r["left_folding_delay"].get<long>(), V / Np) << "V " << V << " N_p " << Np;
    EXPECT_EQ(r["left_folding_delay_j_group"].get<long>(), V / Np) << "V " << V << " N_p " << Np;
    EXPECT_EQ(r["folding_delay"].get<long>(), 1) << "V " << V << " N_p " << Np;
    EXPECT_TRUE(r["tap_paths_consistent"].get<bool>()) << "every tap on one path waits alike, V " << V << " N_p " << Np;
  }
}

TEST(Table4, All18EntriesFromMeasuredFrameCycleCounts) {
  const json t = table4(8.0), expected = vector_file("table4");
  ASSERT_EQ(expected.size(), 18u);
  for (const auto& e : expected) {
    bool found = false;
    for (const auto& r : t)
      if (r["frames_per_s"] == e["frames_per_s"] && r["Np"] == e["Np"]) {
        EXPECT_EQ(r["Vmax"], e["Vmax"]) << "N_f " << e["frames_per_s"] << " N_p " << e["Np"];
        const double V = r["measured"]["V"], Np = r["measured"]["Np"];
        EXPECT_EQ(r["measured"]["read_period_cycles"].get<double>(), V * V * V / Np);  // V^3/N_p a frame
        found = true;
      }
    EXPECT_TRUE(found);
  }
}

TEST(SkewedMemory, EveryCyclesReadsHitDistinctBanksAndTheVolumeIsStoredOnce) {
  const unsigned seed = 20261213;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> yaw(-180, 180), pitch(-80, 80);
  std::cout << "seed " << seed << "\n";
  std::vector<std::pair<double, double>> views = {{0, 0},  {180, 0},  {90, 0}, {-90, 0},  {0, 89},
                                                  {0, -89}, {30, 20}, {150, -30}, {-120, 50}};
  for (int n = 0; n < 12; ++n) views.emplace_back(yaw(rng), pitch(rng));
  std::set<std::pair<int, bool>> seen;
  for (int np : {1, 4, 8})
    for (auto [y, pch] : views) {
      const Prepared p = prepare(load_scene("builtin:sphere256", {"volume.size=[16,12,10]", "view.yaw=" + std::to_string(y),
                                                                  "view.pitch=" + std::to_string(pch),
                                                                  "hardware.pipelines=" + std::to_string(np)}));
      const arch::Geometry g = arch::make_geometry(p.cfg, p.fz);
      seen.insert({p.fz.axis_k, p.fz.mirror_k});
      std::vector<uint8_t> read(size_t(g.V) * g.V * g.V, 0);
      for (long t = 0; t < long(g.read_cycles()); ++t) {
        std::set<int> banks;
        for (int q = 0; q < g.Np; ++q) {
          const arch::BankRequest r = arch::address_of(g, t, q);
          int xyz[3];
          g.storage(g.real(r.coords.vi), g.real(r.coords.vr), r.coords.vk, xyz);
          const int b = g.bank_of(xyz);
          EXPECT_EQ(b, g.bank_of_pipe(q));
          EXPECT_EQ(r.index, g.index_of(xyz));
          banks.insert(b);
          ++read[(size_t(xyz[2]) * g.V + xyz[1]) * g.V + xyz[0]];
        }
        ASSERT_EQ(int(banks.size()), g.Np) << "cycle " << t << " yaw " << y << " pitch " << pch;
      }
      for (auto c : read) ASSERT_EQ(c, 1) << "each voxel is read exactly once a frame";
      // stored once: (bank, index) is a bijection of the V^3 cube onto N_p banks of V^3/N_p words
      std::set<long> where;
      for (int z = 0; z < g.V; ++z)
        for (int yy = 0; yy < g.V; ++yy)
          for (int x = 0; x < g.V; ++x) {
            const int xyz[3] = {x, yy, z};
            ASSERT_LT(g.index_of(xyz), long(g.read_cycles()));
            where.insert(long(g.bank_of(xyz)) * long(g.read_cycles()) + g.index_of(xyz));
          }
      EXPECT_EQ(where.size(), size_t(g.V) * g.V * g.V);
    }
  EXPECT_EQ(seen.size(), 6u);  // every principal axis, both slice orders
}

// Watches the address generator's requests: what a bank sees at clock edge c was sent at edge
// c - 1, for stream cycle c - 1 - preamble.
class RequestMonitor : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  RequestMonitor(sc_core::sc_module_name n, arch::Top& top) : sc_module(n), top_(top) {
    SC_HAS_PROCESS(RequestMonitor);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }
  long checked = 0, wrong = 0, reads = 0;
  std::string first;

 private:
  void tick() {
    const arch::Geometry& g = top_.geo;
    if (edge_++ == 0) return;
    const long t = edge_ - 2 - g.preamble_cycles();
    for (int p = 0; p < g.Np; ++p) {
      const arch::BankRequest want = arch::address_of(g, t, p);
      const int64_t got = top_.req[size_t(g.bank_of_pipe(p))].read();
      ++checked;
      reads += want.read;
      if (got != (want.read ? want.index : -1) && wrong++ == 0)
        first = "cycle " + std::to_string(t) + " pipe " + std::to_string(p) + ": got " + std::to_string(got);
    }
  }
  arch::Top& top_;
  long edge_ = 0;
};

TEST(AddressGenerator, EveryRequestIsTheIndexOfEquation11) {
  // a mirrored view (d = -1, storage z reversed) with a preamble, N_p = 4, read through the drain
  const json j = in_child([] {
    const Prepared p = prepare(load_scene("builtin:sphere256", {"volume.size=[16,12,10]", "view.yaw=150",
                                                                "view.pitch=-30", "hardware.pipelines=4"}));
    arch::Top top("top", p);
    RequestMonitor mon("monitor", top);
    mon.clk(top.clk);
    const long cycles = top.geo.preamble_cycles() + long(top.geo.read_cycles()) + 20;
    sc_core::sc_start(sc_core::sc_time(p.cfg.memory_cycle_ns, sc_core::SC_NS) * double(cycles));
    return json{{"checked", mon.checked}, {"wrong", mon.wrong}, {"first", mon.first}, {"reads", mon.reads},
                {"expected_reads", top.geo.read_cycles() * uint64_t(top.geo.Np)}, {"d", top.geo.d},
                {"preamble", top.geo.preamble_cycles()}};
  });
  EXPECT_EQ(j["wrong"], 0) << j["first"];
  EXPECT_EQ(j["reads"], j["expected_reads"]) << "the whole frame was watched";
  EXPECT_EQ(j["d"], -1) << "the view is mirrored";
  EXPECT_GT(j["preamble"].get<long>(), 0);
}

TEST(Ring, LateralLinksBindOnlyTheTwoNeighbours) {
  const json j = in_child([] {
    const Prepared p = prepare(load_scene("builtin:sphere256", {"volume.size=16", "hardware.pipelines=8"}));
    arch::Top top("top", p);
    json links = json::array();
    for (int n = 0; n < 8; ++n) {
      auto* right = top.pipe[size_t(n)].from_right.get_interface();
      auto* left = top.pipe[size_t(n)].from_left.get_interface();
      int r = -1, l = -1;
      for (int m = 0; m < 8; ++m) {
        if (right == &top.core->lateral[size_t(m)]) r = m;
        if (left == &top.core->lateral[size_t(m)]) l = m;
      }
      links.push_back({r, l});
    }
    return links;
  });
  for (int n = 0; n < 8; ++n) {
    EXPECT_EQ(j[size_t(n)][0], (n + 1) % 8) << "pipe " << n << "'s right neighbour";
    EXPECT_EQ(j[size_t(n)][1], (n + 7) % 8) << "pipe " << n << "'s left neighbour";
  }
}

// Bit-exact against golden-fixed (every enabled sample at the deskew output, every base-plane
// pixel), with zero SystemC errors and warnings and the frame's cycle count V^3/N_p + L.
TEST(CycleBitExact, Fig11aOpaqueCubePerspectiveLagrange2) { expect_bit_exact("builtin:fig11a", {}); }
TEST(CycleBitExact, Fig11bCheckerboardPerspectiveNearest) { expect_bit_exact("builtin:fig11b", {}); }
TEST(CycleBitExact, Fig11cCheckerboardPerspectiveBox) { expect_bit_exact("builtin:fig11c", {}); }
TEST(CycleBitExact, Fig11dEnginePerspectiveLagrange3) { expect_bit_exact("builtin:fig11d", {}); }
TEST(CycleBitExact, Fig11eEngineParallelLagrange3) { expect_bit_exact("builtin:fig11e", {}); }
TEST(CycleBitExact, BrainsmallNonCubicPadded) { expect_bit_exact("builtin:brainsmall", {}); }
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
TEST(CycleBitExact, PipelineCountsFrom1To16) {
  for (int np : {1, 2, 8, 16})
    expect_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=16", "kernel.name=lagrange3",
                                           "view.yaw=33", "hardware.pipelines=" + std::to_string(np)});
}
TEST(CycleBitExact, TheNumericalExtremes) {
  // the builtin extreme scenes (sizes reduced where the cycle level would take minutes)
  expect_bit_exact("builtin:saturated", {});
  expect_bit_exact("builtin:opaque", {"volume.size=32"});
  expect_bit_exact("builtin:grazing", {"volume.size=32"});
  expect_bit_exact("builtin:extreme-perspective", {"volume.size=32"});
  expect_bit_exact("builtin:transparent-deep", {"volume.size=[64,8,8]"});
}
TEST(CycleBitExact, SixteenBitVoxelsAndNarrowTruncatingFormats) {
  expect_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=24", "kernel.name=lagrange3"}, [](Prepared& p) {
    for (auto& v : p.volume.data) v = uint16_t(v * 257);  // 0..65535
    p.volume.bits = 16;
    p.cfg.fmt.voxel_bits = 16;
  });
  expect_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=24", "kernel.name=box", "view.yaw=150",
                                         "format.weight_frac_bits=8", "format.phase_bits=6", "format.guard_bits=2",
                                         "format.rounding=truncate", "format.lut_bits=8", "format.alpha_bits=12",
                                         "format.color_bits=10"});
}
TEST(CycleBitExact, VEqualsNp) {
  expect_bit_exact("builtin:sphere256", {"volume.name=blobs", "volume.size=8", "kernel.name=box", "hardware.pipelines=8"});
}

// The regression can fail: any one delay line one cycle too long or too short, or the skew
// rotated wrongly, and the cross-check stops at a mismatch.
TEST(Mutation, EveryDelayLineOffByOneAndAWrongSkewFailTheCrossCheck) {
  const std::vector<std::string> scene = {"volume.name=blobs", "volume.size=16", "kernel.name=box", "view.yaw=25",
                                          "view.pitch=10"};
  EXPECT_FALSE(cross_check("builtin:sphere256", scene).mismatch);  // the unmutated design passes
  for (const char* m : {"j_delay+1", "j_delay-1", "k_delay+1", "k_delay-1", "left_folding+1", "left_folding-1",
                        "folding+1", "folding-1", "skew"}) {
    const Outcome o = cross_check("builtin:sphere256", scene, m);
    EXPECT_TRUE(o.mismatch) << m << " went unnoticed";
    std::cout << m << ": " << o.message << "\n";
  }
}

TEST(ShearDDA, IncrementalStepsReachTheDirectValue) {
  // The hardware's DDA adds N_p D per cycle along a row; slot() evaluates T0 + i D directly:
  // in integers the two are the same for every slot.
  const Prepared p = prepare(load_scene("builtin:sphere256", {"volume.size=64", "view.projection=perspective",
                                                              "view.yaw=20", "view.pitch=10", "hardware.pipelines=4"}));
  const arch::Geometry g = arch::make_geometry(p.cfg, p.fz);
  const arch::ShearDDA dda(g, p.cfg, p.fz);
  for (int k : {0, 31, 63})
    for (int lane = 0; lane < g.Np; ++lane) {
      int64_t T = dda.dda_value(arch::kI, lane, k);
      for (int i = lane; i < g.V; i += g.Np, T += dda.dda_step(k)) ASSERT_EQ(T, dda.dda_value(arch::kI, i, k));
    }
}
