#include "levels/tlm_level.h"

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>

#include "driver/driver.h"
#include "golden/error.h"
#include "golden/shearwarp.h"
#include "levels/levels.h"
#include "modules/core_timing.h"
#include "modules/tlm_top.h"
#include "support/progress.h"

namespace ppconv {
namespace {

using namespace hw;

// The tlm level's host: for each frame (a view's parts run as frames in sequence) writes the
// frame's registers through the register target, one T_m each, then starts the frame and waits
// for its end, where `on_end` takes its base plane.
class TlmHost : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<TlmHost> socket{"socket"};
  TlmHost(sc_core::sc_module_name n, const std::vector<FrameProgram>& progs, TlmTop& top)
      : sc_module(n), progs_(progs), top_(top) {
    SC_HAS_PROCESS(TlmHost);
    SC_THREAD(run);
  }
  std::vector<sc_core::sc_time> write_time, start_time;  // per frame: its first write, its frame_start
  std::function<void(size_t frame)> on_end;
  bool failed = false;

 private:
  void run() {
    tlm_utils::tlm_quantumkeeper qk;
    qk.reset();
    tlm::tlm_generic_payload t;
    uint64_t data = 0;
    t.set_command(tlm::TLM_WRITE_COMMAND);
    t.set_data_ptr(reinterpret_cast<unsigned char*>(&data));
    t.set_data_length(8);
    t.set_streaming_width(8);
    auto write = [&](uint64_t addr, uint64_t value) {
      data = value;
      t.set_address(addr);
      t.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
      sc_core::sc_time d = qk.get_local_time();
      socket->b_transport(t, d);
      qk.set(d);
      if (t.is_response_error()) failed = true;
    };
    for (size_t f = 0; f < progs_.size(); ++f) {
      write_time.push_back(sc_core::sc_time_stamp() + qk.get_local_time());
      for (const auto& [addr, value] : progs_[f].writes) write(uint64_t(addr) * 8, value);
      start_time.push_back(sc_core::sc_time_stamp() + qk.get_local_time());
      write(kFrameStartAddress, 1);
      qk.sync();
      wait(top_.address_generator->frame_done());
      qk.reset();
      if (on_end) on_end(f);
    }
    sc_core::sc_stop();
  }
  const std::vector<FrameProgram>& progs_;
  TlmTop& top_;
};

}  // namespace

