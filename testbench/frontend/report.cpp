#include "frontend/report.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <thread>

#include "frontend/child_process.h"
#include "frontend/data_dir.h"
#include "frontend/image_io.h"
#include "frontend/render.h"
#include "frontend/table_verdict.h"
#include "frontend/version.h"
#include "golden/error.h"
#include "levels/tables.h"
#include "support/atomic_file.h"
#include "support/interrupt.h"

extern char** environ;

namespace ppconv {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Today's memory cycle times for Table 4 (the paper's T_m = 8 ns is a 125 MHz SDRAM clock): one
// voxel word per bank per T_m, as the paper's banks deliver one a clock.
struct MemoryTime {
  double ns;
  const char* what;
};
const MemoryTime kTodayMemory[] = {
    {1.0, "on-chip SRAM (or FPGA block RAM) at 1 GHz"},
    {0.625, "DDR4-3200 at its 1.6 GHz clock, a word per clock"},
    {0.25, "a word per transfer at 4000 MT/s (DDR4-4000, DDR5-4000)"},
};

// The PSNR margin by which the 3x3x3 box must beat nearest against the supersampled ray cast
// (testbench/tests/test_shearwarp.cpp Figure11.*: the paper's "antialiasing effect").
constexpr double kBoxMarginDb = 3.0;

std::string fmt(const char* spec, double v) {
  char b[64];
  std::snprintf(b, sizeof b, spec, v);
  return b;
}

std::string db(const json& v) { return v.is_number() ? fmt("%.2f dB", v.get<double>()) : "inf (identical)"; }

json psnr_json(const ImageError& e) {
  return {{"max_abs", e.max_abs}, {"rmse", e.rmse},
          {"psnr_db", std::isfinite(e.psnr_db) ? json(e.psnr_db) : json(nullptr)}};
}

// Progress on stderr: a line a step once the run is past two seconds.
struct Steps {
  bool quiet;
  Clock::time_point t0 = Clock::now();
  void say(const std::string& what) const {
    if (!quiet && since(t0) >= 2.0) std::fprintf(stderr, "ppconv report: %.0f s: %s\n", since(t0), what.c_str());
  }
};

// One image: `ppconv render` in a child process, its outputs in DIR/fig11/NAME.
struct Fig11Render {
  std::string name;   // the folder under fig11/
  std::string scene;  // builtin:NAME
  std::string level;  // "" = the scene's own
  std::vector<std::string> sets;
  std::string what;  // one line for the report
};

struct Rendered {
  Fig11Render spec;
  json report;     // its report.json
  double wall_s = 0;  // the child's whole run
  std::string command;  // to rerun it (relative to DIR)
};

Rendered run_render(const std::string& exe, const fs::path& dir, const Fig11Render& s) {
  const fs::path out = dir / "fig11" / s.name;
  std::vector<std::string> args = {exe, "render", s.scene};
  if (!s.level.empty()) args.insert(args.end(), {"--level", s.level});
  for (const auto& x : s.sets) args.insert(args.end(), {"--set", x});
  args.insert(args.end(), {"--out", out.string(), "--quiet"});
  Rendered r;
  r.spec = s;
  r.command = "ppconv render " + s.scene + (s.level.empty() ? "" : " --level " + s.level);
  for (const auto& x : s.sets) r.command += " --set '" + x + "'";
  r.command += " --out fig11/" + s.name;
  char tmpl[] = "/tmp/ppconv-report-XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
  const fs::path tmp = tmpl;
  const auto t0 = Clock::now();
  const ChildExit e = run_child(args, tmp, true);
  r.wall_s = since(t0);
  std::error_code ec;
  fs::remove_all(tmp, ec);
  // the child (ours) stopped too; no output of the report is written
  if (e.interrupted) throw Interrupted(interrupt_signal(), "fig11/" + s.name + " (its ppconv render ended too)");
  const std::string& err = e.stderr_text;
  const int code = e.code;
  if (code != 0 && code != 1)
    throw std::runtime_error(r.command + " exited " + std::to_string(code) + ": " + err);
  if (!fs::exists(out / "report.json")) throw std::runtime_error(r.command + " wrote no report.json: " + err);
  r.report = json::parse(read_text(out / "report.json"));
  return r;
}

