#include "levels/cycle_level.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "cosim/cosim.h"
#include "golden/composite.h"
#include "golden/shearwarp.h"
#include "golden/error.h"
#include "support/interrupt.h"
#include "support/progress.h"
#include "levels/host.h"
#include "levels/levels.h"
#include "levels/lockstep.h"
#include "levels/rtl_select.h"
#include "modules/rtl/rtl_configs.h"
#include "modules/system.h"
#include "support/wave_writer.h"

namespace ppconv {
namespace {

using namespace hw;

// The checker's monitor: it watches the core's sample trace port and base-plane writes and steps
// the cross-checker with what it saw (the core never knows).
class Monitor : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  Monitor(sc_core::sc_module_name n, System& sys) : sc_module(n), sys_(sys) {
    SC_HAS_PROCESS(Monitor);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }
  Cosim* cosim = nullptr;  // the frame's checker (null between frames)
  long frame_start_edge = 0;
  int k_offset = 0;  // the frame's first streamed slice (FrameProgram::first_slice): the core counts from it
  long cycle_offset = 0;  // a window of slices: a full run's stream cycle of this run's first
  bool mismatch = false;

 private:
  void tick() {
    const long cycle = edge_++ - frame_start_edge + cycle_offset;
    if (!cosim || mismatch) return;
    for (int n = 0; n < sys_.core.params().Np; ++n) {
      const SampleTrace& s = sys_.smp[size_t(n)].read();
      if (s.valid && !cosim->step_sample({n, s.i, s.j, s.k + k_offset, s.u, s.w, int64_t(s.s)}, cycle)) mismatch = true;
      const BaseWrite& w = sys_.bp_wreq[size_t(n)].read();
      if (w.we && !cosim->step_write({n, w.addr, w.data.a, w.data.r, w.data.g, w.data.b}, cycle)) mismatch = true;
    }
    if (mismatch) stop_simulation_once();
  }
  System& sys_;
  long edge_ = 0;
};

// What was elaborated, counted from the modules: multipliers and adders (one each per stage),
// delay-line bits at their capacity, bank words.
nlohmann::json resources(const System& sys) {
  const CoreParams& P = sys.core.params();
  uint64_t mults = 0, adders = 0, delay_bits = 0, delay_lines = 0, words = 0;
  for (const auto& pp : sys.cycle_core().pipe)
    for (int a = 0; a < 3; ++a) {
      const ConvolutionGroup& g = pp.group(Axis(a));
      // element widths: voxels into the i group, stage registers after it
      const uint64_t in_bits = uint64_t(a == kI ? P.voxel_bits : P.stage_bits);
      const uint64_t sum_bits = uint64_t(P.stage_bits + P.weight_bits + 2);
      mults += uint64_t(g.taps());
      adders += uint64_t(g.taps());
      delay_bits += uint64_t(P.folds) * in_bits;  // the own element's folding delays
      for (int s = 0; s < g.taps(); ++s) {
        if (s >= 1) {
          delay_bits += uint64_t(g.stage(s).left_folding_delay().capacity()) * in_bits + uint64_t(2 * P.folds) * in_bits;
          ++delay_lines;
        }
        if (s + 1 < g.taps()) {
          delay_bits += uint64_t(g.stage_delay(s).capacity()) * sum_bits;
          delay_lines += g.stage_delay(s).capacity() > 0;
        }
      }
    }
  for (const auto& b : sys.bank) words += b.size();
  return {{"source", "elaborated modules"}, {"multipliers", mults}, {"adders", adders},
          {"delay_line_bits", delay_bits}, {"delay_lines", delay_lines}, {"bank_words", words},
          {"banks", P.Np}, {"bank_word_bits", P.voxel_bits}, {"pipelines", P.Np},
          {"lut_entries", P.lut_entries}, {"slice_table_entries", P.slice_table_depth},
          {"weight_table_words", P.weight_table_words}};
}

// golden-fixed's compositing of the frame's slices first .. last onto `onto` (nothing when
// first > last), in the elaborated formats: its samples. (A window of slices: the slices before
// and after it.)
uint64_t composite_slices(const Prepared& p, const CoreParams& P, int first, int last, FixedCompositor& onto) {
  if (first > last) return 0;
  FixedSlices s;
  s.first = first;
  s.last = last;
  s.onto = &onto;
  return shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, P.fmt, p.transfer, nullptr, p.cfg.border, s).samples;
}

}  // namespace

