#include "frontend/bench.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "frontend/child_process.h"
#include "frontend/render.h"
#include "golden/error.h"
#include "levels/rtl_select.h"
#include "support/atomic_file.h"

extern char** environ;

namespace ppconv {

using nlohmann::json;
namespace fs = std::filesystem;

const std::vector<BenchScene>& bench_scenes() {
  // 64^3, 128^3 and 256^3; parallel and perspective; lagrange2, lagrange3 and the aa- kernels;
  // N_p 4 and 8. builtin:demo is the 128^3 engine block (perspective, lagrange3, N_p 4), which
  // the default Verilog configuration (np4_m3_v256) serves; builtin:sphere256 the radial-ramp
  // sphere (parallel, lagrange2).
  static const std::vector<BenchScene> s = {
      {"sphere64-par-lagrange2-np4", "builtin:sphere256", {"volume.size=64", "hardware.pipelines=4"}, true},
      {"engine64-persp-aabox-np8", "builtin:demo", {"volume.size=64", "kernel.name=aa-box", "hardware.pipelines=8"}, true},
      {"engine128-persp-lagrange3-np4", "builtin:demo", {}, true},
      {"sphere128-par-lagrange3-np8", "builtin:sphere256", {"volume.size=128", "kernel.name=lagrange3", "hardware.pipelines=8"},
       true},
      {"sphere256-par-lagrange2-np8", "builtin:sphere256", {"hardware.pipelines=8"}, true},
      // the benchmark: the sphere with a linear 0-to-1 opacity ramp (rays become opaque)
      {"ramp128-par-lagrange2-np4", "builtin:sphere256",
       {"volume.size=128", "transfer.opacity=[[0, 0.0], [255, 1.0]]", "hardware.pipelines=4"}, true},
      {"ramp256-par-lagrange2-np4", "builtin:sphere256", {"transfer.opacity=[[0, 0.0], [255, 1.0]]", "hardware.pipelines=4"},
       false},
      {"engine256-persp-lagrange3-np4", "builtin:demo", {"volume.size=256"}, false},
      {"engine256-persp-aatent-np4", "builtin:demo", {"volume.size=256", "kernel.name=aa-tent"}, false},
  };
  return s;
}

const std::vector<BenchLevel>& bench_levels() {
  static const std::vector<BenchLevel> l = {
      {"golden-float", "golden-float", {},
       "timing and the hardware's arithmetic: float samples, no cycles (the exact reference, with empty-space skipping)"},
      {"golden-float-noskip", "golden-float", {"render.empty_space_skipping=false"},
       "the empty-space skipping (exact either way: the same bits; this row shows what the skipping gains)"},
      {"golden-float-et95", "golden-float", {"render.early_termination=0.95"},
       "exactness: each ray stops once its opacity reaches 0.95 (error against the exact image at most 0.05)"},
      {"golden-fixed", "golden-fixed", {}, "timing: the hardware's values bit for bit, no cycles"},
      {"tlm", "tlm", {}, "cycle-exact timing and signals: each row's words in one burst, cycles annotated (an estimate), no waves"},
      {"cycle", "cycle", {}, "the Verilog: SystemC blocks and signals, cycle-exact, cross-checked against golden-fixed"},
      {"rtl", "rtl", {}, "nothing: the Verilog core itself, verilated, cycle-exact, cross-checked (the slowest)"},
  };
  return l;
}

namespace {

struct ChildRun {
  int status = 0;       // exit status (0 ok, 1 a check failed, 2 bad input, 3 internal)
  json report;          // report.json (when written)
  std::string stderr_text;
  uint64_t maxrss = 0;  // the child's own peak RSS (wait4)
};

// One `ppconv render` in a child process of its own, its outputs in a temporary folder.
ChildRun run_render(const std::string& exe, const BenchScene& sc, const BenchLevel& lv, int threads) {
  char tmpl[] = "/tmp/ppconv-bench-XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
  const fs::path dir = tmpl;
  std::vector<std::string> args = {exe, "render", sc.base, "--level", lv.level, "--out", dir.string(), "--quiet",
                                   "--threads", std::to_string(threads)};
  for (const auto& s : sc.sets) args.insert(args.end(), {"--set", s});
  for (const auto& s : lv.sets) args.insert(args.end(), {"--set", s});
  const ChildExit e = run_child(args, dir, false);
  ChildRun r;
  r.status = e.code;
  r.maxrss = e.maxrss;
  r.stderr_text = e.stderr_text;
  const fs::path rep = dir / "report.json";
  if (fs::exists(rep)) r.report = json::parse(read_text(rep));
  std::error_code ec;
  fs::remove_all(dir, ec);
  return r;
}

json num_or_null(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key] : json(nullptr);
}

// The row of one run, the columns.
json make_row(const BenchScene& sc, const BenchLevel& lv, const ChildRun& c) {
  const json& r = c.report;
  json row;
  row["scene"] = sc.name;
  row["level"] = lv.name;
  row["wall_s"] = num_or_null(r, "wall_s");
  row["simulation_s"] = num_or_null(r, "simulation_s");
  row["cycles"] = num_or_null(r, "cycles");
  row["sim_cycles_per_s"] = num_or_null(r, "sim_cycles_per_s");
  row["wall_cycles_per_s"] = num_or_null(r, "wall_cycles_per_s");
  row["samples_per_s"] = num_or_null(r, "samples_per_s");
  row["peak_rss_bytes"] = num_or_null(r, "peak_rss_bytes");
  const json e = r.contains("error_vs_golden_float") ? r["error_vs_golden_float"] : json(nullptr);
  row["max_abs"] = e.is_object() ? e["max_abs"] : json(nullptr);
  row["rmse"] = e.is_object() ? e["rmse"] : json(nullptr);
  row["psnr_db"] = e.is_object() ? e["psnr_db"] : json(nullptr);  // null: identical images
  row["cycle_error"] = nullptr;
  row["gives_up"] = lv.gives_up;
  if (r.contains("failure")) row["failure"] = r["failure"];
  if (r.contains("samples")) row["samples"] = r["samples"];
  return row;
}

std::string fmt(const json& v, const char* spec) {
  if (!v.is_number()) return "-";
  char b[64];
  std::snprintf(b, sizeof b, spec, v.get<double>());
  return b;
}

// 1.23 M, 456 k: rates.
std::string fmt_rate(const json& v) {
  if (!v.is_number()) return "-";
  const double x = v.get<double>();
  char b[64];
  if (x >= 1e9) std::snprintf(b, sizeof b, "%.3g G", x / 1e9);
  else if (x >= 1e6) std::snprintf(b, sizeof b, "%.3g M", x / 1e6);
  else if (x >= 1e3) std::snprintf(b, sizeof b, "%.3g k", x / 1e3);
  else std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

std::string fmt_psnr(const json& row) {
  if (row["psnr_db"].is_number()) return fmt(row["psnr_db"], "%.2f");
  return row["rmse"].is_number() ? "inf" : "-";
}

std::string fmt_cycle_error(const json& v) {
  if (!v.is_number()) return "-";
  return std::to_string(v.get<long long>());
}

void check_writable(const std::string& path, const char* opt) {
  const fs::path p = fs::absolute(path);
  const fs::path parent = p.parent_path();
  if (!fs::is_directory(parent)) throw InputError(path, opt, "its folder " + parent.string() + " does not exist");
  if (access(parent.c_str(), W_OK) != 0) throw InputError(path, opt, "its folder " + parent.string() + " is not writable");
  if (fs::is_directory(p)) throw InputError(path, opt, "is a folder");
}

// The plot: samples per second (wall) against the RMSE against golden-float, log-log, one point
// per scene and level (the exact rows on the "exact" line at the bottom).
void write_plot(const json& res, const std::string& png) {
  // the exact rows on an "exact" line a decade below the smallest non-zero error
  double min_rmse = 0;
  for (const auto& row : res["rows"])
    if (row["rmse"].is_number() && row["rmse"].get<double>() > 0)
      min_rmse = min_rmse > 0 ? std::min(min_rmse, row["rmse"].get<double>()) : row["rmse"].get<double>();
  const double floor_rmse = min_rmse > 0 ? std::pow(10.0, std::floor(std::log10(min_rmse)) - 1) : 1e-9;
  char tmpl[] = "/tmp/ppconv-plot-XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
  const fs::path dir = tmpl;
  std::vector<std::string> levels;
  for (const auto& row : res["rows"]) {
    const std::string l = row["level"];
    if (std::find(levels.begin(), levels.end(), l) == levels.end()) levels.push_back(l);
  }
  // points labelled by the scene's number
  std::map<std::string, int> scene_no;
  for (const auto& s : res["scenes"]) scene_no[s["name"].get<std::string>()] = int(scene_no.size()) + 1;
  std::ostringstream data;
  for (size_t i = 0; i < levels.size(); ++i) {
    data << "# " << levels[i] << "\n";
    for (const auto& row : res["rows"]) {
      if (row["level"] != levels[i] || !row["samples_per_s"].is_number() || !row["rmse"].is_number()) continue;
      const double rmse = std::max(floor_rmse, row["rmse"].get<double>());
      data << row["samples_per_s"].get<double>() << " " << rmse << " \"" << scene_no[row["scene"].get<std::string>()]
           << "\"\n";
    }
    data << "\n\n";
  }
  std::ofstream(dir / "data.txt") << data.str();
  const std::string tmp_png = temp_name(png);
  std::ostringstream gp;
  const int nscenes = int(scene_no.size());
  gp << "set terminal pngcairo size 1200," << 700 + 16 * nscenes << " font ',10'\n"
     << "set output '" << tmp_png << "'\n"
     << "set title 'ppconv bench: speed against error (" << res["set"].get<std::string>() << " set, "
     << res["date"].get<std::string>() << "; points labelled by scene)'\n"
     << "set logscale xy\nset format y '10^{%L}'\nset format x '10^{%L}'\n"
     << "set xlabel 'samples per second (wall: the whole level)'\n"
     << "set ylabel 'RMSE of the final image against golden-float'\n"
     << "set ytics add ('exact' " << floor_rmse << ")\n"
     << "set yrange [" << floor_rmse / 2 << ":*]\n"
     << "set bmargin " << 4 + nscenes << "\n"
     << "set grid\nset key outside right top\n";
  for (const auto& s : res["scenes"])
    gp << "set label '" << scene_no[s["name"].get<std::string>()] << ": " << s["name"].get<std::string>() << " ("
       << s["summary"].get<std::string>() << ")' at screen 0.02, screen "
       << (0.02 + 0.9 * (16.0 * (nscenes - scene_no[s["name"].get<std::string>()])) / (700 + 16 * nscenes))
       << " font ',9'\n";
  gp << "levels = \"";
  for (size_t i = 0; i < levels.size(); ++i) gp << (i ? " " : "") << levels[i];
  gp << "\"\n"
     << "plot for [i=1:words(levels)] '" << (dir / "data.txt").string()
     << "' index (i-1) using 1:2 with points pointsize 1.8 pointtype (i+3) title word(levels, i), \\\n"
     << "     for [i=1:words(levels)] '' index (i-1) using 1:2:3 with labels offset 0.9,0.7 font ',8' notitle\n";
  std::ofstream(dir / "plot.gp") << gp.str();
  run_gnuplot(dir, tmp_png, png);
}

}  // namespace

std::string bench_markdown(const json& res) {
  std::ostringstream md;
  md << "| scene | level | wall_s | simulation_s | cycles | sim_cycles_per_s | wall_cycles_per_s | samples_per_s | "
        "peak_rss_bytes | max_abs | rmse | psnr_db | cycle_error | gives up |\n"
     << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
  for (const auto& row : res["rows"]) {
    md << "| " << row["scene"].get<std::string>() << " | " << row["level"].get<std::string>() << " | "
       << fmt(row["wall_s"], "%.3f") << " | " << fmt(row["simulation_s"], "%.3f") << " | "
       << (row["cycles"].is_number() ? std::to_string(row["cycles"].get<long long>()) : "-") << " | "
       << fmt_rate(row["sim_cycles_per_s"]) << " | " << fmt_rate(row["wall_cycles_per_s"]) << " | "
       << fmt_rate(row["samples_per_s"]) << " | " << fmt(row["peak_rss_bytes"].is_number() ? json(row["peak_rss_bytes"].get<double>() / 1e6) : json(nullptr), "%.1f MB")
       << " | " << fmt(row["max_abs"], "%.3g") << " | " << fmt(row["rmse"], "%.3g") << " | " << fmt_psnr(row) << " | "
       << fmt_cycle_error(row["cycle_error"]) << " | "
       << (row.contains("failure") ? "FAILED: " + row["failure"].get<std::string>() : row["gives_up"].get<std::string>())
       << " |\n";
  }
  bool any = false;
  for (const auto& s : res["scenes"])
    if (s.contains("rtl") && s["rtl"].is_string()) {
      if (!any) md << "\nNo rtl row (no verilated configuration serves the scene):\n\n";
      any = true;
      md << "- " << s["name"].get<std::string>() << ": " << s["rtl"].get<std::string>() << "\n";
    }
  md << "\nScenes:\n\n";
  for (const auto& s : res["scenes"]) {
    md << "- " << s["name"].get<std::string>() << ": `" << s["base"].get<std::string>();
    for (const auto& x : s["sets"]) md << " --set " << x.get<std::string>();
    md << "` (" << s["summary"].get<std::string>() << ")\n";
  }
  return md.str();
}

CLI::App* add_bench_subcommand(CLI::App& app, BenchArgs& a) {
  auto* b = app.add_subcommand("bench", "The speed-for-accuracy trade: a set of scenes through every level, one row per "
                                        "scene and level (each run a child process)");
  b->add_flag("--quick", a.quick, "the quick set (64^3 and 128^3 scenes; under two minutes)");
  b->add_option("--json", a.json, "write the rows as JSON to FILE");
  b->add_option("--markdown", a.markdown, "write the table as Markdown to FILE");
  b->add_option("--plot", a.plot, "write speed against error as a PNG to FILE.png (gnuplot)");
  b->add_option("--threads", a.threads, "threads of the golden levels")->capture_default_str();
  b->add_option("--scene", a.scenes, "only this scene of the set (repeatable; --list names them)");
  b->add_option("--only-level", a.levels, "only this level (repeatable)");
  b->add_flag("--list", a.list, "list the set's scenes and levels, and exit");
  return b;
}

int cmd_bench(const BenchArgs& a, const std::string& cmdline) {
  // Bad input first, before any run.
  for (const auto& n : a.scenes) {
    bool ok = false;
    for (const auto& s : bench_scenes()) ok |= s.name == n;
    if (!ok) throw InputError(n, "--scene", "not a scene of the bench set (ppconv bench --list)");
  }
  for (const auto& n : a.levels) {
    bool ok = false;
    for (const auto& l : bench_levels()) ok |= l.name == n;
    if (!ok) throw InputError(n, "--only-level", "not a level of the bench (ppconv bench --list)");
  }
  if (a.threads < 1 || a.threads > 256) throw InputError("--threads", "--threads", "must be 1..256");
  if (!a.json.empty()) check_writable(a.json, "--json");
  if (!a.markdown.empty()) check_writable(a.markdown, "--markdown");
  if (!a.plot.empty()) {
    check_writable(a.plot, "--plot");
    if (fs::path(a.plot).extension() != ".png") throw InputError(a.plot, "--plot", "the plot is a .png file");
    if (!have_gnuplot()) throw InputError(a.plot, "--plot", "gnuplot is not installed (apt-get install gnuplot-nox)");
  }
  if (a.list) {
    for (const auto& s : bench_scenes()) {
      std::printf("%-32s %-6s %s", s.name.c_str(), s.quick ? "quick" : "full", s.base.c_str());
      for (const auto& x : s.sets) std::printf(" --set %s", x.c_str());
      std::printf("\n");
    }
    for (const auto& l : bench_levels()) std::printf("level %-22s gives up: %s\n", l.name.c_str(), l.gives_up.c_str());
    return 0;
  }
  const std::string exe = self_exe();
  std::vector<const BenchScene*> scenes;
  for (const auto& s : bench_scenes()) {
    if (a.quick && !s.quick) continue;
    if (!a.scenes.empty() && std::find(a.scenes.begin(), a.scenes.end(), s.name) == a.scenes.end()) continue;
    scenes.push_back(&s);
  }
  std::vector<const BenchLevel*> levels;
  for (const auto& l : bench_levels())
    if (a.levels.empty() || std::find(a.levels.begin(), a.levels.end(), l.name) != a.levels.end()) levels.push_back(&l);

  json res;
  res["command"] = cmdline;
  res["set"] = a.quick ? "quick" : "full";
  res["date"] = utc_now();
  res["hardware_threads"] = std::thread::hardware_concurrency();
  res["golden_threads"] = a.threads;
  res["load_average_before"] = load_average();
  res["scenes"] = json::array();
  res["rows"] = json::array();
  std::printf("ppconv bench: %s\n%s set, %zu scenes; golden levels on %d thread(s); each run a child process "
              "(ppconv render); wall: the whole level, sim: sc_start alone\n\n",
              cmdline.c_str(), a.quick ? "quick" : "full", scenes.size(), a.threads);
  std::printf("%-31s %-13s %8s %8s %10s %9s %9s %9s %8s %9s %9s %7s %5s\n", "scene", "level", "wall_s", "sim_s",
              "cycles", "simcyc/s", "wallcyc/s", "smp/s", "rss MB", "max_abs", "rmse", "psnr", "cyc_e");
  std::fflush(stdout);
  bool failed = false;
  const auto t_start = std::chrono::steady_clock::now();
  for (const BenchScene* sc : scenes) {
    const Prepared p = prepare(load_scene(sc->base, sc->sets));
    json sj = {{"name", sc->name}, {"base", sc->base}, {"sets", sc->sets}};
    char summary[256];
    std::snprintf(summary, sizeof summary, "%dx%dx%d, %s, %s, M = %d, N_p = %d, base plane %dx%d%s", p.volume.dims[0],
                  p.volume.dims[1], p.volume.dims[2], p.fz.perspective ? "perspective" : "parallel",
                  to_string(p.cfg.kernel.kind), p.cfg.M, p.cfg.Np, p.fz.base_w, p.fz.base_h,
                  p.multi_part() ? (" (first of " + std::to_string(p.parts.size()) + " parts)").c_str() : "");
    sj["summary"] = summary;
    bool rtl_ok = false;
    try {
      // (a view in parts: the configuration serves the largest part's base plane)
      int base_side = 1;
      for (const Factorization& f : p.parts) base_side = std::max({base_side, f.base_w, f.base_h});
      if (p.parts.empty()) base_side = std::max(p.fz.base_w, p.fz.base_h);
      const RtlChoice ch = select_rtl_config({&p}, base_side, false);
      sj["rtl"] = {{"configuration", ch.config->name}};
      rtl_ok = true;
    } catch (const InputError& e) {
      std::string why = e.what();
      for (const char* cut : {"\n", "; this build has"}) {
        const auto at = why.find(cut);
        if (at != std::string::npos) why.resize(at);
      }
      sj["rtl"] = why;
    }
    long long cycle_cycles = -1;
    json* tlm_row = nullptr;
    size_t first_row = res["rows"].size();
    for (const BenchLevel* lv : levels) {
      if (lv->level == "rtl" && !rtl_ok) continue;
      const ChildRun c = run_render(exe, *sc, *lv, a.threads);
      if (c.status != 0 && c.status != 1)
        throw std::runtime_error(sc->name + " at " + lv->name + ": ppconv render exited " + std::to_string(c.status) + ": " +
                                 c.stderr_text);
      json row = make_row(*sc, *lv, c);
      if (c.status == 1) {
        failed = true;
        if (!row.contains("failure")) row["failure"] = "the check failed";
      }
      res["rows"].push_back(row);
      const json& rr = res["rows"].back();
      std::printf("%-31s %-13s %8s %8s %10s %9s %9s %9s %8s %9s %9s %7s %5s%s\n", sc->name.c_str(), lv->name.c_str(),
                  fmt(rr["wall_s"], "%.3f").c_str(), fmt(rr["simulation_s"], "%.3f").c_str(),
                  rr["cycles"].is_number() ? std::to_string(rr["cycles"].get<long long>()).c_str() : "-",
                  fmt_rate(rr["sim_cycles_per_s"]).c_str(), fmt_rate(rr["wall_cycles_per_s"]).c_str(),
                  fmt_rate(rr["samples_per_s"]).c_str(),
                  rr["peak_rss_bytes"].is_number() ? fmt(json(rr["peak_rss_bytes"].get<double>() / 1e6), "%.1f").c_str() : "-",
                  fmt(rr["max_abs"], "%.3g").c_str(), fmt(rr["rmse"], "%.3g").c_str(), fmt_psnr(rr).c_str(), "",
                  rr.contains("failure") ? "  FAILED" : "");
      std::fflush(stdout);
      if (lv->name == "cycle" && rr["cycles"].is_number() && !rr.contains("failure")) cycle_cycles = rr["cycles"];
    }
    // tlm's cycle estimate against the cycle level's measured count
    for (size_t i = first_row; i < res["rows"].size(); ++i)
      if (res["rows"][i]["level"] == "tlm") tlm_row = &res["rows"][i];
    if (tlm_row && cycle_cycles >= 0 && (*tlm_row)["cycles"].is_number()) {
      (*tlm_row)["cycle_error"] = (*tlm_row)["cycles"].get<long long>() - cycle_cycles;
      std::printf("%-31s tlm cycle estimate - cycle level's count: %lld\n", sc->name.c_str(),
                  (*tlm_row)["cycle_error"].get<long long>());
    }
    if (!rtl_ok) std::printf("%-31s no rtl row: %s\n", sc->name.c_str(), sj["rtl"].get<std::string>().c_str());
    res["scenes"].push_back(sj);
  }
  res["total_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  res["load_average_after"] = load_average();
  std::printf("\ntotal %.1f s (load average before %s, after %s)\n", res["total_s"].get<double>(),
              res["load_average_before"].get<std::string>().c_str(), res["load_average_after"].get<std::string>().c_str());
  std::printf("\ngives up (each level, for its speed):\n");
  for (const BenchLevel* lv : levels) std::printf("  %-14s %s\n", lv->name.c_str(), lv->gives_up.c_str());
  if (!a.json.empty()) write_text_atomic(a.json, res.dump(1) + "\n");
  if (!a.markdown.empty()) {
    std::ostringstream md;
    md << "`" << cmdline << "` (" << res["date"].get<std::string>() << ", " << res["hardware_threads"].get<int>()
       << " hardware threads, load average " << res["load_average_before"].get<std::string>() << " before, total "
       << fmt(res["total_s"], "%.1f") << " s)\n\n"
       << bench_markdown(res);
    write_text_atomic(a.markdown, md.str());
  }
  if (!a.plot.empty()) write_plot(res, a.plot);
  return failed ? 1 : 0;
}

}  // namespace ppconv
