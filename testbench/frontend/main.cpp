// ppconv — command line. Exit status: 0 success, 1 a check failed (compare above --max-rmse),
// 2 bad input (one line naming the file and the field), 3 internal error.
#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <iostream>

#include "golden/error.h"
#include "frontend/estimate.h"
#include "frontend/image_io.h"
#include "frontend/bench.h"
#include "frontend/report.h"
#include "frontend/fixed_sweep.h"
#include "frontend/render.h"
#include "frontend/report_meta.h"
#include "frontend/table_verdict.h"
#include "frontend/version.h"
#include "support/interrupt.h"
#include "support/progress.h"
#include "levels/rtl_select.h"
#include "levels/vectors.h"
#include "levels/tables.h"
#include "modules/register_map.h"
#include "regress/command.h"

namespace {

// The memory this process may still take: the lower of /proc/meminfo's MemAvailable and the
// cgroup's (v2) limit less its usage (and PPCONV_MEMORY_LIMIT_BYTES, for the tests); 0 when none
// is known.
uint64_t available_memory_bytes() {
  uint64_t best = 0;
  auto take = [&best](uint64_t v) { best = best ? std::min(best, v) : v; };
  if (std::FILE* f = std::fopen("/proc/meminfo", "r")) {
    char line[256];
    unsigned long long kb = 0;
    while (std::fgets(line, sizeof line, f))
      if (std::sscanf(line, "MemAvailable: %llu kB", &kb) == 1) take(uint64_t(kb) * 1024);
    std::fclose(f);
  }
  auto read_u64 = [](const char* path, uint64_t* v) {
    std::FILE* f = std::fopen(path, "r");
    if (!f) return false;
    unsigned long long x = 0;
    const bool ok = std::fscanf(f, "%llu", &x) == 1;  // "max" reads as no number: no limit
    std::fclose(f);
    *v = x;
    return ok;
  };
  if (const char* t = std::getenv("PPCONV_MEMORY_LIMIT_BYTES")) take(std::strtoull(t, nullptr, 10));  // (the tests)
  uint64_t limit = 0, used = 0;
  if (read_u64("/sys/fs/cgroup/memory.max", &limit) && read_u64("/sys/fs/cgroup/memory.current", &used) && limit > used)
    take(limit - used);
  return best;
}

int cmd_render(const ppconv::Scene& scene, std::string level, const std::string& out, nlohmann::json meta, int threads,
               bool quiet, const ppconv::CycleOptions& copt) {
  using namespace ppconv;
  const bool from_scene = level.empty();
  if (from_scene) level = scene.render.level;
  bool known = false;
  for (const auto& l : available_levels()) known |= l == level;
  if (!known) {
    std::string list;
    for (const auto& l : available_levels()) list += (list.empty() ? "" : ", ") + l;
    throw InputError(scene.file, from_scene ? "render.level" : "--level",
                     "level '" + level + "' is not available (this build has " + list + ")");
  }
  // the output folder and its names are checked before any work
  check_output_folder(out);
  // Progress goes to stderr only once the input is known good: a bad input stays one line.
  set_phase("the preparation of " + scene.file + " (loading the volume, the view)");
  const Prepared p = prepare(scene);
  if (copt.window_first >= 0) {  // a window of slices: of a one-part view, within its slices
    const std::string w = std::to_string(copt.window_first) + ":" + std::to_string(copt.window_last);
    if (p.multi_part())
      throw InputError(w, "--window-slices", "this view is rendered in " + std::to_string(p.parts.size()) +
                                                 " parts (its rays span several principal axes); a window of slices is "
                                                 "of a one-part view");
    if (copt.window_first < p.fz.k_first || copt.window_last >= p.fz.Nk)
      throw InputError(w, "--window-slices", "the frame's slices are " + std::to_string(p.fz.k_first) + ":" +
                                                 std::to_string(p.fz.Nk - 1));
  }
  if (scene.hardware.border_slots && !p.cfg.border)
    std::fprintf(stderr, "ppconv: note: %s: hardware.border_slots: the volume's side of 1024 leaves no room for the "
                         "border slots; this frame streams the paper's slots\n", scene.file.c_str());
  // the run's cost before it starts (the regression's estimate): refused when its memory exceeds
  // what this machine has free; said when it will take over a minute
  {
    const ppconv::Estimate e = ppconv::estimate_run(p, level);
    const uint64_t free_bytes = available_memory_bytes();
    if (free_bytes && e.memory_bytes > free_bytes)
      throw ppconv::InputError(scene.file, "memory",
                               "the run's estimated peak memory, " + std::to_string(e.memory_bytes >> 20) +
                                   " MiB, exceeds the " + std::to_string(free_bytes >> 20) +
                                   " MiB available (MemAvailable or the cgroup's limit); reduce volume.size or "
                                   "view.image, or choose a faster level (ppconv render SCENE --estimate)");
    if (!quiet && e.time_s > 60)
      std::fprintf(stderr, "ppconv: this run is estimated to take %.0f s (ppconv render SCENE --estimate; --quiet hides this)\n",
                   e.time_s);
  }
  const auto announce = [&p, level, quiet] {
    if (quiet) return;
    std::string base = "base plane " + std::to_string(p.fz.base_w) + "x" + std::to_string(p.fz.base_h);
    if (p.multi_part()) {
      // a view in parts: each part's principal axis and base plane
      base = std::to_string(p.parts.size()) + " parts (its rays span several principal axes), base planes";
      for (const Factorization& f : p.parts)
        base += std::string(" ") + (f.mirror_k ? "-" : "+") + "xyz"[f.axis_k] + " " + std::to_string(f.base_w) + "x" +
                std::to_string(f.base_h);
    }
    std::fprintf(stderr, "ppconv: %s: V = %d, N_p = %d, M = %d (%s), %s, rendering...\n", level.c_str(), p.cfg.V,
                 p.cfg.Np, p.cfg.M, to_string(p.cfg.kernel.kind), base.c_str());
  };
  LevelOptions lo;
  lo.compare = true;
  lo.threads = threads;
  lo.cycle = copt;
  // the cycle and rtl levels check the waves' scope and window against the elaborated core:
  // their line comes once the simulation starts
  if (level == "cycle" || level == "rtl") lo.cycle.on_simulate = announce;
  else announce();
  set_phase("the " + level + " render of " + scene.file);
  const RenderRun r = [&] {
    // the golden renderers' slices and rows (and golden-fixed's and golden-float's frames the
    // checks render) on stderr past two seconds; the tlm, cycle and rtl levels print their cycles
    ProgressWatch watch(!quiet);
    return render_level(p, level, lo);
  }();
  set_phase("the writing of the outputs to " + out);
  // the resolved scene records the level the run used: rerunning the report renders it again
  Scene resolved = scene;
  resolved.render.level = level;
  meta["resolved_scene"] = scene_to_json(resolved);
  write_outputs(p, r, out, meta);
  if (r.failure) {
    std::printf("FAIL: %s\n", r.failure->c_str());
    return 1;
  }
  if (!quiet) {
    std::printf("level         %s\n", level.c_str());
    std::printf("scene         %s\n", scene.file.c_str());
    std::printf("config        V=%d Np=%d M=%d kernel=%s %s\n", p.cfg.V, p.cfg.Np, p.cfg.M, to_string(p.cfg.kernel.kind),
                p.fz.perspective ? "perspective" : "parallel");
    if (r.cycles) {
      // two rates, each saying what it divides by: sc_start's time alone, and the level's wall time
      // (elaboration, loading the banks, the checker's golden-fixed frame included)
      const bool sim = r.extra.contains("simulation_s") && r.extra.contains("sim_cycles_per_s");
      std::printf("cycles        %ld%s\n", *r.cycles, level == "tlm" ? " (estimated: the sum of the annotated delays)" : "");
      if (r.extra.contains("passes")) {  // a view in parts: one pass per part
        std::string line;
        for (const auto& ps : r.extra["passes"]) line += (line.empty() ? "" : " + ") + std::to_string(ps["cycles"].get<long>());
        std::printf("  passes      %zu (one per part): %s cycles\n", r.extra["passes"].size(), line.c_str());
      }
      if (sim)
        std::printf("  rate        %.3f M cycles/s simulated (cycles / sc_start time, %.3f s)\n",
                    r.extra["sim_cycles_per_s"].get<double>() / 1e6, r.extra["simulation_s"].get<double>());
      // (a window of slices: the cycles it simulated)
      const long ran = r.extra.contains("window") ? r.extra["window"]["simulated_cycles"].get<long>() : *r.cycles;
      std::printf("  rate        %.3f M cycles/s wall (%s / the level's wall time, %.3f s)\n",
                  r.wall_s > 0 ? ran / r.wall_s / 1e6 : 0.0, r.extra.contains("window") ? "simulated cycles" : "cycles",
                  r.wall_s);
    }
    if (r.extra.contains("window")) {
      const auto& w = r.extra["window"];
      std::printf("window        slices %ld:%ld at %s (streamed %ld:%ld), %ld of the frame's %ld cycles simulated; "
                  "golden-fixed the slices before and after (%.3f s)\n",
                  w["slices"][0].get<long>(), w["slices"][1].get<long>(), level.c_str(), w["streamed_slices"][0].get<long>(),
                  w["streamed_slices"][1].get<long>(), w["simulated_cycles"].get<long>(), w["frame_cycles"].get<long>(),
                  w["golden_fixed_s"].get<double>());
      std::printf("  saved       %.3f s of simulation (estimated: the whole frame at this run's rate, %.3f s)\n",
                  w["saved_s_estimated"].get<double>(), w["full_frame_simulation_s_estimated"].get<double>());
      std::printf("  cycles      a full run's: this run's clock edge e is its e + %ld\n", w["edge_offset"].get<long>());
    }
    if (r.extra.contains("cross_check")) {
      const auto& cc = r.extra["cross_check"];
      std::printf("cross-check   %s against %s (%s)\n", cc["result"].get<std::string>().c_str(),
                  cc["against"].get<std::string>().c_str(), cc["observation"].get<std::string>().c_str());
    }
    if (r.extra.contains("rtl") && r.extra["rtl"].contains("lockstep") && r.extra["rtl"]["lockstep"].is_object())
      std::printf("lock-step     %s cycles compared with %s, equal\n",
                  r.extra["rtl"]["lockstep"]["compared_cycles"].dump().c_str(),
                  r.extra["rtl"]["lockstep"]["against"].get<std::string>().c_str());
    std::printf("samples       %llu in %.3f s (%.1f M samples/s wall)\n", (unsigned long long)r.samples, r.wall_s,
                r.wall_s > 0 ? r.samples / r.wall_s / 1e6 : 0.0);
    if (r.extra.contains("waves"))
      std::printf("waves         %s (%s signals)\n  open with:   %s\n", r.extra["waves"]["dump"].get<std::string>().c_str(),
                  std::to_string(r.extra["waves"]["signals"].get<uint64_t>()).c_str(),
                  r.extra["waves"]["command"].get<std::string>().c_str());
    if (r.vs_float)
      std::printf("vs golden-float  max_abs %.3g  rmse %.3g  psnr %s dB\n", r.vs_float->max_abs, r.vs_float->rmse,
                  std::isfinite(r.vs_float->psnr_db) ? std::to_string(r.vs_float->psnr_db).c_str() : "inf");
    std::printf("outputs       %s/{final.exr,baseplane.exr,final.png,report.json}\n", out.c_str());
  }
  return 0;
}

// render --estimate: the run's cycles, time and memory, before it starts (frontend/estimate.h).
int cmd_estimate(const ppconv::Scene& scene, std::string level, bool json) {
  using namespace ppconv;
  if (level.empty()) level = scene.render.level;
  const Prepared p = prepare(scene);
  nlohmann::json j = estimate_run(p, level).to_json();
  j["scene"] = scene.file;
  if (json) {
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("level         %s\nscene         %s\ncycles        %s\ntime          %.3g s (estimate)\nmemory        %.1f MB (estimate)\n",
                level.c_str(), scene.file.c_str(), j["cycles"].dump().c_str(), j["time_s"].get<double>(),
                double(j["memory_bytes"].get<uint64_t>()) / 1e6);
  }
  return 0;
}

int cmd_compare(const std::string& a, const std::string& b, double max_rmse, bool json) {
  using namespace ppconv;
  const Image A = read_exr(a), B = read_exr(b);
  if (A.width != B.width || A.height != B.height)
    throw InputError(b, "image", "size " + std::to_string(B.width) + "x" + std::to_string(B.height) + " differs from " +
                                     a + " (" + std::to_string(A.width) + "x" + std::to_string(A.height) + ")");
  const ImageError e = compare_images(A, B);
  if (json) {
    nlohmann::json j = {{"max_abs", e.max_abs}, {"rmse", e.rmse},
                        {"psnr_db", std::isfinite(e.psnr_db) ? nlohmann::json(e.psnr_db) : nlohmann::json(nullptr)}};
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("max_abs %.6g\nrmse    %.6g\npsnr_db %s\n", e.max_abs, e.rmse,
                std::isfinite(e.psnr_db) ? std::to_string(e.psnr_db).c_str() : "inf");
  }
  if (max_rmse >= 0 && e.rmse > max_rmse) {
    if (!json) std::printf("FAIL: rmse %.6g > --max-rmse %.6g\n", e.rmse, max_rmse);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ppconv: a hardware model of the parallel pipeline convolution for perspective shear-warp volume "
               "rendering (Ogata, Pfister, Lauer, Dohi, 2000)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("ppconv ") + ppconv::version() + " (commit " + ppconv::git_commit() + ")",
                       "print ppconv's version and the git commit it was built from");
  const std::vector<std::string> args(argv, argv + argc);
  // SIGINT, SIGTERM: the run stops within a second, no partial output, exit 130 or 143
  ppconv::install_interrupt_handling();

  auto* render = app.add_subcommand("render", "Render a scene at a model level; writes final.exr, baseplane.exr, "
                                              "final.png and report.json");
  std::string scene, level, out = "out";
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false;
  std::string from_report;
  render->add_option("SCENE", scene,
                     "scene file (TOML), builtin:NAME (see `ppconv scenes`), or a report.json to rerun its run");
  render->add_option("--from-report", from_report,
                     "rerun the run REPORT.json records (its resolved scene, level, fault, threads and waves, the dump "
                     "into --out under its file name; --set, --level, --threads and --waves override them)");
  render->add_option("--level", level,
                     "model level: golden-float, golden-fixed, raycast, tlm, cycle, rtl (default: the scene's "
                     "render.level, golden-float)");
  render->add_option("--out", out, "output folder (created if missing)")->capture_default_str();
  render->add_option("--set", sets, "override a scene key: section.key=value (repeatable)");
  render->add_option("--threads", threads, "threads for the golden levels and the ray caster (0 = all cores; at most 1024)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  render->add_flag("--quiet", quiet, "no progress or summary");
  std::string fault_name;
  render->add_option("--fault", fault_name,
                     "tlm, cycle and rtl levels: inject a fault of the catalogue into the model under test (`ppconv "
                     "faults` lists them); the cross-check against golden-fixed must then fail");
  std::string waves, waves_scope, waves_window;
  render->add_option("--waves", waves,
                     "cycle level: dump waves to FILE.fst (or .vcd), with FILE.gtkw beside it; rtl level: Verilator's "
                     "FST dump of the Verilog core");
  render->add_option("--waves-scope", waves_scope,
                     "comma-separated name prefixes to dump, e.g. top.pipe[1] or top.pipe[0].i_group,top.address_generator "
                     "(default: everything)");
  render->add_option("--waves-window", waves_window, "FIRST:LAST cycles to dump (default: the whole frame)");
  std::string window_slices;
  render->add_option("--window-slices", window_slices,
                     "cycle and rtl levels: simulate only the slices FIRST:LAST (sheared k, 0 in front) of a one-part "
                     "view; golden-fixed composites the slices before and after them, bit-exact, and cycle numbers "
                     "and --waves-window stay a full run's");
  bool lockstep = false;
  std::string coverage;
  render->add_flag("--lockstep", lockstep,
                   "rtl level: run the SystemC cycle core beside the Verilog core and compare their ports every cycle");
  render->add_option("--coverage", coverage,
                     "rtl level: write Verilator's line coverage of the core to FILE (coverage.dat; the configurations "
                     "built with coverage, ppconv rtl-configs)");
  bool estimate = false, estimate_json = false;
  render->add_flag("--estimate", estimate, "print the run's cycles, wall time and peak memory, estimated before it starts; render nothing");
  render->add_flag("--json", estimate_json, "with --estimate: one JSON object {level, cycles, voxels, time_s, memory_bytes, scene}");
  auto* rtl_configs = app.add_subcommand("rtl-configs", "List the Verilog core's configurations this build verilated");

  auto* vectors = app.add_subcommand("vectors", "Write a vector folder of the Verilog core's ports for SCENE (one "
                                                "frame at the rtl level, lock-step and cross-check on), or --check one");
  std::string vscene, vout, vcheck;
  std::vector<std::string> vsets;
  vectors->add_option("SCENE", vscene, "scene file (TOML) or builtin:NAME");
  vectors->add_option("--out", vout, "the folder to write (created if missing)");
  vectors->add_option("--set", vsets, "override a scene key: section.key=value (repeatable)");
  vectors->add_option("--check", vcheck, "replay this folder on the verilated core and compare every cycle");

  auto* scenes = app.add_subcommand("scenes", "List the built-in scenes, one line each");
  std::string show_scene;
  bool show_resolved = false;
  scenes->add_option("--show", show_scene, "print the built-in scene NAME (or builtin:NAME) as TOML, its file");
  scenes->add_flag("--resolved", show_resolved, "with --show: every key, the defaults filled in");
  auto* faults = app.add_subcommand("faults", "List the fault catalogue (--fault NAME), one line each");

  auto* compare = app.add_subcommand("compare", "Compare two OpenEXR images: max abs error, RMSE, PSNR");
  std::string ia, ib;
  double max_rmse = -1;
  bool json = false;
  compare->add_option("A", ia, "first image (.exr)")->required();
  compare->add_option("B", ib, "second image (.exr)")->required();
  compare->add_option("--max-rmse", max_rmse, "exit 1 when the RMSE is above this");
  compare->add_flag("--json", json, "print a JSON object {max_abs, rmse, psnr_db}");

  auto* table = app.add_subcommand("table", "Reproduce the paper's Table N (1-4) from simulation");
  int table_n = 0, tV = 0, tNp = 0;
  double tm = 8.0;
  bool table_json = false;
  table->add_option("N", table_n, "table number: 1, 2, 3 or 4")->required()->check(CLI::Range(1, 4));
  table->add_flag("--json", table_json, "print JSON (the shapes README \"The command line\" gives)");
  table->add_option("--V", tV, "Table 3: measure one configuration (with --Np)");
  table->add_option("--Np", tNp, "Table 3: measure one configuration (with --V)");
  table->add_option("--memory-cycle-ns", tm, "Table 4: T_m")->capture_default_str();
  std::string table_fault;
  table->add_option("--fault", table_fault, "Table 3: measure with a fault of the catalogue injected");
  std::string table_level = "cycle";
  table->add_option("--level", table_level, "Tables 1 and 3: cycle (the SystemC core) or rtl (the Verilog core's registers)")
      ->capture_default_str();

  ppconv::regress::RegressCli regress_opt;
  auto* regress = ppconv::regress::add_regress_command(app, regress_opt);
  ppconv::BenchArgs bench_args;
  auto* bench = ppconv::add_bench_subcommand(app, bench_args);
  ppconv::ReportArgs report_args;
  auto* report = ppconv::add_report_subcommand(app, report_args);
  ppconv::FixedSweepArgs sweep_args;
  auto* fixed_sweep = ppconv::add_fixed_sweep_subcommand(app, sweep_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, "ppconv: error: %s (see --help)\n", e.what());
    return 2;
  }
  try {
    ppconv::CycleOptions copt;
    if (*render && !waves.empty()) {
      copt.waves.path = waves;
      const auto ext = std::filesystem::path(waves).extension().string();
      if (ext != ".fst" && ext != ".vcd") throw ppconv::InputError(waves, "--waves", "the dump must be a .fst or .vcd file");
      std::stringstream ss(waves_scope);
      for (std::string item; std::getline(ss, item, ',');)
        if (!item.empty()) copt.waves.scopes.push_back(item);
      if (!waves_window.empty()) {
        const auto colon = waves_window.find(':');
        char* end = nullptr;
        const std::string a = waves_window.substr(0, colon), b = colon == std::string::npos ? "" : waves_window.substr(colon + 1);
        const unsigned long long first = std::strtoull(a.c_str(), &end, 10);
        const bool ok_a = !a.empty() && *end == 0;
        const unsigned long long last = std::strtoull(b.c_str(), &end, 10);
        const bool ok_b = !b.empty() && *end == 0;
        if (colon == std::string::npos || !ok_a || !ok_b || last < first)
          throw ppconv::InputError(waves_window, "--waves-window", "expects FIRST:LAST cycles with FIRST <= LAST");
        copt.waves.first = first;
        copt.waves.last = last;
      }
    } else if (*render && (!waves_scope.empty() || !waves_window.empty())) {
      throw ppconv::InputError("--waves-scope", "--waves", "--waves-scope and --waves-window need --waves FILE.fst");
    }
    if (*render && !window_slices.empty()) {
      // exactly DIGITS:DIGITS (no sign, no space)
      const auto colon = window_slices.find(':');
      const std::string a = window_slices.substr(0, colon), b = colon == std::string::npos ? "" : window_slices.substr(colon + 1);
      const auto digits = [](const std::string& x) {
        return !x.empty() && x.size() <= 7 && std::all_of(x.begin(), x.end(), [](char c) { return c >= '0' && c <= '9'; });
      };
      const bool ok_a = digits(a), ok_b = digits(b);
      const long first = ok_a ? std::stol(a) : -1, last = ok_b ? std::stol(b) : -1;
      if (colon == std::string::npos || !ok_a || !ok_b || last < first)
        throw ppconv::InputError(window_slices, "--window-slices", "expects FIRST:LAST slices with 0 <= FIRST <= LAST");
      copt.window_first = int(first);
      copt.window_last = int(last);
    }
    copt.progress = !quiet;
    copt.lockstep = lockstep;
    copt.coverage = coverage;
    auto parse_fault = [](const std::string& name, const char* opt) {
      ppconv::hw::Fault f = ppconv::hw::FAULT_NONE;
      if (!name.empty() && !ppconv::hw::find_fault(name, &f)) {
        std::string list;
        for (const auto& x : ppconv::hw::fault_catalogue()) list += (list.empty() ? "" : ", ") + std::string(x.name);
        throw ppconv::InputError(name, opt, "unknown fault (the catalogue: " + list + ")");
      }
      return f;
    };
    copt.fault = parse_fault(fault_name, "--fault");
    if (*render) {
      // The scene (or the report to rerun) first: everything else is checked against it.
      if (!from_report.empty() && !scene.empty())
        throw ppconv::InputError(from_report, "--from-report", "takes the place of SCENE: give one of them");
      const std::string scene_arg = scene.empty() ? from_report : scene;
      if (scene_arg.empty()) throw ppconv::InputError("render", "SCENE", "needs SCENE (or --from-report REPORT.json)");
      ppconv::Scene sc;
      nlohmann::json meta = nlohmann::json::object();
      ppconv::ReportRerun rr;
      const bool rerun = !from_report.empty() || ppconv::is_report_path(scene_arg);
      if (rerun) {
        rr = ppconv::load_report(scene_arg, sets);
        sc = rr.scene;
        if (fault_name.empty()) fault_name = rr.fault;
        if (threads == 0) threads = rr.threads;
        copt.fault = parse_fault(fault_name, "--fault");
        meta["rerun_of"] = scene_arg;
      } else {
        sc = ppconv::load_scene(scene_arg, sets);
      }
      const std::string eff_level = level.empty() ? sc.render.level : level;
      if (rerun && waves.empty() && !rr.waves_file.empty()) {
        // the waves of the run the report records, redone (its scope and window) into this run's
        // --out folder under the dump's file name; --waves given here takes their place
        if (eff_level == "cycle" || eff_level == "rtl") {
          copt.waves.path = (std::filesystem::path(out) / rr.waves_file).string();
          copt.waves.scopes = rr.waves_scopes;
          if (rr.waves_window) copt.waves.first = rr.waves_first, copt.waves.last = rr.waves_last;
          waves = copt.waves.path;
          if (rr.waves_window) waves_window = std::to_string(rr.waves_first) + ":" + std::to_string(rr.waves_last);
        } else if (!quiet) {
          std::fprintf(stderr, "ppconv: the report's waves (%s) are not redone: this run is at %s, waves come from "
                               "the cycle or rtl level\n", rr.waves_file.c_str(), eff_level.c_str());
        }
      }
      if (rerun && window_slices.empty() && rr.window_first >= 0 && !estimate) {
        // the report's window of slices, redone at the cycle and rtl levels; --window-slices here takes its place
        if (eff_level == "cycle" || eff_level == "rtl") {
          copt.window_first = rr.window_first;
          copt.window_last = rr.window_last;
          window_slices = std::to_string(rr.window_first) + ":" + std::to_string(rr.window_last);
        } else if (!quiet) {
          std::fprintf(stderr, "ppconv: the report's window of slices (%d:%d) is not redone: this run is at %s, which "
                               "renders the whole frame\n", rr.window_first, rr.window_last, eff_level.c_str());
        }
      }
      if (!fault_name.empty() && eff_level != "cycle" && eff_level != "tlm" && eff_level != "rtl")
        throw ppconv::InputError(fault_name, "--fault",
                                 "faults are injected into the model under test: --level cycle, tlm or rtl");
      if (!waves.empty() && eff_level != "cycle" && eff_level != "rtl")
        throw ppconv::InputError(waves, "--waves",
                                 "waves come from the cycle or rtl level, this run is at " + eff_level +
                                     " (add --level cycle or --level rtl)");
      if (!window_slices.empty() && eff_level != "cycle" && eff_level != "rtl")
        throw ppconv::InputError(window_slices, "--window-slices",
                                 "a window of slices is what the cycle or rtl level simulates; this run is at " + eff_level +
                                     ", which renders the whole frame anyway (add --level cycle or --level rtl)");
      if (!window_slices.empty() && estimate)
        throw ppconv::InputError(window_slices, "--window-slices", "--estimate gives the whole frame's figures; give one of them");
      if ((lockstep || !coverage.empty()) && eff_level != "rtl")
        throw ppconv::InputError(lockstep ? "render" : coverage, lockstep ? "--lockstep" : "--coverage",
                                 "only the rtl level has it (--level rtl)");
      if (eff_level == "rtl" && !waves.empty() && (!copt.waves.scopes.empty() || !waves_window.empty()))
        throw ppconv::InputError(waves, copt.waves.scopes.empty() ? "--waves-window" : "--waves-scope",
                                 "the rtl level dumps the whole Verilog core for the whole run (Verilator's SystemC "
                                 "tracer); choose the signals in GTKWave (the .gtkw beside the dump groups them)");
      if (estimate_json && !estimate) throw ppconv::InputError("render", "--json", "belongs to --estimate");
      if (estimate) return cmd_estimate(sc, level, estimate_json);
      meta["schema_version"] = ppconv::kReportSchemaVersion;
      meta["overrides"] = sets;
      nlohmann::json waves_meta = nullptr;  // what a rerun of this report redoes
      if (!copt.waves.path.empty()) {
        const bool window = copt.waves.first != 0 || copt.waves.last != UINT64_MAX;
        waves_meta = {{"file", std::filesystem::path(copt.waves.path).filename().string()},
                      {"path", std::filesystem::absolute(copt.waves.path).lexically_normal().string()},
                      {"scope", copt.waves.scopes.empty() ? nlohmann::json(nullptr) : nlohmann::json(copt.waves.scopes)},
                      {"window", window ? nlohmann::json::array({copt.waves.first, copt.waves.last}) : nlohmann::json(nullptr)}};
      }
      meta["run"] = ppconv::run_metadata(args, threads, fault_name, waves_meta);
      meta["run"]["window_slices"] = copt.window_first >= 0 ? nlohmann::json::array({copt.window_first, copt.window_last})
                                                            : nlohmann::json(nullptr);
      return cmd_render(sc, level, out, meta, threads, quiet, copt);
    }
    if (*vectors) {
      if (!vcheck.empty()) {
        if (!vscene.empty() || !vout.empty() || !vsets.empty())
          throw ppconv::InputError(vcheck, "--check", "takes the folder only (no SCENE, --out or --set)");
        const std::string m = ppconv::check_vectors(vcheck);
        if (!m.empty()) {
          std::printf("FAIL: %s: %s\n", vcheck.c_str(), m.c_str());
          return 1;
        }
        std::printf("PASS: %s: the verilated core reproduces every cycle\n", vcheck.c_str());
        return 0;
      }
      if (vscene.empty() || vout.empty()) throw ppconv::InputError("vectors", "SCENE", "needs SCENE and --out DIR (or --check DIR)");
      const ppconv::Prepared p = ppconv::prepare(ppconv::load_scene(vscene, vsets));
      const nlohmann::json j = ppconv::write_vectors(p, vout);
      std::printf("%s: %s, %s cycles, configuration %s\n", vout.c_str(), vscene.c_str(),
                  j["cycles"].dump().c_str(), j["configuration"].get<std::string>().c_str());
      return 0;
    }
    if (*regress) return ppconv::regress::run_regress(regress_opt);
    if (*bench) {
      std::string cmdline;
      for (int i = 0; i < argc; ++i) cmdline += (i ? " " : "") + std::string(argv[i]);
      return ppconv::cmd_bench(bench_args, cmdline);
    }
    if (*report) {
      std::string cmdline = "ppconv";
      for (int i = 1; i < argc; ++i) cmdline += " " + std::string(argv[i]);
      return ppconv::cmd_report(report_args, cmdline);
    }
    if (*fixed_sweep) {
      std::string cmdline = "ppconv";
      for (int i = 1; i < argc; ++i) cmdline += " " + std::string(argv[i]);
      return ppconv::cmd_fixed_sweep(sweep_args, cmdline);
    }
    if (*rtl_configs) {
      std::printf("%s", ppconv::rtl_config_list().c_str());
      return 0;
    }
    if (*scenes) {
      if (show_resolved && show_scene.empty()) throw ppconv::InputError("scenes", "--resolved", "needs --show NAME");
      if (!show_scene.empty()) {
        const std::string name = show_scene.rfind("builtin:", 0) == 0 ? show_scene.substr(8) : show_scene;
        for (const auto& s : ppconv::builtin_scenes())
          if (name == s.name) {
            if (show_resolved)
              std::printf("# builtin:%s, every key\n%s", s.name,
                          ppconv::scene_to_toml(ppconv::load_scene(std::string("builtin:") + s.name)).c_str());
            else
              std::printf("%s", s.toml);
            return 0;
          }
        throw ppconv::InputError(show_scene, "--show", "unknown built-in scene (see `ppconv scenes`)");
      }
      for (const auto& s : ppconv::builtin_scenes()) std::printf("builtin:%-20s %s\n", s.name, ppconv::builtin_description(s).c_str());
      return 0;
    }
    if (*faults) {
      for (const auto& f : ppconv::hw::fault_catalogue())
        std::printf("%-22s %-10s %s\n", f.name, f.tlm ? "cycle,tlm" : "cycle", f.what);
      return 0;
    }
    if (*compare) return cmd_compare(ia, ib, max_rmse, json);
    if (*table) {
      // every option a table does not use is an error (it would be accepted and ignored)
      const std::string tname = "table " + std::to_string(table_n);
      const auto given = [&](const char* o) { return table->count(o) > 0; };
      if ((given("--V") || given("--Np")) && table_n != 3)
        throw ppconv::InputError(tname, given("--V") ? "--V" : "--Np",
                                 "only Table 3 measures one configuration (--V and --Np)");
      if (given("--memory-cycle-ns") && table_n != 4)
        throw ppconv::InputError(tname, "--memory-cycle-ns", "only Table 4 depends on the memory cycle T_m");
      if (given("--level") && table_n != 1 && table_n != 3)
        throw ppconv::InputError(tname, "--level",
                                 "only Tables 1 and 3 have a choice of level (Tables 2 and 4 run at the cycle level)");
      if (!table_fault.empty() && table_n != 3)
        throw ppconv::InputError(tname, "--fault", "only Table 3 measures a faulted design");
      if ((tV > 0) != (tNp > 0) || (given("--V") && tV < 1) || (given("--Np") && tNp < 1))
        throw ppconv::InputError(tname, given("--V") && tV > 0 ? "--Np" : "--V",
                                 "Table 3 measures one configuration with both --V and --Np (positive)");
      if (!(tm >= 0.001) || !std::isfinite(tm) || tm > 1e6 || std::fabs(tm * 1000 - std::round(tm * 1000)) > 1e-6)
        throw ppconv::InputError(tname, "--memory-cycle-ns",
                                 "must be a whole number of picoseconds in 0.001..1000000 ns (SystemC's time "
                                 "resolution is 1 ps)");
      if (tV > 0 && (tNp > tV || tV % tNp != 0 || tV > 1024 || (tNp & (tNp - 1)) != 0))
        throw ppconv::InputError(tname, "--Np", "N_p must be a power of two that divides V (V <= 1024)");
      const ppconv::hw::Fault tf = parse_fault(table_fault, "--fault");
      if (table_level != "cycle" && table_level != "rtl")
        throw ppconv::InputError(table_level, "--level", "the tables run at the cycle or the rtl level");
      nlohmann::json t = table_n == 1   ? ppconv::table1(table_level == "rtl")
                         : table_n == 2 ? ppconv::table2()
                         : table_n == 3 ? ppconv::table3(tV, tNp, tf, table_level == "rtl")
                                        : ppconv::table4(tm);
      // the verdict: the simulated table against the paper's (exit 1 on a mismatch)
      const nlohmann::json verdict = ppconv::table_verdict(table_n, t, tm);
      const std::string result = verdict["result"].get<std::string>();
      if (table_json) {
        std::printf("%s\n", nlohmann::json({{"table", table_n}, {"rows", t}, {"verdict", verdict}}).dump(1).c_str());
      } else {
        std::string text = ppconv::format_table(table_n, t);
        const std::string from = "from the cycle level's registers";
        if (table_level == "rtl" && text.find(from) != std::string::npos)
          text.replace(text.find(from), from.size(), "from the Verilog core's registers (rtl, table_np4_m3_v4)");
        std::printf("%s", text.c_str());
        if (result == "match")
          std::printf("verdict: match: all %s compared against %s\n", verdict["compared"].dump().c_str(),
                      verdict["against"].get<std::string>().c_str());
        else if (result == "not compared")
          std::printf("verdict: not compared: %s\n", verdict["reason"].get<std::string>().c_str());
        else {
          std::printf("verdict: MISMATCH: %s of %s differ from %s\n", verdict["mismatch_count"].dump().c_str(),
                      verdict["compared"].dump().c_str(), verdict["against"].get<std::string>().c_str());
          for (const auto& m : verdict["mismatches"]) std::printf("  %s\n", m.get<std::string>().c_str());
        }
      }
      return result == "mismatch" ? 1 : 0;
    }
  } catch (const ppconv::InputError& e) {
    std::fprintf(stderr, "ppconv: error: %s\n", e.what());
    return 2;
  } catch (const ppconv::Interrupted& e) {
    ppconv::remove_temporaries();
    std::fprintf(stderr, "ppconv: interrupted by %s at %s; no output written\n",
                 e.signal() == SIGINT ? "SIGINT" : "SIGTERM", e.what());
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ppconv: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
