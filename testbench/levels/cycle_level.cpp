#include "levels/cycle_level.h"

#include "levels/levels.h"

#include <chrono>
#include <cstdio>
#include <sstream>

#include "golden/shearwarp.h"
#include "modules/top.h"

namespace ppconv {
namespace {

using namespace arch;

// golden-fixed's samples by slot, for the checker (the golden model behind a small interface).
struct Expected : FixedSampleSink {
  int Ni, Nj;
  std::vector<int32_t> s;  // -1: no sample
  std::vector<int32_t> uw;
  Expected(int ni, int nj, int nk) : Ni(ni), Nj(nj), s(size_t(ni) * nj * nk, -1), uw(size_t(ni) * nj * nk, 0) {}
  size_t at(int i, int j, int k) const { return (size_t(k) * Nj + j) * Ni + i; }
  void sample(int i, int j, int k, int u, int w, int v) override {
    s[at(i, j, k)] = v;
    uw[at(i, j, k)] = (w << 16) | u;
  }
};

// The checker watches the deskew output: a monitor of the testbench, not part of the core.
class Checker : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  Checker(sc_core::sc_module_name n, Top& top, Expected* e) : sc_module(n), top_(top), geo_(top.geo), exp_(e) {
    SC_HAS_PROCESS(Checker);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }
  bool mismatch = false;
  std::string message;
  uint64_t checked = 0;

 private:
  void tick() {
    for (int n = 0; n < geo_.Np && !mismatch; ++n) {
      const Lane lane = Lane::unpack(top_.lane_slot[size_t(n)].read(), top_.lane_sample[size_t(n)].read());
      if (!lane.en) continue;
      const int i = lane.i, j = lane.j, k = lane.k, u = lane.u, w = lane.w;
      const int64_t v = lane.s;
      ++checked;
      const bool inside = i >= 0 && j >= 0 && k >= 0 && i < geo_.N[kI] && j < geo_.N[kJ] && k < geo_.N[kK];
      const size_t at = inside ? exp_->at(i, j, k) : 0;
      const int32_t want = inside ? exp_->s[at] : -1;
      const int32_t want_uw = inside ? exp_->uw[at] : 0;
      if (want != v || want_uw != ((w << 16) | u)) {
        std::ostringstream os;
        os << "rendering pipeline " << n << " sample (i,j,k)=(" << i << "," << j << "," << k << ") cycle " << cycle_
           << ": expected ";
        if (want == -2) os << "no second sample (already seen)";
        else if (want < 0) os << "no sample";
        else os << "0x" << std::hex << want << std::dec << " ray (" << (want_uw & 0xffff) << "," << (want_uw >> 16) << ")";
        os << ", got 0x" << std::hex << v << std::dec << " ray (" << u << "," << w << ")";
        message = os.str();
        mismatch = true;
        sc_core::sc_stop();
      } else {
        exp_->s[at] = -2;  // seen
      }
    }
    ++cycle_;
  }
  Top& top_;
  const Geometry& geo_;
  Expected* exp_;
  long cycle_ = 0;
};

}  // namespace