TlmResult run_tlm_frames(const std::vector<const Prepared*>& frames, const TlmOptions& opt) {
  TlmResult r;
  const Prepared& p = *frames.front();
  const auto t0 = std::chrono::steady_clock::now();
  if (p.cfg.M > kMaxTaps)
    throw InputError(p.source, p.cfg.kernel.kind == KernelKind::box ? "kernel.width" : "kernel.name",
                     "M = " + std::to_string(p.cfg.M) + " exceeds the core's " + std::to_string(kMaxTaps) + " taps");
  for (const auto& f : fault_catalogue())
    if (f.fault == opt.fault && !f.tlm)
      throw InputError(f.name, "--fault", "the fault hits a block the tlm level does not have (the cycle level has it)");
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  const CoreParams& params = p.cfg.core;
  std::vector<FrameProgram> progs;
  size_t base_words = 1;
  for (const Prepared* f : frames) {
    progs.push_back(program_scene(*f, params, opt.fault));
    base_words = std::max(base_words, size_t(f->fz.base_w) * size_t(f->fz.base_h));
  }
  const sc_core::sc_time tm(p.cfg.memory_cycle_ns, sc_core::SC_NS);
  const size_t bank_words = size_t(p.cfg.layout.bank_words());
  TlmTopOptions to;
  to.threads = opt.threads;
  to.timing_only = opt.timing_only;
  TlmTop top("tlm_top", params, bank_words, opt.timing_only ? 1 : base_words, tm,
             TlmBank::word_bytes_for(p.volume.bits), to);
  // The host's load over the banks' debug ports: the driver's layout, one transfer per bank.
  if (!opt.timing_only) {
    std::vector<std::vector<uint16_t>> words(size_t(params.Np), std::vector<uint16_t>(bank_words, 0));
    std::vector<uint16_t*> banks;
    for (auto& w : words) banks.push_back(w.data());
    load_banks(p.volume, p.cfg.layout, banks);
    for (int n = 0; n < params.Np; ++n) top.write_words(n, 0, words[size_t(n)].data(), bank_words);
  }
  for (const auto& pk : opt.pokes) top.poke(pk.bank, pk.index, pk.value);
  TlmHost host("host", progs, top);
  host.socket.bind(top.registers.socket);
  const auto& ag = *top.address_generator;
  const auto& cv = *top.convolution;
  host.on_end = [&](size_t f) {
    TlmFrame o;
    const int w = frames[f]->fz.base_w, h = frames[f]->fz.base_h;
    if (!opt.timing_only) {
      Image img(w, h);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const Accum& a = top.baseplane.at(x, y);
          auto& px = img.px[size_t(y) * size_t(w) + size_t(x)];
          px[0] = float(std::ldexp(double(a.r), -params.fmt.color_bits));
          px[1] = float(std::ldexp(double(a.g), -params.fmt.color_bits));
          px[2] = float(std::ldexp(double(a.b), -params.fmt.color_bits));
          px[3] = float(std::ldexp(double(a.a), -params.fmt.alpha_bits));
        }
      o.baseplane = std::move(img);
    }
    o.samples = cv.samples();
    o.cycles_estimate = std::lround((ag.frame_end() - host.write_time[f]) / tm);
    o.register_write_cycles = std::lround((host.start_time[f] - host.write_time[f]) / tm) + 1;
    o.stream_cycles = o.cycles_estimate - o.register_write_cycles;
    o.reads = ag.read_cycles();
    o.preamble = ag.preamble_cycles();
    o.latency = o.stream_cycles - o.reads;
    r.frames.push_back(std::move(o));
  };
  const auto t1 = std::chrono::steady_clock::now();
  try {
    // sc_start in steps of simulated time (each about 50 ms of wall time; the quantum is a slice),
    // the progress line between them, as the cycle level does; whatever is left of the frame past
    // the cycle level's bound on it runs as one sc_start, as it would without the steps
    long bound = 0;
    for (const FrameProgram& prog : progs)
      bound += long(prog.writes.size()) + 2 + prog.get(PREAMBLE) + prog.read_cycles() + 64 +
               3L * params.M * (1 + params.k_delay_capacity + params.j_delay_capacity);
    Progress progress("tlm", "cycles", uint64_t(bound), opt.progress);
    const char* warn_env = std::getenv("PPCONV_WARN_AFTER_S");
    progress.warn_if_longer_than(warn_env && *warn_env ? std::atof(warn_env) : 60.0);
    long done = 0, chunk = 1024;
    while (done < bound && sc_core::sc_get_status() != sc_core::SC_STOPPED) {
      const long step = std::min(chunk, bound - done);
      const auto c0 = std::chrono::steady_clock::now();
      sc_core::sc_start(tm * double(step));
      done += step;
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
      if (dt < 0.025 && chunk < (1L << 24)) chunk *= 2;
      else if (dt > 0.1 && chunk > 64) chunk /= 2;
      progress.update(uint64_t(std::min(done, bound)));
    }
    progress.finish();
    if (sc_core::sc_get_status() != sc_core::SC_STOPPED) sc_core::sc_start();
  } catch (const sc_core::sc_report& e) {
    r.failure = e.what();
  } catch (const std::exception& e) {
    r.failure = e.what();
  }
  const auto t2 = std::chrono::steady_clock::now();
  r.elaborate_s = std::chrono::duration<double>(t1 - t0).count();
  r.simulate_s = std::chrono::duration<double>(t2 - t1).count();
  if (!r.frames.empty()) {
    // the first frame's figures (a single frame's); the frame's cycles: every part's
    const TlmFrame& f0 = r.frames.front();
    r.baseplane = f0.baseplane;
    r.register_write_cycles = f0.register_write_cycles;
    r.reads = f0.reads;
    r.preamble = f0.preamble;
    r.samples = 0;
    r.cycles_estimate = 0;
    for (const TlmFrame& f : r.frames) r.samples += f.samples, r.cycles_estimate += f.cycles_estimate;
    r.stream_cycles = f0.stream_cycles;
    r.latency = f0.latency;
  }
  r.memory_cycle_ns = p.cfg.memory_cycle_ns;
  r.quantum_ns = ag.quantum().to_seconds() * 1e9;
  r.threads = cv.threads();
  r.register_transactions = top.registers.writes() + 1;
  r.bank_transactions = ag.bank_transactions();
  r.row_transactions = ag.row_transactions();
  r.gather_transactions = ag.gather_transactions();
  r.transactions = r.register_transactions + r.bank_transactions + r.row_transactions;
  r.syncs = ag.syncs();
  for (const auto& b : top.bank) r.words_read += b.words_read();
  r.bank_words = bank_words;
  r.loaded_bytes = top.loaded_bytes();
  r.frame_done = ag.done() && cv.frame_done() && r.frames.size() == frames.size();
  if (host.failed && r.failure.empty()) r.failure = "a register write was refused";
  if (r.failure.empty() && !r.frame_done) r.failure = "the frame did not finish";
  r.sc_errors = sc_core::sc_report_handler::get_count(sc_core::SC_ERROR);
  r.sc_warnings = sc_core::sc_report_handler::get_count(sc_core::SC_WARNING);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

TlmResult run_tlm_level(const Prepared& p, const TlmOptions& opt) { return run_tlm_frames({&p}, opt); }

