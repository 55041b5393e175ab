#include "levels/tables.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "levels/child.h"
#include "levels/cycle_level.h"
#include "levels/host.h"
#include "levels/sideband.h"
#include "levels/table_support.h"
#include "levels/tlm_level.h"
#include "levels/rtl_select.h"
#include "modules/rtl/rtl_configs.h"
#include "modules/system.h"
#include "support/progress.h"

namespace ppconv {

using namespace hw;
using nlohmann::json;

namespace {

// Tag tracking on the data path. Every element carries the id of the voxel read that started
// it (id = stream cycle * N_p + pipeline), so the cycle it was read is known: a tap consumed by
// stage s in cycle c came over s lateral hops and waited c - (arrival + s) cycles on its tap path
// (the folding selector's choice); a chain's partial sum leaving stage 0 in cycle c0 enters stage
// 1 in cycle c1 = c0 + 1 + the j- or k-delay.
struct PathDelays {  // tap delay by (folds crossed f, across the row's wrap)
  std::map<std::pair<int, bool>, long> d;
  bool consistent = true;
  void see(int f, bool wrap, long delay) {
    auto [it, fresh] = d.emplace(std::make_pair(f, wrap), delay);
    if (!fresh && it->second != delay) consistent = false;
  }
  long at(int f, bool wrap) const {
    auto it = d.find({f, wrap});
    return it == d.end() ? -1 : it->second;
  }
  // One folding delay: a tap that crosses one more fold waits one cycle less.
  long folding() const {
    for (const auto& [key, v] : d)
      if (!key.second && at(key.first + 1, false) >= 0) return v - at(key.first + 1, false);
    return -1;
  }
  // The left-folding delay: what a tap across the row's wrap waits more than one with as many
  // folds that does not wrap (derived from the direct path when no such tap exists, V = N_p).
  long left_folding(long fold) const {
    for (const auto& [key, v] : d)
      if (key.second) {
        if (at(key.first, false) >= 0) return v - at(key.first, false);
        if (at(0, false) >= 0 && fold >= 0) return v - (at(0, false) - key.first * fold);
      }
    return -1;
  }
};

struct ChainDelay {
  int32_t id = -1;
  long c0 = -1, c1 = -1;
  void see(const Element& p0, const Element& p1, long c) {
    if (id < 0 && p0.valid()) id = p0.id, c0 = c;
    if (id >= 0 && c1 < 0 && p1.id == id) c1 = c;
  }
  long delay() const { return c1 >= 0 ? c1 - c0 - 1 : -1; }
};

// The Verilog configuration a row of Table 3 is measured on: the first built one (not the table
// configuration) with N_p pipelines, sides up to V and M >= 2 (with one tap there is no stage 1,
// so no j- or k-delay to measure); null when this build has none.
const RtlConfig* rtl_config_for(int V, int Np) {
  for (const auto& c : rtl_configs())
    if (!c.table_mode && c.pipelines == Np && c.max_side >= V && c.taps >= 2 && c.voxel_bits == 8) return &c;
  return nullptr;
}

// The delays do not depend on the kernel: the rtl level measures them with the configuration's M
// (lagrange2, lagrange3, or the 4-tap box) and formats.
Prepared rtl_arch_scene(int V, int Np, const RtlConfig& c) {
  const KernelKind kind = c.taps == 2 ? KernelKind::lagrange2 : c.taps == 3 ? KernelKind::lagrange3 : KernelKind::box;
  Prepared p = arch_scene(V, Np, kind);
  Kernel k = p.cfg.kernel;
  if (kind == KernelKind::box) k.width = c.taps, k.M = c.taps;
  const Formats f = rtl_request(c).formats;
  p.fz = factorize(p.view, p.volume.dims, k.phi(), p.source);
  p.cfg = elaborate(p.volume.dims, 8, k, f, Np, 8.0, p.source, 0, std::max(p.fz.base_w, p.fz.base_h));
  return p;
}

// The Verilog core's side of the measurement: the same tags, read from the registers and
// selectors rtl/ppconv_observe.vlt keeps readable (Verilator's scope API). A register read on a
// falling edge holds what the last rising edge stored, as the SystemC model's do; a wire (W0-D,
// a stage's operand and its selector) shows what the next edge will take, so it is used one
// cycle later, as the operand the edge took.
struct RtlObserver {
  struct Group {
    RtlSignal w0, w1, own_d;
    std::vector<RtlSignal> tap, sel;  // stage s at [s]
    std::vector<uint64_t> tap_prev, sel_prev;
    uint64_t own_prev = kNone;
  };
  static constexpr uint64_t kNone = 0xFFFFFFFF00000000ull;  // id -1
  std::vector<std::array<Group, 3>> pipe;
  void open(const std::string& top, int Np, int M) {
    pipe.resize(size_t(Np));
    for (int q = 0; q < Np; ++q)
      for (int g = 0; g < 3; ++g) {
        const std::string scope = top + ".pipe[" + std::to_string(q) + "]." + (g == 0 ? "i" : g == 1 ? "j" : "k") + "_group";
        Group& G = pipe[size_t(q)][size_t(g)];
        G.w0 = RtlSignal(scope, "W0_c_f_q");
        G.w1 = RtlSignal(scope + ".stage[1]", "W_c_f_q");
        G.own_d = RtlSignal(scope, "own_d_f");
        G.tap.resize(size_t(M));
        G.sel.resize(size_t(M));
        G.tap_prev.assign(size_t(M), kNone);
        G.sel_prev.assign(size_t(M), 0);
        for (int s = 1; s < M; ++s) {
          G.tap[size_t(s)] = RtlSignal(scope + ".stage[" + std::to_string(s) + "]", "tap_f");
          G.sel[size_t(s)] = RtlSignal(scope + ".stage[" + std::to_string(s) + "]", "W_sel");
        }
      }
  }
  static int32_t id(uint64_t f) { return int32_t(uint32_t(f >> 32)); }
  static Element element(uint64_t f) {
    Element e;
    e.id = id(f);
    return e;
  }
};

// dims: the volume (a cube of side V when all equal); the stream is the paper's (no border slots).
// rtl: measured on the verilated Verilog core (rtl_config_for) instead of the SystemC cycle core.
json measure_delays(std::array<int, 3> dims, int Np, Fault fault = FAULT_NONE, bool rtl = false) {
  const int V = std::max({dims[0], dims[1], dims[2]});
  const RtlConfig* rc = rtl ? rtl_config_for(V, Np) : nullptr;
  if (rtl && !rc) throw std::logic_error("table 3: no rtl configuration for this row");
  Prepared p = rtl ? rtl_arch_scene(V, Np, *rc) : arch_scene(V, Np, KernelKind::lagrange3);
  if (dims != std::array<int, 3>{V, V, V}) {
    p.volume = Volume();
    p.volume.dims = dims;
    p.volume.bits = 8;
    p.volume.data.assign(size_t(dims[0]) * dims[1] * dims[2], 0);
    p.fz = factorize(p.view, dims, p.cfg.kernel.phi(), p.source);
    p.cfg = elaborate(dims, 8, p.cfg.kernel, p.cfg.fmt, Np, 8.0, p.source, 0, std::max(p.fz.base_w, p.fz.base_h));
  }
  const int n = Np > 1 ? 1 : 0;  // any pipeline would do
  PathDelays taps_i, taps_j;
  ChainDelay j, k;
  long fold_in = -1, fold_out = -1;
  int32_t fold_id = -1;
  long row = 0, slice = 0, pre = 0, lat_i = 0, ext_i = 0, folds = 0;
  std::unique_ptr<Recorder> rec;
  CycleOptions o;
  o.cross_check = false;
  o.fault = fault;
  auto obs = std::make_shared<RtlObserver>();
  if (rtl) o.core = "rtl";
  o.on_elaborate = [&](System& sys, Host& host) {
    const FrameProgram& prog = host.frames()[0].program;
    row = prog.get(ROW_CYCLES);
    slice = prog.get(SLICE_CYCLES);
    pre = prog.get(PREAMBLE);
    ext_i = prog.get(EXT_I);
    folds = sys.core.params().folds;
    rec = std::make_unique<Recorder>("recorder");
    rec->clk(sys.clk_i);
    if (rtl)
      rec->on_cycle = [&, obs, &sys = sys, &host = host](long c) {
        RtlObserver& ob = *obs;
        const int Npp = sys.core.params().Np, M = sys.core.params().M;
        if (ob.pipe.empty()) ob.open(std::string(sys.core.name()) + ".rtl.ppconv_core", Npp, M);
        const long start = host.frames()[0].start;
        if (start < 0) return;
        const long e0 = start + 1;
        lat_i = folds + M;  // the i-group's latency: A + (M - 1) + 1 (no period)
        for (int q = 0; q < Npp; ++q)
          for (int grp = kI; grp <= kJ; ++grp) {
            RtlObserver::Group& G = ob.pipe[size_t(q)][size_t(grp)];
            for (int s = 1; s < M; ++s) {
              const int32_t id = RtlObserver::id(G.tap_prev[size_t(s)]);
              const bool left = G.sel_prev[size_t(s)] == 2;
              G.tap_prev[size_t(s)] = G.tap[size_t(s)].get();
              G.sel_prev[size_t(s)] = G.sel[size_t(s)].get();
              if (id < 0) continue;
              const long arrival = e0 + 2 + pre + id / Npp + (grp == kI ? 0 : lat_i);
              (grp == kI ? taps_i : taps_j).see((q + s) / Npp, left, c - arrival - s);
            }
          }
        auto& pj = ob.pipe[size_t(n)][kJ];
        auto& pk = ob.pipe[size_t(n)][kK];
        j.see(RtlObserver::element(pj.w0.get()), RtlObserver::element(pj.w1.get()), c);
        k.see(RtlObserver::element(pk.w0.get()), RtlObserver::element(pk.w1.get()), c);
        auto& pi = ob.pipe[size_t(n)][kI];
        const int32_t d = RtlObserver::id(pi.own_prev);
        pi.own_prev = pi.own_d.get();
        if (fold_id < 0 && d >= 0) {
          fold_id = d;
          fold_in = e0 + 2 + pre + d / Npp;
          fold_out = c;
        }
      };
    else
    rec->on_cycle = [&, &sys = sys, &host = host](long c) {
      const long start = host.frames()[0].start;
      if (start < 0) return;
      const long e0 = start + 1;  // the core's first edge of the frame
      const int Npp = sys.core.params().Np, M = sys.core.params().M;
      lat_i = sys.cycle_core().pipe[0].group(kI).latency();
      for (int q = 0; q < Npp; ++q)  // every pipeline: the wraps happen in the last ones
        for (int grp = kI; grp <= kJ; ++grp) {
          const ConvolutionGroup& G = sys.cycle_core().pipe[size_t(q)].group(Axis(grp));
          for (int s = 1; s < M; ++s) {
            const Tap& t = G.tap(s);
            if (!t.valid()) continue;
            // the tap entered its pipeline as that pipeline's own element at `arrival`
            const long arrival = e0 + 2 + pre + t.id / Npp + (grp == kI ? 0 : lat_i);
            const int pv = q;  // the view is not mirrored: the pipeline's stream position is its index
            (grp == kI ? taps_i : taps_j).see((pv + s) / Npp, G.tap_path(s) == TapPath::left_folded, c - arrival - s);
          }
        }
      const auto& pp = sys.cycle_core().pipe[size_t(n)];
      j.see(pp.group(kJ).partial(0), pp.group(kJ).partial(1), c);
      k.see(pp.group(kK).partial(0), pp.group(kK).partial(1), c);
      // the folding delay: an impulse through the folding-delay registers (the own element's,
      // A of them), from the cycle it enters to the cycle it reaches W0-D
      const Element& d = pp.group(kI).own_delayed();
      if (fold_id < 0 && d.valid()) {
        fold_id = d.id;
        fold_in = e0 + 2 + pre + d.id / Npp;
        fold_out = c;
      }
    };
  };
  o.max_cycles = 0;  // set below, once the frame's length is known
  {
    // the run: the preamble, two slices and a few rows past the first read are enough
    const FrameProgram prog = program_scene(p, p.cfg.core);
    o.max_cycles = long(prog.writes.size()) + 4 + prog.get(PREAMBLE) + 2 * prog.get(SLICE_CYCLES) +
                   4 * prog.get(ROW_CYCLES) + 200;
  }
  run_cycle_level(p, o);
  const long fold_total = fold_out >= 0 ? fold_out - fold_in : -1;
  const long folding = folds > 0 && fold_total >= 0 ? fold_total / folds : -1;
  json paths = json::object();
  for (const auto& [key, v] : taps_i.d)
    paths[std::string(key.second ? "wrap" : "no wrap") + ", folds " + std::to_string(key.first)] = v;
  const long fold_path = taps_i.folding();
  json out = {{"V", V},
          {"dims", dims},
          {"Np", Np},
          {"j_delay", j.delay()},
          {"k_delay", k.delay()},
          {"left_folding_delay", taps_i.left_folding(fold_path >= 0 ? fold_path : folding)},
          {"left_folding_delay_j_group", taps_j.left_folding(fold_path >= 0 ? fold_path : folding)},
          {"folding_delay", folding},
          {"folding_delay_method", "an impulse through the folding-delay registers (the own element's, A = " +
                                       std::to_string(folds) + "), per register"},
          {"folding_delay_tap_paths", fold_path},
          {"tap_paths_consistent", taps_i.consistent && taps_j.consistent},
          {"tap_delays_i_group", paths},
          {"row_cycles", row},
          {"slice_cycles", slice},
          {"ext_i", ext_i},
          {"fault", fault_name(fault)},
          {"formula", {{"j_delay", V / Np}, {"k_delay", long(V) * V / Np}, {"left_folding_delay", V / Np}, {"folding_delay", 1}}}};
  out["level"] = rtl ? "rtl" : "cycle";
  if (rtl) out["rtl_configuration"] = rc->name, out["M"] = rc->taps;
  return out;
}

}  // namespace

json table3(int V, int Np, hw::Fault fault, bool rtl) {
  json rows = json::array();
  auto row = [&](int v, int np) -> json {
    if (rtl && !rtl_config_for(v, np))
      return {{"V", v}, {"Np", np}, {"level", "rtl"},
              {"not_measured", "no verilated configuration with N_p " + std::to_string(np) + ", sides up to " +
                                   std::to_string(v) + " and M >= 2 in this build (ppconv rtl-configs)"}};
    return in_child([=] { return measure_delays({v, v, v}, np, fault, rtl); });
  };
  if (V > 0 && Np > 0) {
    rows.push_back(row(V, Np));
    return rows;
  }
  Progress progress("table 3", "rows", 27, true);  // (on stderr, past two seconds)
  for (int v : {4, 8, 16, 32, 64, 256})
    for (int np : {1, 2, 4, 8, 16})
      if (np <= v) {
        rows.push_back(row(v, np));
        progress.update(rows.size());
      }
  return rows;
}

json table3_extents(std::array<int, 3> dims, int Np) {
  return in_child([=] { return measure_delays(dims, Np); });
}

}  // namespace ppconv
