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
#include "modules/system.h"
#include "support/progress.h"

namespace ppconv {

using namespace hw;
using nlohmann::json;

// Table 4's frames, each simulated in a child process (on stderr: how many so far, past two seconds)
static Progress* table4_progress = nullptr;
static uint64_t table4_frames = 0;
static void table4_frame_done() {
  if (table4_progress) table4_progress->update(++table4_frames);
}

// The whole frame of a V^3 cube at N_p with lagrange2, as the tlm level times it (timing only: its
// estimate is the cycle level's count, tested): register writes, frame_start, preamble, reads, drain.
long whole_frame_cycles(int V, int Np, double tm_ns) {
  struct Done {
    ~Done() { table4_frame_done(); }
  } done;
  const json j = in_child([=] {
    const Prepared p = arch_scene(V, Np, KernelKind::lagrange2, tm_ns, false);
    TlmOptions o;
    o.timing_only = true;
    const TlmResult r = run_tlm_level(p, o);
    if (!r.failure.empty()) throw std::runtime_error(r.failure);
    return json{{"cycles", r.cycles_estimate}};
  });
  return j["cycles"].get<long>();
}

json table4(double tm_ns, bool whole_frame) {
  // Measure one frame per N_p: the read period (first read to last read) and the whole frame.
  Progress progress("table 4", "frames simulated", 0, true);
  table4_progress = &progress;
  table4_frames = 0;
  struct Detach {
    ~Detach() { table4_progress = nullptr; }
  } detach;
  json measured = json::array();
  for (int np : {2, 4, 8, 16, 32, 64}) {
    const int V = std::max(16, 2 * np);
    measured.push_back(in_child([=] {
      Prepared p = arch_scene(V, np, KernelKind::lagrange2, tm_ns);
      long first = -1, last = -1;
      uint64_t reads = 0;
      long frame = 0;
      std::unique_ptr<Recorder> rec;
      CycleOptions o;
      o.cross_check = false;
      o.on_elaborate = [&](System& sys, Host&) {
        rec = std::make_unique<Recorder>("recorder");
        rec->clk(sys.clk_i);
        rec->on_cycle = [&, &sys = sys](long c) {
          uint64_t r = 0;
          for (auto& b : sys.bank) r += b.reads();
          if (r > reads) {
            if (first < 0) first = c;
            last = c;
            reads = r;
          }
        };
      };
      const CycleResult cr = run_cycle_level(p, o);
      frame = cr.frame().cycles;
      return json{{"V", V}, {"Np", np}, {"read_period_cycles", last - first + 1}, {"reads", reads},
                  {"frame_cycles", frame}};
    }));
    table4_frame_done();
  }
  json rows = json::array();
  for (const auto& m : measured) {
    const double V = m["V"].get<double>();
    const int np = m["Np"].get<int>();
    const double cycles_per_voxel = m["read_period_cycles"].get<double>() / (V * V * V);  // measured: 1/N_p
    for (int nf : {30, 20, 10}) {
      // Equation 15 with the measured cost: V^3 * cycles_per_voxel * T_m * N_f <= 1; the paper
      // rounds the root to the nearest integer (e.g. 202.7 -> 203 for N_p = 2 at 30 Hz).
      const double vmax = std::cbrt(1.0 / (nf * tm_ns * 1e-9 * cycles_per_voxel));
      json row = {{"frames_per_s", nf}, {"Np", np}, {"Vmax", int(std::lround(vmax))}, {"Vmax_exact", vmax},
                  {"measured", m}};
      if (whole_frame) {
        // The largest V (a multiple of N_p) whose whole frame fits 1/N_f.
        const double budget = 1.0 / (nf * tm_ns * 1e-9);
        int v = int(std::floor(vmax)) / np * np;
        long cyc = 0;
        while (v > np && double(cyc = whole_frame_cycles(v, np, tm_ns)) > budget) v -= np;
        row["Vmax_whole_frame"] = v;
        row["whole_frame_cycles"] = cyc;
        row["whole_frame_budget_cycles"] = budget;
      }
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace ppconv
