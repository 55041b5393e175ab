// A window of slices (--window-slices FIRST:LAST): the cycle level simulates only the slices a user
// asks for. Its outputs (every sample on the core's trace port and every base-plane write, at the
// cycle it happens), its waves and its cycle numbers equal a full run's; the image, the samples and
// the frame's cycle count equal a full run's and golden-fixed's. Each run elaborates in a child
// process of its own (levels/child.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "frontend/render.h"
#include "golden/shearwarp.h"
#include "levels/child.h"
#include "levels/cycle_level.h"
#include "levels/host.h"
#include "levels/levels.h"
#include "modules/system.h"
#include "tests/arch_common.h"

using namespace ppconv;
using nlohmann::json;
using ppconv::test::image_hash;

namespace {

// The demo's engine at 48^3 from yaw 20: one part, perspective, lagrange3 (M = 3, first k-tap -1).
Prepared scene(const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets = {"volume.size=48", "view.yaw=20", "view.image=[96,96]"};
  sets.insert(sets.end(), more.begin(), more.end());
  return prepare(load_scene("builtin:demo", sets));
}

// The core's outputs, a line per event: the clock edge (a full run's), the pipeline, and the
// sample (its slot in the frame's slices, its ray, its value) or the base-plane write.
class Recorder : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  Recorder(sc_core::sc_module_name n, hw::System& sys) : sc_module(n), sys_(sys) {
    SC_HAS_PROCESS(Recorder);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }
  int k_offset = 0;
  std::vector<std::pair<long, std::string>> events;

 private:
  void tick() {
    const long e = edge_++;
    for (int n = 0; n < sys_.core.params().Np; ++n) {
      const hw::SampleTrace& s = sys_.smp[size_t(n)].read();
      if (s.valid)
        events.emplace_back(e, std::to_string(n) + " sample (" + std::to_string(s.i) + "," + std::to_string(s.j) + "," +
                                   std::to_string(s.k + k_offset) + ") ray (" + std::to_string(s.u) + "," +
                                   std::to_string(s.w) + ") " + std::to_string(s.s));
      const hw::BaseWrite& w = sys_.bp_wreq[size_t(n)].read();
      if (w.we)
        events.emplace_back(e, std::to_string(n) + " write " + std::to_string(w.addr) + " = (" + std::to_string(w.data.a) +
                                   "," + std::to_string(w.data.r) + "," + std::to_string(w.data.g) + "," +
                                   std::to_string(w.data.b) + ")");
    }
  }
  hw::System& sys_;
  long edge_ = 0;
};

// One cycle run (a window when first >= 0) in a child: its figures, its events (of the edges
// lo .. hi only, when given), the hash of its base plane and its VCD waves (when asked).
json run(const Prepared& p, int first, int last, long lo = -1, long hi = -1, const std::string& waves = "",
         uint64_t waves_first = 0, uint64_t waves_last = UINT64_MAX, hw::Fault fault = hw::FAULT_NONE,
         const std::string& core = "cycle") {
  return in_child([&] {
    CycleOptions o;
    o.core = core;
    o.lockstep = core == "rtl";
    o.window_first = first;
    o.window_last = last;
    o.fault = fault;
    o.waves.path = waves;
    o.waves.first = waves_first;
    o.waves.last = waves_last;
    std::unique_ptr<Recorder> rec;
    o.on_elaborate = [&](hw::System& sys, Host& host) {
      rec = std::make_unique<Recorder>("recorder", sys);
      rec->clk(sys.clk_i);
      rec->k_offset = host.frames()[0].program.first_slice;  // (the core counts its slices from it)
    };
    const CycleResult r = run_cycle_level(p, o);
    const CycleFrame& f = r.frame();
    // the run's clock edges as a full run's: the offset the level reports
    for (auto& ev : rec->events) ev.first += f.window.edge_offset;
    json ev = json::array();
    for (const auto& [e, s] : rec->events)
      if ((lo < 0 || e >= lo) && (hi < 0 || e <= hi)) ev.push_back(std::to_string(e) + " " + s);
    json j = {{"cycles", f.cycles}, {"samples", f.samples}, {"hash", image_hash(f.baseplane)},
              {"golden_samples", f.golden_samples}, {"golden_hash", image_hash(f.golden_baseplane)},
              {"mismatch", r.mismatch}, {"first_mismatch", r.first_mismatch}, {"events", ev},
              {"first_event", rec->events.empty() ? -1 : rec->events.front().first},
              {"last_event", rec->events.empty() ? -1 : rec->events.back().first}};
    if (f.window.on)
      j["window"] = {{"simulated_cycles", f.window.simulated_cycles}, {"edge_offset", f.window.edge_offset},
                     {"lockstep_cycles", r.lockstep_cycles},
                     {"stream", {f.window.stream_first, f.window.stream_last}}, {"core_samples", f.window.samples}};
    return j;
  });
}

uint64_t golden_fixed_hash(const Prepared& p) {
  return image_hash(shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border).baseplane);
}