CycleResult run_cycle_level(const Prepared& p, const CycleOptions& opt) {
  CycleResult r;
  const auto t0 = std::chrono::steady_clock::now();
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  Top top("top", p, {}, opt.mutation);
  std::unique_ptr<Expected> exp;
  std::unique_ptr<Checker> checker;
  uint64_t golden_samples = 0;
  Image golden_base;
  if (opt.cross_check) {
    exp = std::make_unique<Expected>(p.fz.Ni, p.fz.Nj, p.fz.Nk);
    auto g = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, exp.get());
    golden_samples = g.samples;
    golden_base = std::move(g.baseplane);
    checker = std::make_unique<Checker>("checker", top, exp.get());
    checker->clk(top.clk);
  }
  std::unique_ptr<WaveProbe> probe;
  if (!opt.waves.path.empty()) {
    probe = std::make_unique<WaveProbe>("waves", top, opt.waves, p.cfg.memory_cycle_ns);
    probe->clk(top.clk);
  }
  r.resources = top.resources();
  const long bound = opt.max_cycles >= 0 ? opt.max_cycles : top.frame_cycles_bound();
  const auto ts = std::chrono::steady_clock::now();
  const sc_core::sc_time cycle(p.cfg.memory_cycle_ns, sc_core::SC_NS);
  if (opt.progress && bound > 1000000) {
    // in tenths, so that a long frame says how far it is (sc_start continues where it stopped)
    long done = 0;
    for (int part = 1; part <= 10 && sc_core::sc_get_status() != sc_core::SC_STOPPED; ++part) {
      const long upto = bound * part / 10;
      sc_core::sc_start(cycle * double(upto - done));
      done = upto;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
      std::fprintf(stderr, "ppconv: cycle: %3d%% (%ld of %ld cycles, %.1f s)\n", part * 10, done, bound, s);
    }
  } else {
    sc_core::sc_start(cycle * double(bound));
  }
  r.sim_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
  r.baseplane = top.compositor->baseplane().image();
  r.samples = top.compositor->samples();
  r.read_cycles = long(top.geo.read_cycles());
  r.preamble = top.geo.preamble_cycles();
  // The frame ends when the chains of its last read have left the deskew and been composited
  // (the compositor takes them one cycle later); cycles count from the first clock edge, the
  // address generator's first request.
  if (top.deskew.frame_end() < 0 && opt.max_cycles < 0) {
    r.mismatch = true;
    r.first_mismatch = "the frame did not end within " + std::to_string(bound) + " cycles";
  }
  r.cycles = top.deskew.frame_end() + 2;
  if (top.compositor->last_cycle() >= r.cycles) r.cycles = top.compositor->last_cycle() + 1;  // cannot happen
  r.latency = r.cycles - r.read_cycles;
  if (checker) {
    r.mismatch = checker->mismatch;
    r.first_mismatch = checker->message;
    if (!r.mismatch && opt.max_cycles < 0) {
      if (r.samples != golden_samples) {
        r.mismatch = true;
        r.first_mismatch = "the frame composited " + std::to_string(r.samples) + " samples, golden-fixed " +
                           std::to_string(golden_samples);
        for (size_t i = 0; i < exp->s.size(); ++i)
          if (exp->s[i] >= 0) {
            const int Ni = p.fz.Ni, Nj = p.fz.Nj;
            r.first_mismatch += "; first missing (i,j,k)=(" + std::to_string(i % Ni) + "," + std::to_string((i / Ni) % Nj) +
                                "," + std::to_string(i / (size_t(Ni) * Nj)) + ")";
            break;
          }
      } else {
        const ImageError e = compare_images(r.baseplane, golden_base);
        if (e.max_abs != 0) {
          r.mismatch = true;
          r.first_mismatch = "base plane differs from golden-fixed (max abs " + std::to_string(e.max_abs) + ")";
        }
      }
    }
  }
  if (probe) {
    r.wave_signals = probe->signals();
    r.gtkw = probe->finish();
    r.waves = opt.waves.path;
  }
  r.sc_errors = sc_core::sc_report_handler::get_count(sc_core::SC_ERROR);
  r.sc_warnings = sc_core::sc_report_handler::get_count(sc_core::SC_WARNING);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ppconv

namespace ppconv {

RenderRun cycle_render_run(const Prepared& p, const CycleOptions& opt) {
  {
    const CycleResult c = run_cycle_level(p, opt);
    RenderRun r;
    r.baseplane = c.baseplane;
    r.samples = c.samples;
    r.cycles = c.cycles;
    r.wall_s = c.wall_s;
    r.extra["frame"] = {{"read_cycles", c.read_cycles},
                        {"preamble_cycles", c.preamble},
                        {"latency_L", c.latency},
                        {"formula", "cycles = V^3/N_p + L"}};
    r.extra["cross_check"] = {{"against", "golden-fixed"},
                              {"observation", "every enabled sample at the deskew output, every base-plane pixel"},
                              {"result", c.mismatch ? "mismatch" : "bit-exact"},
                              {"first_mismatch", c.first_mismatch}};
    r.extra["sc_reports"] = {{"errors", c.sc_errors}, {"warnings", c.sc_warnings}};
    r.extra["simulation_s"] = c.sim_s;  // sc_start alone (wall_s adds elaboration, loading, golden-fixed)
    r.extra["simulated_cycles_per_s"] = c.sim_s > 0 ? double(c.cycles) / c.sim_s : 0.0;
    r.extra["resources"] = c.resources;
    if (!c.waves.empty())
      r.extra["waves"] = {{"dump", c.waves}, {"gtkw", c.gtkw}, {"signals", c.wave_signals},
                          {"command", "gtkwave " + c.waves + " " + c.gtkw}};
    if (c.mismatch) r.failure = "cross-check: " + c.first_mismatch;
    return r;
  }
}

}  // namespace ppconv

// libsystemc's own main() would call sc_main(); ppconv's executables have their own main() and
// elaborate through run_cycle_level(), so this is only reached if that main() were linked in.
int sc_main(int, char**) {
  std::fprintf(stderr, "ppconv: internal error: SystemC's main() was linked instead of ppconv's\n");
  return 3;
}
