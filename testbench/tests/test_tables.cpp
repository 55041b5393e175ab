// The paper's tables from the simulated design: Tables 1 and 2 cell for cell against vectors/,
// Table 3 measured on the delay lines for a sweep of V and N_p (and for other extents, the row and
// slice periods), the delay lines built with the configuration's depths, Table 4 against the
// paper with the measured read cycles, and the whole measured frame beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "arch_common.h"
#include "levels/host.h"
#include "modules/system.h"

using namespace ppconv;
using namespace ppconv::test;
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

}  // namespace

TEST(Table1, EveryCellMatchesThePaperAtTimes1To5) { expect_cells(vector_file("table1"), table1(), "Table 1"); }

// The same table from the Verilog core's registers (the table configuration, verilated, read by
// name through Verilator's scope API).
TEST(Table1, FromTheVerilogCoresRegistersEveryCellMatchesThePaper) {
  expect_cells(vector_file("table1"), table1(true), "Table 1 (rtl)");
}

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
    EXPECT_EQ(r["left_folding_delay"].get<long>(), V / Np) << "the left-folding delay is V/N_p at V " << V;
    EXPECT_EQ(r["left_folding_delay_j_group"].get<long>(), V / Np) << "V " << V << " N_p " << Np;
    EXPECT_EQ(r["folding_delay"].get<long>(), 1) << "the folding delay is 1 at V " << V << " N_p " << Np;
    EXPECT_TRUE(r["tap_paths_consistent"].get<bool>()) << "every tap on one path waits alike, V " << V << " N_p " << Np;
  }
}

// Table 3 measured on the Verilog core (its flags registers and folding selectors, the signals
// rtl/ppconv_observe.vlt keeps readable): every row a built configuration serves is the paper's,
// and the measurement equals the SystemC cycle core's, field for field (the tap delays of every
// path included); the rows no configuration serves say so.
TEST(Table3, OnTheVerilogCoreTheDelaysAreThePapersAndTheCycleLevels) {
  const json t = table3(0, 0, hw::FAULT_NONE, true);
  EXPECT_EQ(t.size(), 27u);
  int measured = 0;
  for (const auto& r : t) {
    const long V = r["V"], Np = r["Np"];
    EXPECT_EQ(r["level"], "rtl");
    if (r.contains("not_measured")) continue;
    ++measured;
    EXPECT_EQ(r["j_delay"].get<long>(), V / Np) << "the j-delay is V/N_p at V " << V << " N_p " << Np;
    EXPECT_EQ(r["k_delay"].get<long>(), V * V / Np) << "the k-delay is V^2/N_p at V " << V << " N_p " << Np;
    EXPECT_EQ(r["left_folding_delay"].get<long>(), V / Np) << "the left-folding delay is V/N_p at V " << V;
    EXPECT_EQ(r["folding_delay"].get<long>(), 1) << "the folding delay is 1 at V " << V << " N_p " << Np;
    EXPECT_TRUE(r["tap_paths_consistent"].get<bool>()) << "V " << V << " N_p " << Np;
    if (r["M"] == 3) {  // the cycle level measures with lagrange3: the same paths, the same delays
      const json c = table3(int(V), int(Np))[0];
      for (const char* f : {"j_delay", "k_delay", "left_folding_delay", "left_folding_delay_j_group", "folding_delay",
                            "folding_delay_tap_paths", "tap_delays_i_group", "row_cycles", "slice_cycles", "ext_i"})
        EXPECT_EQ(r[f], c[f]) << f << " at V " << V << " N_p " << Np << ": rtl " << r[f] << ", cycle " << c[f];
    }
  }
  // the default build's configurations serve N_p 2 (V <= 32), 4 (V <= 256) and 8 (V 8 to 64)
  EXPECT_GE(measured, 14);
}

// On the Verilog core too a faulted delay line shows in its column (the FAULT register).
TEST(Table3, OnTheVerilogCoreAFaultedDelayLineShowsInItsColumn) {
  EXPECT_EQ(table3(16, 4, hw::FAULT_FOLDING_LONG, true)[0]["folding_delay"], 2);
  EXPECT_EQ(table3(16, 4, hw::FAULT_J_DELAY_LONG, true)[0]["j_delay"], 5);
  EXPECT_EQ(table3(16, 4, hw::FAULT_K_DELAY_SHORT, true)[0]["k_delay"], 63);
  EXPECT_EQ(table3(16, 4, hw::FAULT_LEFT_FOLDING_LONG, true)[0]["left_folding_delay"], 5);
}

