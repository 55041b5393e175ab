// ppconv — command line. Exit status: 0 success, 1 a check failed (compare above --max-rmse),
// 2 bad input (one line naming the file and the field), 3 internal error.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <iostream>

#include "golden/error.h"
#include "frontend/estimate.h"
#include "frontend/image_io.h"
#include "frontend/bench.h"
#include "frontend/render.h"
#include "levels/rtl_select.h"
#include "levels/vectors.h"
#include "levels/tables.h"
#include "modules/register_map.h"
#include "regress/command.h"

namespace {

int cmd_render(const std::string& scene_arg, std::string level, const std::string& out,
               const std::vector<std::string>& sets, int threads, bool quiet, const ppconv::CycleOptions& copt) {
  using namespace ppconv;
  const Scene scene = load_scene(scene_arg, sets);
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
  // Progress goes to stderr only once the input is known good: a bad input stays one line.
  const Prepared p = prepare(scene);
  if (!quiet)
    std::fprintf(stderr, "ppconv: %s: V = %d, N_p = %d, M = %d (%s), base plane %dx%d, rendering...\n", level.c_str(),
                 p.cfg.V, p.cfg.Np, p.cfg.M, to_string(p.cfg.kernel.kind), p.fz.base_w, p.fz.base_h);
  LevelOptions lo;
  lo.compare = true;
  lo.threads = threads;
  lo.cycle = copt;
  const RenderRun r = render_level(p, level, lo);
  write_outputs(p, r, out);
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
      const double rate = r.extra.contains("sim_cycles_per_s") ? r.extra["sim_cycles_per_s"].get<double>()
                          : r.wall_s > 0                            ? *r.cycles / r.wall_s
                                                                    : 0.0;
      std::printf("cycles        %ld (%.2f M cycles/s simulated)\n", *r.cycles, rate / 1e6);
    }
    std::printf("samples       %llu in %.3f s (%.1f M samples/s)\n", (unsigned long long)r.samples, r.wall_s,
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

  auto* render = app.add_subcommand("render", "Render a scene at a model level; writes final.exr, baseplane.exr, "
                                              "final.png and report.json");
  std::string scene, level, out = "out";
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false;
  render->add_option("SCENE", scene, "scene file (TOML) or builtin:NAME (see `ppconv scenes`)")->required();
  render->add_option("--level", level,
                     "model level: golden-float, golden-fixed, raycast, tlm, cycle, rtl (default: the scene's "
                     "render.level, golden-float)");
  render->add_option("--out", out, "output folder (created if missing)")->capture_default_str();
  render->add_option("--set", sets, "override a scene key: section.key=value (repeatable)");
  render->add_option("--threads", threads, "threads for the golden levels (0 = all cores)")->capture_default_str();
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
      if (!fault_name.empty() && level != "cycle" && level != "tlm" && level != "rtl")
        throw ppconv::InputError(fault_name, "--fault",
                                 "faults are injected into the model under test: --level cycle, tlm or rtl");
      if (!waves.empty() && !level.empty() && level != "cycle" && level != "rtl")
        throw ppconv::InputError(waves, "--waves", "waves come from the cycle or rtl level (--level cycle, --level rtl)");
      if ((lockstep || !coverage.empty()) && level != "rtl")
        throw ppconv::InputError(lockstep ? "render" : coverage, lockstep ? "--lockstep" : "--coverage",
                                 "only the rtl level has it (--level rtl)");
      if (level == "rtl" && !waves.empty() && (!copt.waves.scopes.empty() || !waves_window.empty()))
        throw ppconv::InputError(waves, copt.waves.scopes.empty() ? "--waves-window" : "--waves-scope",
                                 "the rtl level dumps the whole Verilog core for the whole run (Verilator's SystemC "
                                 "tracer); choose the signals in GTKWave (the .gtkw beside the dump groups them)");
      if (estimate_json && !estimate) throw ppconv::InputError("render", "--json", "belongs to --estimate");
      if (estimate) return cmd_estimate(ppconv::load_scene(scene, sets), level, estimate_json);
      if (!waves.empty()) level = level.empty() ? "cycle" : level;
      return cmd_render(scene, level, out, sets, threads, quiet, copt);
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
    if (*rtl_configs) {
      std::printf("%s", ppconv::rtl_config_list().c_str());
      return 0;
    }
    if (*scenes) {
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
      if ((tV > 0) != (tNp > 0)) throw ppconv::InputError("--V", "--Np", "Table 3 needs both --V and --Np");
      if (!(tm > 0) || !std::isfinite(tm) || tm > 1e6)
        throw ppconv::InputError("--memory-cycle-ns", "--memory-cycle-ns", "must be a positive number of ns");
      if (tV > 0 && (tNp > tV || tV % tNp != 0 || tV > 1024 || (tNp & (tNp - 1)) != 0))
        throw ppconv::InputError("--V", "--Np", "N_p must be a power of two that divides V (V <= 1024)");
      const ppconv::hw::Fault tf = parse_fault(table_fault, "--fault");
      if (tf != ppconv::hw::FAULT_NONE && table_n != 3) throw ppconv::InputError(table_fault, "--fault", "only Table 3 measures a faulted design");
      if (table_level != "cycle" && table_level != "rtl")
        throw ppconv::InputError(table_level, "--level", "the tables run at the cycle or the rtl level");
      if (table_level == "rtl" && table_n != 1 && table_n != 3)
        throw ppconv::InputError(table_level, "--level",
                                 "Tables 1 and 3 are measured on the Verilog core (Table 2 and Table 4 at the cycle level)");
      nlohmann::json t = table_n == 1   ? ppconv::table1(table_level == "rtl")
                         : table_n == 2 ? ppconv::table2()
                         : table_n == 3 ? ppconv::table3(tV, tNp, tf, table_level == "rtl")
                                        : ppconv::table4(tm);
      if (table_json) std::printf("%s\n", t.dump(1).c_str());
      else {
        std::string text = ppconv::format_table(table_n, t);
        const std::string from = "from the cycle level's registers";
        if (table_level == "rtl" && text.find(from) != std::string::npos)
          text.replace(text.find(from), from.size(), "from the Verilog core's registers (rtl, table_np4_m3_v4)");
        std::printf("%s", text.c_str());
      }
      return 0;
    }
  } catch (const ppconv::InputError& e) {
    std::fprintf(stderr, "ppconv: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ppconv: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