CycleResult run_cycle_frames(const std::vector<const Prepared*>& frames, const CycleOptions& opt) {
  CycleResult r;
  const auto t0 = std::chrono::steady_clock::now();
  const Prepared& p0 = *frames.front();
  for (const Prepared* p : frames)
    if (p->cfg.M > kMaxTaps)
      throw InputError(p->source, p->cfg.kernel.kind == KernelKind::box ? "kernel.width" : "kernel.name",
                       "M = " + std::to_string(p->cfg.M) + " exceeds the cycle level's " + std::to_string(kMaxTaps) + " taps");
  // The core for the largest base plane of the frames (the other parameters are the scene's).
  CoreParams params = p0.cfg.core;
  int base_max = 1;
  size_t base_words = 1;
  for (const Prepared* p : frames) {
    base_max = std::max({base_max, p->fz.base_w, p->fz.base_h});
    base_words = std::max(base_words, size_t(p->fz.base_w) * size_t(p->fz.base_h));
  }
  RtlChoice rtl;
  if (opt.core == "rtl") {
    rtl = select_rtl_config(frames, base_max, opt.table.on);
    params = rtl.params;
    r.rtl_config = rtl.config->name;
    if (!opt.coverage.empty() && !rtl.config->coverage)
      throw InputError(opt.coverage, "--coverage",
                       std::string("configuration ") + rtl.config->name +
                           " is built without coverage (ppconv rtl-configs names the ones with it)");
    if (!opt.waves.path.empty()) rtl_trace_ever_on();
  } else if (opt.core != "cycle") {
    throw std::logic_error("run_cycle_frames: unknown core " + opt.core);
  } else if (base_max > params.base_max) {
    CoreRequest req;
    req.pipelines = params.Np;
    req.taps = params.M;
    req.max_side = params.V_max;
    req.max_base = base_max;
    req.formats = params.fmt;
    req.weight_table = params.weight_table;
    for (const Prepared* p : frames) req.max_sigma = std::max(req.max_sigma, p->fz.sigma_max());
    params = derive_core_params(req);
  }
  const bool window = opt.window_first >= 0;
  if (window && frames.size() != 1)
    throw InputError(p0.source, "--window-slices", "this view is rendered in " + std::to_string(frames.size()) +
                                                       " parts (frames); a window of slices is of a one-part view");
  std::vector<Host::Frame> progs;
  long bound = 2;
  for (const Prepared* p : frames) {
    Host::Frame f;
    f.program = program_scene(*p, params, opt.fault, opt.window_first, opt.window_last);
    f.base_w = p->fz.base_w;
    f.base_h = p->fz.base_h;
    // a frame ends within its writes, preamble, reads and the pipeline's longest drain
    bound += long(f.program.writes.size()) + 2 + f.program.get(PREAMBLE) + f.program.read_cycles() + 64 +
             3L * params.M * (1 + params.k_delay_capacity + params.j_delay_capacity);
    progs.push_back(std::move(f));
  }
  if (opt.max_cycles >= 0) bound = opt.max_cycles;
  // A window of slices: golden-fixed composites the slices before it, the base plane the core
  // starts from; the full run's program gives the cycle offsets (its extra register writes and
  // the slices before the stream).
  CycleFrame::Window win;
  std::unique_ptr<FixedCompositor> start;
  FrameProgram full;
  if (window) {
    const Prepared& p = p0;
    const FrameProgram& wp = progs[0].program;
    full = program_scene(p, params, opt.fault);
    win.on = true;
    win.first = opt.window_first;
    win.last = opt.window_last;
    win.stream_first = wp.first_slice;
    win.stream_last = wp.first_slice + int(wp.get(N_K)) - 1;
    win.stream_offset = long(wp.first_slice - full.first_slice) * long(wp.get(SLICE_CYCLES));
    win.edge_offset = long(full.writes.size()) - long(wp.writes.size()) + win.stream_offset;
    const auto g0 = std::chrono::steady_clock::now();
    start = std::make_unique<FixedCompositor>(params.fmt, p.transfer, p.fz.base_w, p.fz.base_h);
    win.golden_samples_before = composite_slices(p, params, 0, win.first - 1, *start);
    win.golden_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
    auto& words = progs[0].preload;
    words.resize(size_t(p.fz.base_w) * size_t(p.fz.base_h));
    for (int w = 0; w < p.fz.base_h; ++w)
      for (int u = 0; u < p.fz.base_w; ++u) {
        const auto c = start->color_acc(u, w);
        words[size_t(w) * size_t(p.fz.base_w) + size_t(u)] = {uint32_t(start->alpha_acc(u, w)), uint32_t(c[0]),
                                                               uint32_t(c[1]), uint32_t(c[2])};
      }
  }

  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  sc_core::sc_clock clk("clk", sc_core::sc_time(p0.cfg.memory_cycle_ns, sc_core::SC_NS));
  CoreOptions copt;
  copt.side_band = opt.side_band;
  copt.table = opt.table;
  // the registers only the tables and the waves read, when something reads them
  copt.table.observe = opt.table.observe || !opt.waves.path.empty() || bool(opt.on_elaborate);
  System sys("top", params, size_t(p0.cfg.layout.bank_words()), base_words, copt,
             rtl.config ? rtl.config->make : System::CoreFactory{});
  sys.clk_i(clk);
  std::unique_ptr<LockStep> lockstep;
  if (rtl.config && opt.lockstep) {
    lockstep = std::make_unique<LockStep>("lockstep", sys, params, copt);
    lockstep->clk(clk);
  }
  {
    std::vector<uint16_t*> banks;
    for (auto& b : sys.bank) banks.push_back(&b.word(0));
    load_banks(p0.volume, p0.cfg.layout, banks);
  }
  Host host("host", sys, std::move(progs), bound, sc_core::sc_time(p0.cfg.memory_cycle_ns, sc_core::SC_NS));
  host.clk(clk);
  Monitor mon("checker", sys);
  mon.clk(clk);
  // golden-fixed renders each frame before the simulation starts (not part of the simulated time)
  std::vector<std::unique_ptr<Cosim>> cosims(frames.size());
  if (opt.cross_check)
    for (size_t f = 0; f < frames.size(); ++f) {
      const Prepared& p = *frames[f];
      CosimFrame cf;
      cf.volume = &p0.volume;  // (the banks hold the first frame's volume)
      cf.fz = &p.fz;
      cf.kernel = p.cfg.kernel;
      cf.fmt = params.fmt;  // the elaborated formats (at the rtl level, the configuration's F)
      cf.transfer = &p.transfer;
      cf.border = p.cfg.border;
      cf.Np = p.cfg.Np;
      if (window) {
        cf.window_first = win.first;
        cf.window_last = win.last;
        cf.start = start.get();
      }
      cosims[f] = make_golden_fixed_cosim(cf);
    }
  Cosim* cosim = nullptr;
  std::vector<CycleFrame> out(frames.size());
  std::unique_ptr<WaveProbe> probe;
  host.on_start = [&](int f) {
    mon.frame_start_edge = host.edge();
    mon.k_offset = host.frames()[size_t(f)].program.first_slice;
    mon.cycle_offset = win.stream_offset;
    if (lockstep) lockstep->frame_start_edge = host.edge();
    if (probe) probe->sideband = SideBandDecoder(host.frames()[size_t(f)].program, params.Np);
    cosim = cosims[size_t(f)].get();
    mon.cosim = cosim;
    if (cosim) {
      out[size_t(f)].golden_samples = cosim->golden_samples();
      out[size_t(f)].golden_baseplane = cosim->golden_baseplane();
    }
  };
  host.on_end = [&](int f) {
    CycleFrame& o = out[size_t(f)];
    const Host::Frame& hf = host.frames()[size_t(f)];
    o.samples = sys.core.samples();
    if (cosim && !mon.mismatch && !cosim->end_frame(hf.baseplane, o.samples)) mon.mismatch = true;
    if (cosim && !cosim->errors().empty()) {
      o.mismatch = true;
      o.first_mismatch = cosim->errors().front();
    }
    mon.cosim = nullptr;
  };
  if (!opt.waves.path.empty() && !rtl.config) {
    // a window that starts after the frame's end would dump nothing: refused before the dump opens
    // (a window of slices: the run dumps full-run cycles from edge_offset on)
    const uint64_t lo = uint64_t(win.edge_offset), hi = uint64_t(bound + win.edge_offset);
    if (opt.waves.first > hi || (window && opt.waves.last < lo))
      throw InputError(std::to_string(opt.waves.first) + ":" + std::to_string(opt.waves.last), "--waves-window",
                       window ? "is outside the cycles this window of slices simulates (" + std::to_string(lo) + ".." +
                                    std::to_string(hi - 1) + " of the full run)"
                              : "starts after the frame's end (this frame lasts at most " + std::to_string(bound) +
                                    " cycles, cycles 0.." + std::to_string(bound - 1) + ")");
    probe = std::make_unique<WaveProbe>("waves", sys, opt.waves, p0.cfg.memory_cycle_ns);
    probe->cycle_offset = uint64_t(win.edge_offset);
    probe->clk(clk);
    probe->check_scopes();
  }
  r.core = {{"V_max", params.V_max}, {"base_max", params.base_max}, {"folds", params.folds},
            {"stage_bits", params.stage_bits}, {"dda_bits", params.dda_bits}, {"dda_frac_bits", params.dda_frac_bits},
            {"weight_bits", params.weight_bits}, {"weight_table", params.weight_table},
            {"delays", {{"j_delay", params.j_delay_capacity}, {"k_delay", params.k_delay_capacity},
                        {"left_folding_delay", params.left_folding_capacity}, {"folding_delay", params.folding_delay}}},
            {"verilog_parameters", verilog_parameters(params, opt.table.on)}};
  if (rtl.config)
    r.resources = {{"source", "verilated configuration " + std::string(rtl.config->name)},
                   {"verilog_parameters", rtl.config->gparams}, {"coverage", rtl.config->coverage}};
  else
    r.resources = resources(sys);
  if (opt.on_elaborate) opt.on_elaborate(sys, host);
  const sc_core::sc_time cycle(p0.cfg.memory_cycle_ns, sc_core::SC_NS);
  RtlModel* rtl_model = rtl.config ? dynamic_cast<RtlModel*>(&sys.core) : nullptr;
  if (rtl_model && !opt.waves.path.empty()) {
    // Verilator's own dump of the core (its scopes: top.core.rtl.ppconv_core...), from time 0
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
    const auto parent = std::filesystem::path(opt.waves.path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    rtl_model->trace_open(opt.waves.path, "", 0);  // the whole core (the front door refuses a scope)
  }
  if (opt.on_simulate) opt.on_simulate();
  const auto ts = std::chrono::steady_clock::now();
  {
    // sc_start in slices of simulated time (sc_start continues where it stopped), each about 50 ms
    // of wall time: between them the progress line, and a SIGINT or SIGTERM stops the run here
    // (the waves closed, so that what was simulated opens in GTKWave).
    InterruptPoller poller;  // (this loop stops the run itself on a signal, between its steps)
    Progress progress(opt.core == "rtl" ? "rtl" : "cycle", "cycles", uint64_t(bound), opt.progress);
    // a run of over a minute says so (PPCONV_WARN_AFTER_S sets the limit, for the tests)
    const char* warn_env = std::getenv("PPCONV_WARN_AFTER_S");
    progress.warn_if_longer_than(warn_env && *warn_env ? std::atof(warn_env) : 60.0);
    long done = 0, chunk = 1024;
    while (done <= bound && sc_core::sc_get_status() != sc_core::SC_STOPPED) {
      const long step = std::min(chunk, bound + 1 - done);
      const auto c0 = std::chrono::steady_clock::now();
      sc_core::sc_start(cycle * double(step));
      done += step;
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
      if (dt < 0.025 && chunk < (1L << 24)) chunk *= 2;
      else if (dt > 0.1 && chunk > 64) chunk /= 2;
      progress.update(uint64_t(std::min(done, bound)));
      if (interrupted()) {
        acknowledge_interrupt();  // stopping by itself: the watchdog waits (the waves may take a while)
        progress.finish();
        std::string where = "cycle " + std::to_string(done) + " of at most " + std::to_string(bound);
        if (frames.size() > 1) where += ", frame " + std::to_string(host.frame_index());
        if (!rtl.config) {
          // (the frame's slice: a stream from a later slice counts from its first)
          const int f = std::min<int>(host.frame_index(), int(frames.size()) - 1);
          where += ", slice " +
                   std::to_string(sys.cycle_core().address_generator.slice() + host.frames()[size_t(f)].program.first_slice) +
                   " of " + std::to_string(frames[size_t(f)]->fz.Nk);
        }
        if (probe) {
          CriticalSection cs;  // the dump is closed and renamed whole before the process ends
          probe->finish();
          where += "; waves up to cycle " + std::to_string(done - 1) + " in " + opt.waves.path;
        }
        if (rtl_model && !opt.waves.path.empty()) {
          CriticalSection cs;
          rtl_model->trace_close();
          where += "; waves in " + opt.waves.path;
        }
        throw Interrupted(interrupt_signal(), where);
      }
    }
    progress.finish();
  }
  r.sim_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
  if (rtl_model && !opt.waves.path.empty()) {
    rtl_model->trace_close();
    r.waves = opt.waves.path;
    // the GTKWave save file beside it: the frame's strobes, then per pipeline and group the
    // paper's registers (W0-D, W<s>-c, the folding selectors), then the ports
    const std::string c = std::string(sys.core.name()) + ".rtl.ppconv_core.";
    std::vector<WaveGroup> groups{{"core", {c + "clk_i", c + "rst_ni", c + "frame_start_i", c + "frame_done_o"}}};
    // The element words are 64 bits wide in the Verilog (sign-extended values): the save file shows
    // each register at its own width and signedness, as rtl/ppconv_core.v sizes it: W0-D the tap's
    // value (B + 1 bits in the i-group, STAGE_W in the j- and k-groups), W<s>-c the partial sum
    // (SUM_W = max(STAGE_W, B + 1) + WEIGHT_W + clog2(M + 1) + 2; 64 in the tables' mode).
    WaveShows show;
    int clog2 = 0;
    while ((1 << clog2) < params.M + 1) ++clog2;
    const int tap_i = params.voxel_bits + 1, tap_jk = params.stage_bits;
    const int sum_w = opt.table.on ? 64 : std::max(tap_jk, tap_i) + params.weight_bits + clog2 + 2;
    for (int n = 0; n < params.Np; ++n)
      for (const char* g : {"i_group", "j_group", "k_group"}) {
        const std::string b = c + "pipe[" + std::to_string(n) + "]." + g + ".";
        WaveGroup w{"pipe[" + std::to_string(n) + "]." + g, {b + "W0_D", b + "W0_c_v_q"}};
        show[b + "W0_D"] = {opt.table.on ? 64 : std::string(g) == "i_group" ? tap_i : tap_jk, true};
        show[b + "W0_c_v_q"] = {sum_w, true};
        for (int st = 1; st < params.M; ++st) {
          const std::string sb = b + "stage[" + std::to_string(st) + "].";
          w.signals.push_back(sb + "W_sel");
          w.signals.push_back(sb + "W_c_v_q");
          show[sb + "W_c_v_q"] = {sum_w, true};
        }
        groups.push_back(std::move(w));
      }
    groups.push_back({"ports", {c + "bank_req_o", c + "bank_rdata_i", c + "smp_o", c + "bp_rreq_o", c + "bp_wreq_o"}});
    r.gtkw = std::filesystem::path(opt.waves.path).replace_extension(".gtkw").string();
    write_gtkw(r.gtkw, opt.waves.path, groups, show);
  }
  if (rtl.config && !opt.coverage.empty() && !rtl_coverage_write(opt.coverage))
    throw std::logic_error("the coverage of " + std::string(rtl.config->name) + " could not be written");
  if (lockstep) {
    r.lockstep_cycles = lockstep->compared_cycles;
    if (lockstep->mismatch && !r.mismatch) {
      r.mismatch = true;
      r.first_mismatch = lockstep->first_mismatch;
      for (auto& o : out)
        if (!o.mismatch) { o.mismatch = true; o.first_mismatch = lockstep->first_mismatch; break; }
    }
  }
  for (size_t f = 0; f < frames.size(); ++f) {
    CycleFrame& o = out[f];
    const Host::Frame& hf = host.frames()[f];
    o.baseplane = hf.baseplane;
    o.voxels = frames[f]->cfg.frame_voxels(frames[f]->fz);
    o.row_cycles = hf.program.get(ROW_CYCLES);
    o.slice_cycles = hf.program.get(SLICE_CYCLES);
    o.preamble = hf.program.get(PREAMBLE);
    if (hf.done < 0) {
      if (opt.max_cycles < 0 && !o.mismatch && !mon.mismatch) {
        o.mismatch = true;
        o.first_mismatch = "the frame did not end within " + std::to_string(bound) + " cycles";
      }
      continue;
    }
    o.cycles = hf.cycles();
    o.register_write_cycles = hf.register_write_cycles();
    o.stream_cycles = hf.stream_cycles();
    o.read_cycles = long(hf.reads_after - hf.reads_before) / params.Np;
    o.latency = o.stream_cycles - o.read_cycles;
  }
  if (window && out[0].cycles > 0) {
    // The frame's figures from the run's: the full program's extra register writes and the reads
    // of the slices it did not stream (the frame formula: writes + voxels / N_p + L).
    CycleFrame& o = out[0];
    const Prepared& p = p0;
    win.simulated_cycles = o.cycles;
    win.samples = o.samples;
    const long more_writes = long(full.writes.size()) - long(host.frames()[0].program.writes.size());
    const long more_reads = full.read_cycles() - host.frames()[0].program.read_cycles();
    o.cycles += more_writes + more_reads;
    o.register_write_cycles += more_writes;
    o.stream_cycles += more_reads;
    o.read_cycles += more_reads;
    // golden-fixed's slices after the window, onto the base plane the core left
    const auto g0 = std::chrono::steady_clock::now();
    // (the checker's golden-fixed base plane the same way: when it equals the core's, the same
    // slices onto it give the same image, composited once)
    const bool golden_same = cosims[0] && o.golden_baseplane.width == o.baseplane.width &&
                             o.golden_baseplane.height == o.baseplane.height && o.golden_baseplane.px == o.baseplane.px;
    FixedCompositor c(params.fmt, p.transfer, p.fz.base_w, p.fz.base_h);
    c.load(o.baseplane);
    win.golden_samples_after = composite_slices(p, params, win.last + 1, p.fz.Nk - 1, c);
    o.baseplane = c.image();
    if (cosims[0]) {
      // the checker's golden-fixed figures, of the window, made the whole frame's as the image is
      if (golden_same) {
        o.golden_baseplane = o.baseplane;
      } else {
        FixedCompositor g(params.fmt, p.transfer, p.fz.base_w, p.fz.base_h);
        g.load(o.golden_baseplane);
        composite_slices(p, params, win.last + 1, p.fz.Nk - 1, g);
        o.golden_baseplane = g.image();
      }
      o.golden_samples += win.golden_samples_before + win.golden_samples_after;
    }
    win.golden_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
    o.samples = win.golden_samples_before + win.samples + win.golden_samples_after;
  }
  if (window) out[0].window = win;
  if (mon.mismatch && cosim && !cosim->errors().empty()) {
    // stopped inside a frame: the frame that was running
    const int f = std::min(host.frame_index(), int(frames.size()) - 1);
    out[size_t(f)].mismatch = true;
    out[size_t(f)].first_mismatch = cosim->errors().front();
  }
  for (const auto& o : out)
    if (o.mismatch && !r.mismatch) r.mismatch = true, r.first_mismatch = o.first_mismatch;
  r.frames = std::move(out);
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

CycleResult run_cycle_level(const Prepared& p, const CycleOptions& opt) { return run_cycle_frames({&p}, opt); }

RenderRun cycle_render_run(const Prepared& p, const CycleOptions& opt) {
  // a view of several parts: one frame per part, in sequence, in one elaboration
  const PartFrames parts = part_frames(p);
  const CycleResult c = run_cycle_frames(parts.frames, opt);
  const CycleFrame& f = c.frame();
  RenderRun r;
  r.baseplane = f.baseplane;
  r.samples = f.samples;
  r.cycles = f.cycles;
  // a view in parts: each pass's figures; the frame's are their sums (below)
  long w_sum = 0, st_sum = 0, rd_sum = 0, pre_sum = 0, lat_sum = 0, total = 0;
  uint64_t vox_sum = 0, samples = 0;
  if (p.multi_part()) {
    nlohmann::json passes = nlohmann::json::array();
    for (const CycleFrame& o : c.frames) {
      r.part_baseplanes.push_back(o.baseplane);
      passes.push_back({{"cycles", o.cycles}, {"register_write_cycles", o.register_write_cycles},
                        {"read_cycles", o.read_cycles}, {"samples", o.samples}});
      total += o.cycles, samples += o.samples, w_sum += o.register_write_cycles, st_sum += o.stream_cycles;
      rd_sum += o.read_cycles, pre_sum += o.preamble, lat_sum += o.latency, vox_sum += o.voxels;
    }
    r.cycles = total;
    r.samples = samples;
    r.extra["passes"] = passes;
  }
  r.wall_s = c.wall_s;
  r.extra["frame"] = {{"register_write_cycles", f.register_write_cycles},
                      {"stream_cycles", f.stream_cycles},
                      {"read_cycles", f.read_cycles},
                      {"voxels", f.voxels},
                      {"voxels_per_pipeline", f.voxels / uint64_t(p.cfg.Np)},
                      {"preamble_cycles", f.preamble},
                      {"latency_L", f.latency},
                      {"row_cycles", f.row_cycles},
                      {"slice_cycles", f.slice_cycles},
                      {"formula", "cycles = register writes + voxels/N_p + L"}};
  if (p.multi_part())  // the frame is its passes, each term their sum (the formula holds for each pass)
    r.extra["frame"] = {{"register_write_cycles", w_sum}, {"stream_cycles", st_sum}, {"read_cycles", rd_sum},
                        {"voxels", vox_sum}, {"voxels_per_pipeline", vox_sum / uint64_t(p.cfg.Np)},
                        {"preamble_cycles", pre_sum}, {"latency_L", lat_sum},
                        {"formula", "cycles = register writes + voxels/N_p + L, summed over the passes"}};
  r.extra["cross_check"] = {{"against", "golden-fixed"},
                            {"observation", "every sample on the core's trace port, every base-plane write, the base plane"},
                            {"result", c.mismatch ? "mismatch" : "bit-exact"},
                            {"first_mismatch", c.first_mismatch}};
  r.extra["sc_reports"] = {{"errors", c.sc_errors}, {"warnings", c.sc_warnings}};
  r.extra["simulation_s"] = c.sim_s;  // sc_start alone (wall_s adds elaboration, loading, golden-fixed)
  const long simulated = f.window.on ? f.window.simulated_cycles : *r.cycles;
  r.extra["sim_cycles_per_s"] = c.sim_s > 0 ? double(simulated) / c.sim_s : 0.0;
  if (f.window.on) {
    // what the window saved: the full frame at this run's simulated rate
    const CycleFrame::Window& w = f.window;
    const double rate = c.sim_s > 0 ? double(simulated) / c.sim_s : 0.0;
    const double full_s = rate > 0 ? double(f.cycles) / rate : 0.0;
    r.extra["window"] = {
        {"slices", {w.first, w.last}},
        {"streamed_slices", {w.stream_first, w.stream_last}},
        {"simulated_cycles", w.simulated_cycles},
        {"frame_cycles", f.cycles},
        {"edge_offset", w.edge_offset},
        {"stream_offset", w.stream_offset},
        {"samples", {{"golden_fixed_before", w.golden_samples_before}, {"core", w.samples},
                     {"golden_fixed_after", w.golden_samples_after}}},
        {"golden_fixed_s", w.golden_s},
        {"simulation_s", c.sim_s},
        {"full_frame_simulation_s_estimated", full_s},
        {"saved_s_estimated", full_s - c.sim_s},
        {"how", "the core composites the window's slices onto golden-fixed's base plane of the slices before it; "
                "golden-fixed composites the slices after it onto the base plane the core left; cycle numbers are "
                "a full run's (edge_offset added to the run's clock edges, stream_offset to its stream cycles)"}};
  }
  r.extra["resources"] = c.resources;
  if (!c.rtl_config.empty()) {
    r.extra["rtl"] = {{"configuration", c.rtl_config},
                      {"core", c.core},
                      {"lockstep", opt.lockstep ? nlohmann::json{{"against", "the SystemC cycle core"},
                                                                 {"compared_cycles", c.lockstep_cycles}}
                                                : nlohmann::json("off")}};
    if (!opt.coverage.empty()) r.extra["rtl"]["coverage"] = opt.coverage;
  }
  if (opt.fault != FAULT_NONE) r.extra["fault"] = fault_name(opt.fault);
  if (!c.waves.empty())
    r.extra["waves"] = {{"dump", c.waves}, {"gtkw", c.gtkw}, {"signals", c.wave_signals},
                        {"command", "gtkwave " + c.waves + " " + c.gtkw}};
  if (c.mismatch) r.failure = "cross-check: " + c.first_mismatch;
  return r;
}

}  // namespace ppconv

// libsystemc's own main() would call sc_main(); ppconv's executables have their own main() and
// elaborate through run_cycle_level(), so this is only reached if that main() were linked in.
int sc_main(int, char**) {
  std::fprintf(stderr, "ppconv: internal error: SystemC's main() was linked instead of ppconv's\n");
  return 3;
}