ImageError compare_exr(const fs::path& dir, const std::string& a, const std::string& b) {
  const Image A = read_exr((dir / "fig11" / a / "final.exr").string()), B = read_exr((dir / "fig11" / b / "final.exr").string());
  if (A.width != B.width || A.height != B.height) throw std::runtime_error("fig11/" + a + " and fig11/" + b + " differ in size");
  return compare_images(A, B);
}

// The values of one render that a rerun reproduces exactly.
json render_values(const Rendered& r) {
  const json& j = r.report;
  json v = {{"scene", r.spec.scene}, {"level", j.value("level", "")}, {"command", r.command}};
  for (const char* k : {"cycles", "samples", "error_vs_golden_float"})
    if (j.contains(k)) v[k] = j[k];
  if (j.contains("cross_check")) v["cross_check"] = j["cross_check"]["result"];
  if (j.contains("config")) {
    const json& c = j["config"];
    for (const char* k : {"M", "Np", "kernel", "projection"})
      if (c.contains(k)) v[k] = c[k];
  }
  if (j.contains("outputs") && j["outputs"].contains("final.png")) v["final_png_crc32"] = j["outputs"]["final.png"]["crc32"];
  if (j.contains("outputs") && j["outputs"].contains("final.exr")) v["final_exr_crc32"] = j["outputs"]["final.exr"]["crc32"];
  return v;
}

// gnuplot script -> png (through a temporary name); the data files in a temporary folder
void gnuplot(const std::string& script_body, const std::vector<std::pair<std::string, std::string>>& data,
             const std::string& png) {
  char tmpl[] = "/tmp/ppconv-report-plot-XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
  const fs::path dir = tmpl;
  std::string body = script_body;
  for (const auto& [name, text] : data) {
    std::ofstream(dir / name) << text;
    const std::string key = "@" + name + "@";
    for (size_t at; (at = body.find(key)) != std::string::npos;) body.replace(at, key.size(), (dir / name).string());
  }
  const std::string tmp_png = temp_name(png);
  std::ofstream(dir / "plot.gp") << "set output '" << tmp_png << "'\n" << body;
  run_gnuplot(dir, tmp_png, png);
}

// The verdict's "against", relative to the data folder (the same text from any checkout)
json relative_verdict(json v) {
  if (!v.contains("against")) return v;
  std::string a = v["against"];
  const std::string dd = find_data_dir("vectors");
  if (!dd.empty()) {
    const std::string parent = fs::path(dd).parent_path().string() + "/";
    if (a.rfind(parent, 0) == 0) a = a.substr(parent.size());
  }
  v["against"] = a;
  return v;
}

std::string verdict_line(const json& v) {
  const std::string r = v["result"];
  if (r == "match")
    return "**PASS** (match): all " + v["compared"].dump() + " compared against " + v["against"].get<std::string>();
  if (r == "not compared") return "not compared: " + v["reason"].get<std::string>();
  std::string s = "**FAIL** (mismatch): " + v["mismatch_count"].dump() + " of " + v["compared"].dump() + " differ from " +
                  v["against"].get<std::string>();
  for (const auto& m : v["mismatches"]) s += "\n  - " + m.get<std::string>();
  return s;
}

}  // namespace

CLI::App* add_report_subcommand(CLI::App& app, ReportArgs& a) {
  auto* r = app.add_subcommand("report", "The paper's results as one Markdown report (DIR/report.md, with its images "
                                         "and plots): Tables 1-4 with their verdicts, Fig. 11 (a)-(f) as images and numbers");
  r->add_option("--out", a.out, "the report's folder (created if missing; results/report in the repository)")->required();
  r->add_flag("--quick", a.quick,
              "reduced: the Fig. 11 scenes at 64^3 into 128^2, Table 3 at V = 16, N_p = 4, Table 4 by the read-period "
              "model only (no whole frames)");
  r->add_flag("--quiet", a.quiet, "no progress on stderr");
  return r;
}

