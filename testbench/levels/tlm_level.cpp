#include "levels/tlm_level.h"

#include "levels/levels.h"

#include <chrono>
#include <cmath>

#include "golden/shearwarp.h"
#include "modules/tlm_top.h"

namespace ppconv {

TlmResult run_tlm_level(const Prepared& p, const TlmOptions& opt) {
  TlmResult r;
  const auto t0 = std::chrono::steady_clock::now();
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  arch::TlmTopOptions to;
  to.quantum_cycles = opt.quantum_cycles;
  to.threads = opt.threads;
  arch::TlmTop top("tlm_top", p, to);
  for (const auto& k : opt.pokes) top.poke(k.bank, k.index, k.value);
  const auto t1 = std::chrono::steady_clock::now();
  try {
    sc_core::sc_start();
  } catch (const sc_core::sc_report& e) {
    r.failure = e.what();
  } catch (const std::exception& e) {
    r.failure = e.what();
  }
  const auto t2 = std::chrono::steady_clock::now();
  r.elaborate_s = std::chrono::duration<double>(t1 - t0).count();
  r.simulate_s = std::chrono::duration<double>(t2 - t1).count();
  const arch::Geometry& g = top.geo;
  const auto& ag = *top.address_generator;
  const auto& cv = *top.convolution;
  r.baseplane = cv.compositor().image();
  r.samples = cv.samples();
  r.memory_cycle_ns = p.cfg.memory_cycle_ns;
  r.quantum_ns = top.quantum.to_seconds() * 1e9;
  r.threads = cv.threads();
  r.cycles_estimate = std::lround(ag.frame_end() / top.memory_cycle);
  r.reads = ag.read_cycles();
  r.preamble = ag.preamble_cycles();
  r.latency = r.cycles_estimate - r.reads;
  r.latency_derived = arch::tlm_latency(g);
  r.bank_transactions = ag.bank_transactions();
  r.row_transactions = ag.row_transactions();
  r.gather_transactions = ag.gather_transactions();
  r.transactions = r.bank_transactions + r.row_transactions;
  r.syncs = ag.syncs();
  for (const auto& b : top.bank) r.words_read += b.words_read();
  r.bank_words = uint64_t(top.bank[0].size());
  r.loaded_bytes = top.loaded_bytes();
  r.frame_done = ag.done() && cv.frame_done();
  if (r.failure.empty() && !r.frame_done) r.failure = "the frame did not finish";
  r.sc_errors = sc_core::sc_report_handler::get_count(sc_core::SC_ERROR);
  r.sc_warnings = sc_core::sc_report_handler::get_count(sc_core::SC_WARNING);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

RenderRun tlm_render_run(const Prepared& p) {
  {
    const TlmResult t = run_tlm_level(p);
    const arch::Geometry g = arch::make_geometry(p.cfg, p.fz);
    RenderRun r;
    r.baseplane = t.baseplane;
    r.samples = t.samples;
    r.cycles = t.cycles_estimate;
    r.wall_s = t.wall_s;
    const long read_cycles = long(g.read_cycles());
    const long formula = read_cycles + arch::tlm_latency(g);
    r.extra["frame"] = {{"read_cycles", t.reads},
                        {"preamble_cycles", t.preamble},
                        {"latency_L", t.latency},
                        {"formula", "cycles = V^3/N_p + L (estimated: the sum of the annotated delays)"}};
    nlohmann::json groups = nlohmann::json::object();
    for (int a = 0; a < 3; ++a) groups[std::string(1, "ijk"[a])] = arch::tlm_group_latency(g, a);
    r.extra["tlm"] = {
        {"transactions", t.transactions},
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
        {"cycle_level_formula",
         {{"expression", "V^3/N_p + preamble + 3 + sum over the i, j, k groups of A + (M-1)(1 + period) + 1"},
          {"read_cycles", read_cycles},
          {"preamble_cycles", g.preamble_cycles()},
          {"group_latencies", groups},
          {"L", arch::tlm_latency(g)},
          {"cycles", formula},
          {"estimate_minus_formula", t.cycles_estimate - formula},
          {"verified",
           "test_tlm compares the estimate with run_cycle_level's measured count; test_arch checks the "
           "formula against the cycle level"}}}};
    // Cross-check against golden-fixed (timed apart: not part of the level's wall time).
    const auto t0 = std::chrono::steady_clock::now();
    const auto gold = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer);
    const ImageError e = compare_images(t.baseplane, gold.baseplane);
    const bool exact = e.max_abs == 0 && gold.samples == t.samples;
    r.extra["cross_check"] = {{"against", "golden-fixed"},
                              {"observation", "every base-plane pixel and the sample count"},
                              {"result", exact ? "bit-exact" : "mismatch"},
                              {"max_abs", e.max_abs},
                              {"golden_samples", gold.samples},
                              {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    r.extra["sc_reports"] = {{"errors", t.sc_errors}, {"warnings", t.sc_warnings}};
    r.extra["simulation_s"] = t.simulate_s;  // sc_start alone, as the cycle level reports it
    if (!t.failure.empty())
      r.failure = "tlm: " + t.failure;
    else if (!exact)
      r.failure = "cross-check: the base plane differs from golden-fixed (max abs " + std::to_string(e.max_abs) +
                  ", samples " + std::to_string(t.samples) + " vs " + std::to_string(gold.samples) + ")";
    return r;
  }
}

}  // namespace ppconv