RenderRun tlm_render_run(const Prepared& p, const TlmOptions& opt) {
  const PartFrames parts = part_frames(p);
  const std::vector<const Prepared*>& frames = parts.frames;
  const TlmResult t = run_tlm_frames(frames, opt);
  RenderRun r;
  r.baseplane = t.baseplane;
  // a view in parts: each pass's figures; the frame's are their sums (below)
  long w_sum = 0, st_sum = 0, rd_sum = 0, pre_sum = 0, lat_sum = 0;
  if (p.multi_part()) {
    nlohmann::json passes = nlohmann::json::array();
    for (const TlmFrame& f : t.frames) {
      // (every part's base plane, or none when a frame did not finish: the failure says so)
      if (t.frames.size() == frames.size()) r.part_baseplanes.push_back(f.baseplane);
      passes.push_back({{"cycles", f.cycles_estimate}, {"register_write_cycles", f.register_write_cycles},
                        {"read_cycles", f.reads}, {"samples", f.samples}});
      w_sum += f.register_write_cycles, st_sum += f.stream_cycles, rd_sum += f.reads, pre_sum += f.preamble,
          lat_sum += f.latency;
    }
    r.extra["passes"] = passes;
  }
  r.samples = t.samples;
  r.cycles = t.cycles_estimate;
  r.wall_s = t.wall_s;
  r.extra["frame"] = {{"register_write_cycles", t.register_write_cycles},
                      {"stream_cycles", t.stream_cycles},
                      {"read_cycles", t.reads},
                      {"voxels", p.cfg.frame_voxels(p.fz)},
                      {"voxels_per_pipeline", p.cfg.frame_reads(p.fz)},
                      {"preamble_cycles", t.preamble},
                      {"latency_L", t.latency},
                      {"formula", "cycles = register writes + voxels/N_p + L (estimated: the sum of the annotated delays)"}};
  if (p.multi_part()) {  // each term summed over the passes
    uint64_t vox = 0;
    for (const Factorization& f : p.parts) vox += p.cfg.frame_voxels(f);
    r.extra["frame"] = {{"register_write_cycles", w_sum}, {"stream_cycles", st_sum}, {"read_cycles", rd_sum},
                        {"voxels", vox}, {"voxels_per_pipeline", vox / uint64_t(p.cfg.Np)},
                        {"preamble_cycles", pre_sum}, {"latency_L", lat_sum},
                        {"formula", "cycles = register writes + voxels/N_p + L, summed over the passes (estimated)"}};
  }
  r.extra["tlm"] = {{"transactions", t.transactions},
                    {"register_writes", t.register_transactions},
                    {"bank_reads", t.bank_transactions},
                    {"gather_reads", t.gather_transactions},
                    {"row_writes", t.row_transactions},
                    {"words_read", t.words_read},
                    {"quantum_ns", t.quantum_ns},
                    {"syncs", t.syncs},
                    {"host_threads", t.threads},
                    {"elaboration_s", t.elaborate_s},
                    {"simulation_s", t.simulate_s},
                    {"cycle_estimate", t.cycles_estimate},
                    {"verified", "test_tlm compares the estimate with the cycle level's measured count"}};
  // Cross-check against golden-fixed (timed apart: not part of the level's wall time).
  const auto t0 = std::chrono::steady_clock::now();
  ShearWarpResult gold;
  ImageError e;
  bool exact = t.frames.size() == frames.size();
  for (size_t f = 0; f < frames.size() && f < t.frames.size(); ++f) {
    const auto g = shearwarp_fixed(p.volume, frames[f]->fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border);
    const ImageError ef = compare_images(t.frames[f].baseplane, g.baseplane);
    exact = exact && ef.max_abs == 0 && g.samples == t.frames[f].samples;
    e.max_abs = std::max(e.max_abs, ef.max_abs);
    gold.samples += g.samples;
  }
  r.extra["cross_check"] = {{"against", "golden-fixed"},
                            {"observation", "every base-plane pixel and the sample count"},
                            {"result", exact ? "bit-exact" : "mismatch"},
                            {"max_abs", e.max_abs},
                            {"golden_samples", gold.samples},
                            {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
  r.extra["sc_reports"] = {{"errors", t.sc_errors}, {"warnings", t.sc_warnings}};
  r.extra["simulation_s"] = t.simulate_s;  // sc_start alone, as the cycle level reports it
  r.extra["sim_cycles_per_s"] = t.simulate_s > 0 ? double(t.cycles_estimate) / t.simulate_s : 0.0;
  if (opt.fault != FAULT_NONE) r.extra["fault"] = fault_name(opt.fault);
  if (!t.failure.empty())
    r.failure = "tlm: " + t.failure;
  else if (!exact)
    r.failure = "cross-check: the base plane differs from golden-fixed (max abs " + std::to_string(e.max_abs) +
                ", samples " + std::to_string(t.samples) + " vs " + std::to_string(gold.samples) + ")";
  return r;
}

}  // namespace ppconv