int cmd_report(const ReportArgs& a, const std::string& cmdline) {
  // bad input before any work
  check_output_folder(a.out);
  {
    std::error_code ec;
    for (const char* n : {"report.md", "report.json", "fig11", "plots"}) {
      const fs::path f = fs::path(a.out) / n;
      const bool want_dir = std::string(n) == "fig11" || std::string(n) == "plots";
      if (fs::exists(fs::symlink_status(f, ec)) && (want_dir ? !fs::is_directory(f, ec) : !fs::is_regular_file(f, ec)))
        throw InputError(a.out, "--out", std::string("its ") + n + (want_dir ? " is not a folder" : " is not a regular file") +
                                             ": it would not be replaced");
    }
  }
  if (!have_gnuplot()) throw InputError(a.out, "--out", "the report's plots need gnuplot (apt-get install gnuplot-nox)");
  if (find_data_dir("vectors").empty())
    throw InputError("vectors", "vectors/", "the tables' verdicts need the vectors/ folder (beside the install prefix or in the source tree)");
  const fs::path dir = a.out;
  fs::create_directories(dir / "fig11");
  fs::create_directories(dir / "plots");
  remove_stale_temporaries(dir.string());
  remove_stale_temporaries((dir / "plots").string());
  const std::string exe = self_exe();
  const auto t_start = Clock::now();
  Steps steps{a.quiet};
  json values, timings;
  timings["load_average_before"] = load_average();
  bool all_pass = true;

  // ---- Tables 1-4 ----
  json tables = json::array();
  auto table_entry = [&](int n, const std::string& title, const std::string& command, const std::function<json()>& run,
                         double tm) {
    steps.say(title);
    set_phase("the report's " + title);
    const auto t0 = Clock::now();
    const json rows = run();
    const double s = since(t0);
    const json v = relative_verdict(table_verdict(n, rows, tm));
    if (v["result"] == "mismatch") all_pass = false;
    tables.push_back({{"table", n}, {"title", title}, {"command", command}, {"memory_cycle_ns", tm},
                      {"text", format_table(n, rows)}, {"rows", rows}, {"verdict", v}});
    timings["tables"][title] = s;
  };
  table_entry(1, "Table 1", "ppconv table 1", [] { return table1(false); }, 8.0);
  table_entry(2, "Table 2", "ppconv table 2", [] { return table2(); }, 8.0);
  if (a.quick) table_entry(3, "Table 3", "ppconv table 3 --V 16 --Np 4", [] { return table3(16, 4); }, 8.0);
  else table_entry(3, "Table 3", "ppconv table 3", [] { return table3(); }, 8.0);
  table_entry(4, "Table 4, T_m = 8 ns", a.quick ? "ppconv report --quick (the read-period model only)" : "ppconv table 4",
              [q = a.quick] { return table4(8.0, !q); }, 8.0);
  for (const auto& m : kTodayMemory)
    table_entry(4, "Table 4, T_m = " + fmt("%g", m.ns) + " ns", "ppconv report (the read-period model at T_m = " + fmt("%g", m.ns) + " ns)",
                [ns = m.ns] { return table4(ns, false); }, m.ns);
  values["tables"] = json::array();
  for (const auto& t : tables)
    values["tables"].push_back({{"table", t["table"]}, {"title", t["title"]}, {"rows", t["rows"]}, {"verdict", t["verdict"]}});

  // ---- Fig. 11 ----
  // --quick: the checkerboard's scenes keep their 128^3 (at 64^3 a 128^2 image of it is another
  // scene, whose aliasing the paper does not show), into 128^2; the others at 64^3 into 128^2
  // The aliasing renders stream the paper's slots (as Fig. 11 was rendered): the checkerboard fills
  // its volume, and the border slots add the box kernel's opaque band around its faces, which the
  // ray cast's silhouette does not have (test_shearwarp.cpp, Figure11.*)
  std::vector<std::string> reduce, reduce_bc = {"hardware.border_slots=false"};
  if (a.quick) reduce = {"volume.size=64", "view.image=[128,128]"}, reduce_bc.push_back("view.image=[128,128]");
  auto with = [&](std::vector<std::string> s) {
    s.insert(s.begin(), reduce.begin(), reduce.end());
    return s;
  };
  auto with_bc = [&](std::vector<std::string> s) {
    s.insert(s.begin(), reduce_bc.begin(), reduce_bc.end());
    return s;
  };
  const std::vector<std::string> ss4 = {"render.raycast_supersample=4", "render.raycast_mipmap=true"};
  std::vector<Fig11Render> specs = {
      {"a", "builtin:fig11a", "cycle", with({}), "(a) opaque 64^3 cube, perspective, lagrange2: the cycle level"},
      {"b", "builtin:fig11b", "cycle", with_bc({}), "(b) opaque 128^3 checkerboard (64 cycles), perspective, nearest: the cycle level"},
      {"c", "builtin:fig11c", "cycle", with_bc({}), "(c) as (b), the 3x3x3 box: the cycle level"},
      {"d", "builtin:fig11d", "cycle", with({}), "(d) 256^3 engine block, perspective, lagrange3: the cycle level"},
      {"e", "builtin:fig11e", "cycle", with({}), "(e) as (d), parallel: the cycle level"},
      {"f", "builtin:fig11f", "", with({}), "(f) the view of (d) by the ray caster on a mip-mapped volume"},
      // the numbers' references and the other kernels
      {"a-raycast", "builtin:fig11a", "raycast", with({}), "(a)'s view by the ray caster"},
      {"bc-reference", "builtin:fig11b", "raycast", with_bc(ss4),
       "(b)'s view by the ray caster, 4x4 rays a pixel on the mip-mapped volume: the non-aliased reference"},
      {"b-golden-float", "builtin:fig11b", "golden-float", with_bc({}), "(b) at golden-float"},
      {"c-golden-float", "builtin:fig11c", "golden-float", with_bc({}), "(c) at golden-float"},
      {"bc-aa-box", "builtin:fig11b", "cycle", with_bc({"kernel.name=aa-box"}), "(b)'s view with aa-box: the cycle level"},
      {"bc-aa-tent", "builtin:fig11b", "cycle", with_bc({"kernel.name=aa-tent"}), "(b)'s view with aa-tent: the cycle level"},
      {"bc-aa-box-golden-float", "builtin:fig11b", "golden-float", with_bc({"kernel.name=aa-box"}), "(b)'s view with aa-box at golden-float"},
      {"bc-aa-tent-golden-float", "builtin:fig11b", "golden-float", with_bc({"kernel.name=aa-tent"}),
       "(b)'s view with aa-tent at golden-float"},
      {"d-golden-float", "builtin:fig11d", "golden-float", with({}), "(d) at golden-float"},
  };
  std::map<std::string, Rendered> rd;
  for (const auto& s : specs) {
    steps.say("Fig. 11: " + s.name + " (" + s.what + ")");
    set_phase("the report's render fig11/" + s.name);
    rd[s.name] = run_render(exe, dir, s);
    timings["fig11"][s.name] = rd[s.name].wall_s;
    values["fig11"]["renders"][s.name] = render_values(rd[s.name]);
  }
  // the cycle level's images: bit-exact against golden-fixed
  std::vector<std::string> cross_failed;
  for (const auto& [n, r] : rd)
    if (r.report.contains("cross_check") && r.report["cross_check"]["result"] != "bit-exact") cross_failed.push_back(n);
  if (!cross_failed.empty()) all_pass = false;
  // (a): the perspective projection against the ray caster
  const ImageError a_vs_ray = compare_exr(dir, "a", "a-raycast");
  // (b)/(c): aliasing against the supersampled ray cast, golden-float and the cycle level
  struct KernelRow {
    std::string kernel, hw, fl;
  };
  const std::vector<KernelRow> krows = {{"nearest", "b", "b-golden-float"},
                                        {"box (3x3x3)", "c", "c-golden-float"},
                                        {"aa-box", "bc-aa-box", "bc-aa-box-golden-float"},
                                        {"aa-tent", "bc-aa-tent", "bc-aa-tent-golden-float"}};
  json aliasing = json::array();
  for (const auto& k : krows) {
    const ImageError h = compare_exr(dir, k.hw, "bc-reference"), f = compare_exr(dir, k.fl, "bc-reference");
    aliasing.push_back({{"kernel", k.kernel}, {"M", rd[k.hw].report["config"]["M"]}, {"cycle", psnr_json(h)},
                        {"golden_float", psnr_json(f)}, {"image", "fig11/" + k.hw + "/final.png"}});
  }
  // (identical images, psnr null, count as infinitely good)
  auto psnr_of = [&](int i, const char* lv) {
    const json& v = aliasing[size_t(i)][lv]["psnr_db"];
    return v.is_number() ? v.get<double>() : HUGE_VAL;
  };
  const bool box_beats_nearest = psnr_of(1, "cycle") >= psnr_of(0, "cycle") + kBoxMarginDb &&
                                 psnr_of(1, "golden_float") >= psnr_of(0, "golden_float") + kBoxMarginDb;
  if (!box_beats_nearest) all_pass = false;
  // (d)/(f): perspective shear-warp against the ray caster
  const ImageError d_vs_f = compare_exr(dir, "d", "f"), dfl_vs_f = compare_exr(dir, "d-golden-float", "f");
  values["fig11"]["a_vs_raycast"] = psnr_json(a_vs_ray);
  values["fig11"]["aliasing"] = aliasing;
  values["fig11"]["box_beats_nearest_by_3db"] = box_beats_nearest;
  values["fig11"]["d_vs_f"] = {{"cycle", psnr_json(d_vs_f)}, {"golden_float", psnr_json(dfl_vs_f)}};
  values["fig11"]["cross_check_failed"] = cross_failed;

  // ---- plots ----
  steps.say("plots");
  {
    // Table 4: V against N_p, per T_m at 30 Hz (and the paper's 8 ns at 20 and 10 Hz), log-log
    std::ostringstream data, gp;
    std::vector<std::string> titles;
    for (const auto& t : tables) {
      if (t["table"] != 4) continue;
      for (int nf : {30, 20, 10}) {
        if (nf != 30 && t["memory_cycle_ns"].get<double>() != 8.0) continue;
        for (const auto& r : t["rows"])
          if (r["frames_per_s"] == nf) data << r["Np"].get<int>() << " " << r["Vmax_exact"].get<double>() << "\n";
        data << "\n\n";
        titles.push_back("T_m = " + fmt("%g", t["memory_cycle_ns"].get<double>()) + " ns, " + std::to_string(nf) + " Hz");
      }
    }
    gp << "set terminal pngcairo noenhanced size 900,600 font ',10'\n"
       << "set title 'Table 4: the largest V for a frame rate (equation 15, read cycles counted in simulation)'\n"
       << "set logscale xy 2\nset xlabel 'N_p (pipelines)'\nset ylabel 'V max'\nset grid\nset key left top\n"
       << "set xrange [1.5:90]\nset xtics (2, 4, 8, 16, 32, 64)\nplot ";
    for (size_t i = 0; i < titles.size(); ++i)
      gp << (i ? ", " : "") << "'@t4.txt@' index " << i << " using 1:2 with linespoints pointsize 1.2 title '" << titles[i]
         << "'";
    gp << "\n";
    gnuplot(gp.str(), {{"t4.txt", data.str()}}, (dir / "plots" / "table4.png").string());
  }
  {
    // Fig. 11 (b)/(c): PSNR against the supersampled ray cast, per kernel
    std::ostringstream data, gp;
    for (const auto& r : aliasing) {
      data << "\"" << r["kernel"].get<std::string>() << "\" " << r["golden_float"]["psnr_db"].get<double>() << " " << r["cycle"]["psnr_db"].get<double>() << "\n";
    }
    gp << "set terminal pngcairo noenhanced size 800,500 font ',10'\n"
       << "set title 'Fig. 11 (b)/(c): PSNR against the 4x4 supersampled, mip-mapped ray cast (higher: less aliasing)'\n"
       << "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.7 border -1\n"
       << "set ylabel 'PSNR (dB)'\nset yrange [0:*]\nset grid ytics\nset key outside bottom center horizontal\n"
       << "plot '@k.txt@' using 2:xtic(1) title 'golden-float', '' using 3 title 'cycle level (bit-exact with golden-fixed)'\n";
    gnuplot(gp.str(), {{"k.txt", data.str()}}, (dir / "plots" / "fig11-aliasing.png").string());
  }

  // ---- report.md ----
  const double total_s = since(t_start);
  timings["total_s"] = total_s;
  timings["load_average_after"] = load_average();
  std::ostringstream md;
  md << "# ppconv: the paper's results from simulation\n\n"
     << "Generated by `" << cmdline << "` (" << (a.quick ? "the quick, reduced variant" : "the full report") << "), ppconv "
     << version() << " (commit " << git_commit() << "), " << utc_now() << ", " << std::thread::hardware_concurrency()
     << " hardware threads, load average " << timings["load_average_before"].get<std::string>() << " before; "
     << fmt("%.1f", total_s) << " s in all. Every value here but the times is deterministic: a rerun reproduces "
     << "`report.json`'s `values` bit for bit. Each image is a `ppconv render` of its own (the command beside it, "
     << "run in this folder); its folder under `fig11/` holds its `final.exr`, `final.png` and `report.json`.\n\n"
     << "Verdict: **" << (all_pass ? "every table and figure check holds" : "a check FAILED (see below)") << "**.\n\n";
  md << "## Tables 1-4\n\n";
  for (const auto& t : tables) {
    md << "### " << t["title"].get<std::string>() << "\n\n`" << t["command"].get<std::string>() << "` ("
       << fmt("%.1f", timings["tables"][t["title"].get<std::string>()].get<double>()) << " s)\n\n```\n"
       << t["text"].get<std::string>() << "```\n\nVerdict against the paper: " << verdict_line(t["verdict"]) << "\n\n";
    if (t["table"] == 4 && t["memory_cycle_ns"].get<double>() != 8.0) {
      for (const auto& m : kTodayMemory)
        if (m.ns == t["memory_cycle_ns"].get<double>())
          md << "T_m = " << fmt("%g", m.ns) << " ns: " << m.what << ". The read-period model (equation 15 with the "
             << "read cycles counted in simulation at this T_m); V above 1024 is beyond what the core is built for "
             << "(`hardware.V` <= 1024), so no whole frame is simulated.\n\n";
    }
  }
  md << "![Table 4: V against N_p](plots/table4.png)\n\n";
  md << "## Fig. 11\n\n"
     << "Images at the cycle level (the SystemC core, each frame cross-checked against golden-fixed sample by sample: "
     << (cross_failed.empty() ? "**PASS**, every one bit-exact" : "**FAIL** in some") << "); (f) by the ray caster."
     << (a.quick ? " Reduced (`--quick`): (a), (d), (e), (f) at 64^3 into 128^2 (`--set volume.size=64 --set "
                  "view.image=[128,128]`), the checkerboard's (b), (c) at their 128^3 into 128^2."
                : "")
     << "\n\n| | image | what | level | cycles | cross-check | vs golden-float | wall |\n| --- | --- | --- | --- | ---: | --- | --- | ---: |\n";
  for (const char* n : {"a", "b", "c", "d", "e", "f"}) {
    const Rendered& r = rd[n];
    const json& j = r.report;
    md << "| (" << n << ") | ![fig11" << n << "](fig11/" << n << "/final.png) | " << r.spec.what << "<br>`" << r.command
       << "` | " << j.value("level", "") << " | " << (j["cycles"].is_number() ? j["cycles"].dump() : "-") << " | "
       << (j.contains("cross_check") ? j["cross_check"]["result"].get<std::string>() : "-") << " | "
       << (j.contains("error_vs_golden_float") ? db(j["error_vs_golden_float"]["psnr_db"]) : "-") << " | "
       << fmt("%.1f s", r.wall_s) << " |\n";
  }
  md << "\n### (a): the perspective projection\n\n(a) at the cycle level against (a)'s view by the ray caster "
     << "(`fig11/a-raycast`): PSNR " << db(values["fig11"]["a_vs_raycast"]["psnr_db"]) << ", RMSE "
     << fmt("%.4g", a_vs_ray.rmse) << ", max_abs " << fmt("%.3g", a_vs_ray.max_abs)
     << " (`ppconv compare fig11/a/final.exr fig11/a-raycast/final.exr`; the cube's edges, where a shear-warp "
        "pixel and a ray-cast pixel straddle the silhouette differently, are most of the error).\n\n";
  md << "### (b)/(c): aliasing, nearest against the 3x3x3 box, and the aa- kernels against the fixed box\n\n"
     << "These renders stream the paper's slots (`hardware.border_slots = false`, as the paper drew Fig. 11): the "
        "checkerboard fills its volume, and the border slots would add the box kernel's opaque band around its faces, "
        "which the ray cast's silhouette does not have.\n\n"
     << "Each kernel on (b)'s view against the same view by the ray caster with 4x4 rays a pixel on the mip-mapped "
     << "volume (`fig11/bc-reference`, the non-aliased reference; `" << rd["bc-reference"].command << "`); PSNR over "
     << "RGBA, `ppconv compare fig11/NAME/final.exr fig11/bc-reference/final.exr`. Higher is less aliasing.\n\n"
     << "| kernel | M | image (cycle level) | PSNR, cycle level | PSNR, golden-float |\n| --- | ---: | --- | ---: | ---: |\n";
  for (const auto& r : aliasing)
    md << "| " << r["kernel"].get<std::string>() << " | " << r["M"].dump() << " | ![](" << r["image"].get<std::string>() << ") | "
       << db(r["cycle"]["psnr_db"]) << " | " << db(r["golden_float"]["psnr_db"]) << " |\n";
  md << "\n![reference](fig11/bc-reference/final.png) the reference\n\n"
     << "Verdict against the paper (Fig. 11(b) aliases, (c) shows the antialiasing of the convolution): the box's PSNR "
     << "is at least " << fmt("%g", kBoxMarginDb) << " dB above nearest's at both levels: "
     << (box_beats_nearest ? "**PASS**" : "**FAIL**") << " (box " << fmt("%+.2f", psnr_of(1, "cycle") - psnr_of(0, "cycle"))
     << " dB over nearest at the cycle level, " << fmt("%+.2f", psnr_of(1, "golden_float") - psnr_of(0, "golden_float"))
     << " dB at golden-float). The aa- kernels (beyond the paper: their width follows sigma(k), equation 2) against the "
     << "fixed box: aa-box " << fmt("%+.2f", psnr_of(2, "cycle") - psnr_of(1, "cycle")) << " dB, aa-tent "
     << fmt("%+.2f", psnr_of(3, "cycle") - psnr_of(1, "cycle")) << " dB at the cycle level ("
     << fmt("%+.2f", psnr_of(2, "golden_float") - psnr_of(1, "golden_float")) << " and "
     << fmt("%+.2f", psnr_of(3, "golden_float") - psnr_of(1, "golden_float"))
     << " dB at golden-float, whose k-pass is the exact ray-consistent sum; the hardware's k-pass combines the same "
        "slot across M slices, README \"Fixed-point formats\").\n\n"
     << "![PSNR per kernel](plots/fig11-aliasing.png)\n\n";
  md << "### (d)/(f): perspective shear-warp against the ray caster\n\n"
     << "(d) against (f) (the same view, the ray caster on the mip-mapped volume, " << (a.quick ? "" : "256 slices' spacing, ")
     << "one ray a pixel): PSNR " << db(values["fig11"]["d_vs_f"]["cycle"]["psnr_db"]) << " at the cycle level, "
     << db(values["fig11"]["d_vs_f"]["golden_float"]["psnr_db"]) << " at golden-float (RMSE " << fmt("%.4g", d_vs_f.rmse)
     << " and " << fmt("%.4g", dfl_vs_f.rmse) << "; `ppconv compare fig11/d/final.exr fig11/f/final.exr`). The paper "
     << "says the two \"look comparable in quality\", a visual claim: the number is reported, not judged.\n\n";
  md << "## Timings\n\nWall seconds of each step (they vary with the machine's load; the values above do not):\n\n"
     << "| step | s |\n| --- | ---: |\n";
  for (const auto& t : tables)
    md << "| " << t["title"].get<std::string>() << " | " << fmt("%.2f", timings["tables"][t["title"].get<std::string>()].get<double>()) << " |\n";
  for (const auto& s : specs) md << "| fig11/" << s.name << " | " << fmt("%.2f", timings["fig11"][s.name].get<double>()) << " |\n";
  md << "| total | " << fmt("%.1f", total_s) << " |\n";

  json rep = {{"command", cmdline}, {"quick", a.quick}, {"version", version()}, {"commit", git_commit()},
              {"date", utc_now()}, {"all_pass", all_pass}, {"values", values}, {"timings", timings}};
  write_text_atomic((dir / "report.json").string(), rep.dump(1) + "\n");
  write_text_atomic((dir / "report.md").string(), md.str());
  std::printf("report: %s (%s), %.1f s\n", (dir / "report.md").string().c_str(),
              all_pass ? "every check holds" : "a check FAILED", total_s);
  for (const auto& t : tables)
    std::printf("  %-22s %s\n", t["title"].get<std::string>().c_str(), t["verdict"]["result"].get<std::string>().c_str());
  std::printf("  %-22s %s\n", "Fig. 11 cross-checks", cross_failed.empty() ? "bit-exact" : "FAILED");
  std::printf("  %-22s %s (nearest %.2f dB, box %.2f dB, aa-box %.2f dB, aa-tent %.2f dB at the cycle level)\n",
              "Fig. 11 (b)/(c)", box_beats_nearest ? "box beats nearest" : "FAILED", psnr_of(0, "cycle"),
              psnr_of(1, "cycle"), psnr_of(2, "cycle"), psnr_of(3, "cycle"));
  std::printf("  %-22s %s\n", "Fig. 11 (d) vs (f)", db(values["fig11"]["d_vs_f"]["cycle"]["psnr_db"]).c_str());
  return all_pass ? 0 : 1;
}

}  // namespace ppconv