// The measurement can fail: each delay line one cycle too long shows in its column.
TEST(Table3, AFaultedDelayLineShowsInItsColumn) {
  EXPECT_EQ(table3(16, 4, hw::FAULT_FOLDING_LONG)[0]["folding_delay"], 2);
  EXPECT_EQ(table3(16, 4, hw::FAULT_FOLDING_SHORT)[0]["folding_delay"], 0);
  EXPECT_EQ(table3(16, 4, hw::FAULT_J_DELAY_LONG)[0]["j_delay"], 5);
  EXPECT_EQ(table3(16, 4, hw::FAULT_K_DELAY_SHORT)[0]["k_delay"], 63);
  EXPECT_EQ(table3(16, 4, hw::FAULT_LEFT_FOLDING_LONG)[0]["left_folding_delay"], 5);
}

// For other extents Table 3's row and slice periods generalise: the j-delay is the row period
// EXT_I / N_p, the k-delay the slice period EXT_I EXT_J / N_p (measured, against the extents).
TEST(Table3, OtherExtentsProgramTheirRowAndSlicePeriods) {
  const json r = table3_extents({24, 12, 20}, 4);  // the view is along z: i = x (24), j = y (12)
  EXPECT_EQ(r["j_delay"].get<long>(), 24 / 4);
  EXPECT_EQ(r["k_delay"].get<long>(), 24 * 12 / 4);
  EXPECT_EQ(r["left_folding_delay"].get<long>(), 24 / 4);
  EXPECT_EQ(r["folding_delay"].get<long>(), 1);
  EXPECT_EQ(r["row_cycles"], r["j_delay"]);
  EXPECT_EQ(r["slice_cycles"], r["k_delay"]);
}

// The configuration's Table 3 (its depths at V) is what the elaborated delay lines are built with.
TEST(Table3, TheDelayLinesAreBuiltWithTheConfigurationsDepths) {
  for (int np : {1, 4, 8}) {
    const json j = in_child([=] {
      const Prepared p = prepare(load_scene("builtin:sphere256", {"volume.size=32", "kernel.name=lagrange3",
                                                                  "hardware.pipelines=" + std::to_string(np)}));
      json got;
      CycleOptions o;
      o.cross_check = false;
      o.max_cycles = 1;
      o.on_elaborate = [&](hw::System& sys, Host&) {
        const auto& pp = sys.cycle_core().pipe[0];
        got = {{"j", pp.group(hw::kJ).stage_delay(0).capacity()},
               {"k", pp.group(hw::kK).stage_delay(0).capacity()},
               {"left", pp.group(hw::kI).stage(1).left_folding_delay().capacity()}};
      };
      run_cycle_level(p, o);
      return json{{"got", got}, {"j", p.cfg.j_delay()}, {"k", p.cfg.k_delay()}, {"left", p.cfg.left_folding_delay()}};
    });
    EXPECT_EQ(j["got"]["j"], j["j"]) << "N_p " << np;
    EXPECT_EQ(j["got"]["k"], j["k"]) << "N_p " << np;
    EXPECT_EQ(j["got"]["left"], j["left"]) << "N_p " << np;
  }
}

TEST(Table4, All18EntriesFromMeasuredReadsAndTheWholeFrameBesideThem) {
  const json t = table4(8.0), expected = vector_file("table4");
  ASSERT_EQ(expected.size(), 18u);
  for (const auto& e : expected) {
    bool found = false;
    for (const auto& r : t)
      if (r["frames_per_s"] == e["frames_per_s"] && r["Np"] == e["Np"]) {
        EXPECT_EQ(r["Vmax"], e["Vmax"]) << "N_f " << e["frames_per_s"] << " N_p " << e["Np"];
        const double V = r["measured"]["V"], Np = r["measured"]["Np"];
        EXPECT_EQ(r["measured"]["read_period_cycles"].get<double>(), V * V * V / Np);  // V^3/N_p a frame
        // the whole frame of the largest V that fits does fit, and costs more than its reads
        const long v = r["Vmax_whole_frame"], cycles = r["whole_frame_cycles"];
        EXPECT_LE(v, r["Vmax"].get<int>());
        EXPECT_EQ(v % long(Np), 0);
        EXPECT_LE(double(cycles), r["whole_frame_budget_cycles"].get<double>());
        EXPECT_GT(double(cycles), double(v) * v * v / Np);
        found = true;
      }
    EXPECT_TRUE(found);
  }
}