// A VCD's value changes per signal path, from time t0 on (the value at t0 first).
std::map<std::string, std::vector<std::pair<uint64_t, std::string>>> vcd_from(const std::string& path, uint64_t t0) {
  std::map<std::string, std::string> name_of;  // id -> path (one per id is enough here)
  std::map<std::string, std::vector<std::pair<uint64_t, std::string>>> raw, out;
  std::ifstream in(path);
  std::vector<std::string> scope;
  std::string line;
  uint64_t t = 0;
  bool body = false;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string a;
    if (!(ss >> a)) continue;
    if (a == "$scope") {
      std::string kind, name;
      ss >> kind >> name;
      scope.push_back(name);
    } else if (a == "$upscope") {
      scope.pop_back();
    } else if (a == "$var") {
      std::string kind, width, id, name, p;
      ss >> kind >> width >> id >> name;
      for (const auto& s : scope) p += s + ".";
      name_of.emplace(id, p + name);
    } else if (a == "$enddefinitions") {
      body = true;
    } else if (body && a[0] == '#') {
      t = std::stoull(a.substr(1));
    } else if (body && (a[0] == 'b' || a[0] == 'B')) {
      std::string id;
      ss >> id;
      raw[id].emplace_back(t, a.substr(1));
    } else if (body && (a[0] == '0' || a[0] == '1' || a[0] == 'x' || a[0] == 'z')) {
      raw[a.substr(1)].emplace_back(t, a.substr(0, 1));
    }
  }
  for (const auto& [id, ch] : raw) {
    auto& o = out[name_of[id]];
    std::string v0;
    for (const auto& [tt, v] : ch)
      if (tt <= t0) v0 = v;
    o.emplace_back(t0, v0);
    for (const auto& [tt, v] : ch)
      if (tt > t0 && v != o.back().second) o.emplace_back(tt, v);
  }
  return out;
}

}  // namespace

TEST(Window, TheWindowsOutputsAreAFullRunsBitForBitAtTheFullRunsCycles) {
  const Prepared p = scene();
  const json w = run(p, 20, 22);
  ASSERT_FALSE(w["mismatch"].get<bool>()) << w["first_mismatch"];
  ASSERT_GT(w["events"].size(), 1000u);
  // a full run's events in the same edges
  const json f = run(p, -1, -1, w["first_event"].get<long>(), w["last_event"].get<long>());
  ASSERT_FALSE(f["mismatch"].get<bool>()) << f["first_mismatch"];
  EXPECT_EQ(w["events"].size(), f["events"].size());
  for (size_t x = 0; x < std::min(w["events"].size(), f["events"].size()); ++x)
    ASSERT_EQ(w["events"][x], f["events"][x]) << "event " << x << " of the window";
  // the image, the samples and the frame's cycles (measured in full, derived in the window)
  EXPECT_EQ(w["hash"], f["hash"]);
  EXPECT_EQ(w["hash"].get<uint64_t>(), golden_fixed_hash(p));
  EXPECT_EQ(w["samples"], f["samples"]);
  EXPECT_EQ(w["cycles"], f["cycles"]);
  // the checker's golden-fixed figures are the whole frame's too
  EXPECT_EQ(w["golden_samples"], f["golden_samples"]);
  EXPECT_EQ(w["golden_hash"], f["golden_hash"]);
  // and it simulated a fraction of them: 5 slices streamed (19..23: lagrange3's k-taps) of 52
  EXPECT_EQ(w["window"]["stream"], json::array({19, 23}));
  EXPECT_LT(w["window"]["simulated_cycles"].get<long>(), f["cycles"].get<long>() / 5);
}

TEST(Window, TheWindowsWavesAreAFullRunsFromItsFirstSample) {
  // The same --waves-window (a full run's cycles) in both; from the window's first sample on every
  // signal changes as in the full run, but for the core's registers that count the stream's
  // slices from its first: the address generator's cycle_q and slice_q, and the k-group's slot k
  // (W0_A, W<s>_a), which count from the window's first streamed slice.
  const Prepared p = scene();
  const json w0 = run(p, 20, 22);
  const long first = w0["first_event"].get<long>();
  const auto dir = std::filesystem::temp_directory_path() / ("ppconv_window_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string a = (dir / "window.vcd").string(), b = (dir / "full.vcd").string();
  const uint64_t wf = uint64_t(first - 300), wl = uint64_t(first + 1200);
  const json w = run(p, 20, 22, -1, -1, a, wf, wl);
  const json f = run(p, -1, -1, -1, -1, b, wf, wl);
  ASSERT_FALSE(w["mismatch"].get<bool>());
  ASSERT_FALSE(f["mismatch"].get<bool>());
  const uint64_t ticks = uint64_t(std::llround(p.cfg.memory_cycle_ns));  // (the dump's unit is 1 ns)
  const auto A = vcd_from(a, uint64_t(first) * ticks), B = vcd_from(b, uint64_t(first) * ticks);
  ASSERT_EQ(A.size(), B.size());
  ASSERT_GT(A.size(), 100u);
  size_t same = 0;
  std::vector<std::string> differ;
  for (const auto& [name, ch] : A) {
    ASSERT_TRUE(B.count(name)) << name;
    if (ch == B.at(name)) ++same;
    else differ.push_back(name);
  }
  for (const auto& n : differ) {
    const bool counter = n.find("address_generator.cycle_q") != std::string::npos ||
                         n.find("address_generator.slice_q") != std::string::npos ||
                         (n.find("k_group.W") != std::string::npos && n.find("_a_q") != std::string::npos) ||
                         (n.find("k_group.W0_A_q") != std::string::npos);
    EXPECT_TRUE(counter) << n << " differs from the full run's";
  }
  EXPECT_GT(same, A.size() * 3 / 4);
  // and before the window's first sample the outputs differ: the full run's slice 19 composites
  EXPECT_NE(vcd_from(a, uint64_t(wf) * ticks).at("top.core.smp_o[0].valid"),
            vcd_from(b, uint64_t(wf) * ticks).at("top.core.smp_o[0].valid"));
  std::filesystem::remove_all(dir);
}

TEST(Window, EveryViewAndKernelIsBitExactWithGoldenFixedAndAFullRunsCycles) {
  // mirrored (the volume cut short), a box kernel (k-weights on every tap: the slices beside the
  // window are convolved with their own weights and not composited), aa-tent without the border
  // slots, parallel; windows at the front, inside and at the back of the frame.
  struct Case {
    std::vector<std::string> sets;
    int first, last;  // -1: the frame's last slice
  };
  const std::vector<Case> cases = {
      {{"view.yaw=200"}, 10, 12},
      {{"kernel.name=box", "kernel.width=3"}, 0, 1},
      {{"kernel.name=box", "kernel.width=3", "view.yaw=200"}, 30, -1},
      {{"kernel.name=aa-tent", "hardware.border_slots=false"}, 7, 9},
      {{"view.projection=parallel", "view.yaw=-20", "hardware.pipelines=8"}, 40, -1},
      // an even M (k-phase 0, two taps ahead), a volume that is not a cube, aa-box with the border slots
      {{"kernel.name=box", "kernel.width=4"}, 17, 19},
      {{"volume.size=[40,56,36]", "view.yaw=200"}, 11, 14},
      {{"kernel.name=aa-box"}, 25, 27},
  };
  for (const Case& c : cases) {
    const Prepared p = scene(c.sets);
    const int last = c.last < 0 ? p.fz.Nk - 1 : c.last;
    std::string what;
    for (const auto& s : c.sets) what += s + " ";
    what += std::to_string(c.first) + ":" + std::to_string(last);
    const json w = run(p, c.first, last);
    const json f = run(p, -1, -1, 0, 0);
    ASSERT_FALSE(w["mismatch"].get<bool>()) << what << ": " << w["first_mismatch"];
    EXPECT_EQ(w["hash"].get<uint64_t>(), golden_fixed_hash(p)) << what;
    EXPECT_EQ(w["hash"], f["hash"]) << what;
    EXPECT_EQ(w["samples"], f["samples"]) << what;
    EXPECT_EQ(w["cycles"], f["cycles"]) << what;
    EXPECT_GT(w["window"]["core_samples"].get<uint64_t>(), 0u) << what;
    EXPECT_EQ(w["golden_samples"], w["samples"]) << what;
  }
}

TEST(Window, AFaultInTheWindowFailsItsCrossCheck) {
  const Prepared p = scene();
  for (hw::Fault fault : {hw::FAULT_K_DELAY_LONG, hw::FAULT_DDA_INCREMENT, hw::FAULT_SKEW}) {
    const json w = run(p, 20, 22, 0, 0, "", 0, UINT64_MAX, fault);
    EXPECT_TRUE(w["mismatch"].get<bool>()) << hw::fault_name(fault);
  }
}

TEST(Window, AtTheRtlLevelInLockStepWithTheCycleCore) {
  // the verilated core runs the same window program: its outputs equal the SystemC core's every
  // cycle (lock-step), and the image and the frame's cycles are a full rtl run's (the verilated
  // configuration's formats: its DDA fraction bits may differ from the scene's)
  const Prepared p = scene({"view.yaw=200"});
  const json w = run(p, 30, 33, 0, 0, "", 0, UINT64_MAX, hw::FAULT_NONE, "rtl");
  const json f = run(p, -1, -1, 0, 0, "", 0, UINT64_MAX, hw::FAULT_NONE, "rtl");
  ASSERT_FALSE(w["mismatch"].get<bool>()) << w["first_mismatch"];
  EXPECT_GT(w["window"]["lockstep_cycles"].get<uint64_t>(), 1000u);
  EXPECT_EQ(w["hash"], f["hash"]);
  EXPECT_EQ(w["cycles"], f["cycles"]);
  EXPECT_EQ(w["samples"], f["samples"]);
  EXPECT_TRUE(run(p, 30, 33, 0, 0, "", 0, UINT64_MAX, hw::FAULT_SKEW, "rtl")["mismatch"].get<bool>());
}
