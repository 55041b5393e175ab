#include "frontend/fixed_sweep.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "frontend/render.h"
#include "frontend/scene.h"
#include "golden/error.h"
#include "golden/fixed_error.h"
#include "golden/shearwarp.h"
#include "support/atomic_file.h"
#include "support/progress.h"

namespace ppconv {
namespace fs = std::filesystem;
using nlohmann::json;

FormatCost format_cost(const Config& c) {
  const hw::CoreParams& P = c.core;
  const uint64_t Np = uint64_t(P.Np), M = uint64_t(P.M), SB = uint64_t(P.stage_bits);
  FormatCost k;
  // the delay lines at their capacities (report.json's resources.delay_line_bits)
  k.delay_line_bits = Np * (M > 0 ? M - 1 : 0) * uint64_t(P.j_delay_capacity + P.k_delay_capacity) * SB;
  // per pipeline: per group and tap a weight register, a sum register (stage + weight + 2 bits)
  // and a stage register; the two DDAs' T and D registers and their phases; one ray's accumulators
  const uint64_t per_tap = uint64_t(P.weight_bits) + uint64_t(P.stage_bits + P.weight_bits + 2) + SB;
  const uint64_t dda = 2 * 2 * uint64_t(P.dda_bits) + 2 * uint64_t(P.fmt.phase_bits);
  const uint64_t acc = uint64_t(P.acc_alpha_bits) + 3 * uint64_t(P.acc_color_bits);
  k.register_bits = Np * (3 * M * per_tap + dda + acc);
  // the LUT: 2^lut_index entries of r, g, b, alpha in Q1.L (L + 1 bits each)
  k.lut_bits = uint64_t(P.lut_entries) * 4 * uint64_t(P.fmt.lut_bits + 1);
  k.baseplane_word_bits = acc;  // a base-plane memory word (outside the core)
  return k;
}

namespace {
// Sink: every sample against the exact model, and the compositing bound per ray.
struct Measure : FixedSampleSink {
  ExactModel exact;
  CompositeBound e2e, comp;  // from the exact samples (E_s), from golden-fixed's own (0)
  double vmax, max_err = 0, exact_max = -INFINITY;
  uint64_t n = 0;
  Measure(const Prepared& p, const Config& c, double es)
      : exact(p.volume, p.fz, c.kernel, c.fmt, c.border),
        e2e(c.fmt, p.transfer, p.fz.base_w, p.fz.base_h, es),
        comp(c.fmt, p.transfer, p.fz.base_w, p.fz.base_h, 0.0),
        vmax((1 << c.fmt.voxel_bits) - 1) {}
  void sample(int i, int j, int k, int u, int w, int s) override {
    const double e = exact.sample(i, j, k);
    exact_max = std::max(exact_max, e);
    max_err = std::max(max_err, std::fabs(double(s) - std::clamp(e, 0.0, vmax)));
    e2e.add(u, w, e);
    comp.add(u, w, double(s));
    ++n;
  }
};
}  // namespace

FixedError measure_fixed_error(const Prepared& p, const Config& c) {
  FixedError out;
  out.sb = sample_bound(p.fz, c.kernel, c.fmt, data_stats(p.volume), c.border);
  Measure m(p, c, out.sb.s);
  ShearWarpResult r = shearwarp_fixed(p.volume, p.fz, c.kernel, c.fmt, p.transfer, &m, c.border);
  out.samples = m.n;
  out.sample_err = m.max_err;
  out.exact_max = m.exact_max;
  out.exact_baseplane = Image(p.fz.base_w, p.fz.base_h);
  for (int w = 0; w < p.fz.base_h; ++w)
    for (int u = 0; u < p.fz.base_w; ++u) {
      const auto e = m.comp.exact(u, w), b = m.comp.bound(u, w);
      const auto e2 = m.e2e.exact(u, w), b2 = m.e2e.bound(u, w);
      const auto& px = r.baseplane.at(u, w);
      for (size_t ch = 0; ch < 4; ++ch) {
        out.exact_baseplane.at(u, w)[ch] = float(e2[ch]);
        const double d = std::fabs(double(px[ch]) - e[ch]), d2 = std::fabs(double(px[ch]) - e2[ch]);
        out.bp_err = std::max(out.bp_err, d);
        out.bp_bound = std::max(out.bp_bound, b[ch]);
        if (d > b[ch] * (1 + 1e-9) + 1e-9) ++out.over;  // (float's rounding of the read-out)
        if (b[ch] > 0) out.worst_pixel_ratio = std::max(out.worst_pixel_ratio, d / b[ch]);
        out.e2e_err = std::max(out.e2e_err, d2);
        out.e2e_bound = std::max(out.e2e_bound, b2[ch]);
        if (d2 > b2[ch] * (1 + 1e-9) + 1e-9) ++out.e2e_over;
      }
    }
  out.baseplane = std::move(r.baseplane);
  return out;
}

namespace {

struct SweepScene {
  std::string name, base;
  std::vector<std::string> sets;  // --quick: reduced sizes
};

const std::vector<std::string>& scene_names() {
  static const std::vector<std::string> n = {"fig11a", "fig11b", "fig11c", "fig11d", "fig11e", "brainsmall"};
  return n;
}

SweepScene sweep_scene(const std::string& n, bool quick) {
  SweepScene s{n, "builtin:" + n, {}};
  if (quick) {
    if (n == "fig11a") s.sets = {"volume.size=32", "view.image=[96,96]"};
    if (n == "fig11b" || n == "fig11c") s.sets = {"volume.size=32", "view.image=[96,96]"};
    if (n == "fig11d" || n == "fig11e") s.sets = {"volume.size=48", "view.image=[96,96]"};
    if (n == "brainsmall") s.sets = {"view.image=[96,96]"};
  }
  return s;
}

// One parameter's values, one at a time from the default (the default's value among them).
struct Param {
  std::string key;  // the scene key
  std::string what;
  std::vector<int> values;  // rounding: 0 nearest, 1 truncate
  bool resampling;          // acts on the samples (else on classification and compositing)
};

const std::vector<Param>& params() {
  auto range = [](int a, int b) {
    std::vector<int> v;
    for (int x = a; x <= b; ++x) v.push_back(x);
    return v;
  };
  static const std::vector<Param> p = {
      {"weight_frac_bits", "W, weight fraction bits", range(4, 14), true},
      {"phase_bits", "P, phase bits", range(2, 12), true},
      {"guard_bits", "G, guard bits", range(0, 8), true},
      {"dda_frac_bits", "F, DDA fraction bits (0 = auto)", {8, 9, 10, 11, 12, 13, 14, 16, 18, 0}, true},
      {"lut_bits", "L, LUT entry bits", range(4, 16), false},
      {"lut_index_bits", "LUT index bits", range(2, 8), false},
      {"color_bits", "C, colour accumulator bits", range(6, 20), false},
      {"alpha_bits", "A, alpha accumulator bits", range(6, 20), false},
      {"rounding", "rounding (0 nearest, 1 truncate)", {0, 1}, true},
  };
  return p;
}

void set_param(Formats& f, const std::string& key, int v) {
  if (key == "weight_frac_bits") f.weight_frac_bits = v;
  else if (key == "phase_bits") f.phase_bits = v;
  else if (key == "guard_bits") f.guard_bits = v;
  else if (key == "dda_frac_bits") f.dda_frac_bits = v;
  else if (key == "lut_bits") f.lut_bits = v;
  else if (key == "lut_index_bits") f.lut_index_bits = v;
  else if (key == "color_bits") f.color_bits = v;
  else if (key == "alpha_bits") f.alpha_bits = v;
  else if (key == "rounding") f.rounding = v ? Rounding::truncate : Rounding::nearest;
}
int get_param(const Formats& f, const std::string& key) {
  if (key == "weight_frac_bits") return f.weight_frac_bits;
  if (key == "phase_bits") return f.phase_bits;
  if (key == "guard_bits") return f.guard_bits;
  if (key == "dda_frac_bits") return f.dda_frac_bits;
  if (key == "lut_bits") return f.lut_bits;
  if (key == "lut_index_bits") return f.lut_index_bits;
  if (key == "color_bits") return f.color_bits;
  if (key == "alpha_bits") return f.alpha_bits;
  if (key == "rounding") return f.rounding == Rounding::truncate;
  return 0;
}

// A format is valid (validate_formats) and serves the scene; the reason if not.
bool valid(const Formats& f, std::string* why) {
  try {
    validate_formats(f, "fixed-sweep");
  } catch (const InputError& e) {
    *why = e.what();
    return false;
  }
  return true;
}

struct Loaded {
  SweepScene s;
  Scene scene;
  Prepared p;
  DataStats d;
  Image float_base, float_final;
};

json num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// One run: golden-fixed at format f on a scene, every measurement.
json run_one(const Loaded& L, const Formats& f) {
  const Prepared& p = L.p;
  const Config c = elaborate(p.volume.dims, p.volume.bits, p.cfg.kernel, f, p.cfg.Np, p.cfg.memory_cycle_ns, p.source,
                             L.scene.hardware.V, std::max(p.fz.base_w, p.fz.base_h), p.cfg.border);
  const FixedError m = measure_fixed_error(p, c);
  const SampleBound& sb = m.sb;
  const Image fixed_final = warp_to_final(m.baseplane, p.fz, p.view.image_w, p.view.image_h);
  const ImageError eb = compare_images(m.baseplane, L.float_base), ef = compare_images(fixed_final, L.float_final);
  const FormatCost cost = format_cost(c);
  json j;
  j["formats"] = {{"weight_frac_bits", c.fmt.weight_frac_bits}, {"phase_bits", c.fmt.phase_bits},
                  {"guard_bits", c.fmt.guard_bits},           {"dda_frac_bits", c.fmt.dda_frac_bits},
                  {"lut_bits", c.fmt.lut_bits},               {"lut_index_bits", c.fmt.lut_index()},
                  {"color_bits", c.fmt.color_bits},           {"alpha_bits", c.fmt.alpha_bits},
                  {"rounding", to_string(c.fmt.rounding)},    {"stage_bits", c.fmt.stage_bits()}};
  j["samples"] = m.samples;
  j["sample_max_err"] = m.sample_err;
  j["sample_bound"] = sb.s;
  j["sample_bound_parts"] = {{"dda", sb.dda}, {"dev_i", sb.dev_i}, {"dev_j", sb.dev_j}, {"dev_k", sb.dev_k},
                             {"gain_j", sb.gain_j}, {"gain_k", sb.gain_k}, {"a", sb.a}, {"b", sb.b}};
  j["bp_max_err"] = m.bp_err;
  j["bp_bound"] = m.bp_bound;
  j["bp_over_bound"] = m.over;
  j["bp_worst_pixel_ratio"] = m.worst_pixel_ratio;
  j["e2e_max_err"] = m.e2e_err;
  j["e2e_bound"] = m.e2e_bound;
  j["e2e_over_bound"] = m.e2e_over;
  j["vs_float"] = {{"baseplane", {{"max_abs", eb.max_abs}, {"rmse", eb.rmse}, {"psnr_db", num(eb.psnr_db)}}},
                   {"final", {{"max_abs", ef.max_abs}, {"rmse", ef.rmse}, {"psnr_db", num(ef.psnr_db)}}}};
  j["cost"] = {{"total_bits", cost.total()}, {"delay_line_bits", cost.delay_line_bits},
               {"register_bits", cost.register_bits}, {"lut_bits", cost.lut_bits},
               {"baseplane_word_bits", cost.baseplane_word_bits}};
  return j;
}

// Runs jobs on `threads` threads; results in the jobs' order.
template <class F>
std::vector<json> run_all(size_t n, int threads, const std::string& what, F&& job) {
  std::vector<json> out(n);
  std::atomic<size_t> next{0}, done{0};
  std::mutex mu;
  std::exception_ptr err;
  Progress prog("fixed-sweep", what, n, true);
  auto worker = [&] {
    for (;;) {
      const size_t i = next++;
      if (i >= n) return;
      try {
        out[i] = job(i);
      } catch (...) {
        std::lock_guard<std::mutex> g(mu);
        if (!err) err = std::current_exception();
      }
      ++done;
      std::lock_guard<std::mutex> g(mu);
      prog.update(done);
    }
  };
  std::vector<std::thread> ts;
  for (int t = 0; t < std::max(1, threads); ++t) ts.emplace_back(worker);
  for (auto& t : ts) t.join();
  prog.finish();
  if (err) std::rethrow_exception(err);
  return out;
}


std::string fmt_num(double x, int prec = 3) {
  if (!std::isfinite(x)) return "inf";
  std::ostringstream o;
  o << std::setprecision(prec) << x;
  return o.str();
}

std::string formats_line(const Formats& f) {
  std::ostringstream o;
  o << "W " << f.weight_frac_bits << ", P " << f.phase_bits << ", G " << f.guard_bits << ", F "
    << (f.dda_frac_bits ? std::to_string(f.dda_frac_bits) : std::string("auto")) << ", L " << f.lut_bits
    << ", index " << f.lut_index() << ", C " << f.color_bits << ", A " << f.alpha_bits << ", "
    << to_string(f.rounding);
  return o.str();
}

std::string formats_keys(const Formats& f, const Formats& def) {
  std::ostringstream o;
  bool first = true;
  auto add = [&](const char* k, const std::string& v) {
    o << (first ? "" : " ") << "--set format." << k << "=" << v;
    first = false;
  };
  for (const auto& p : params())
    if (get_param(f, p.key) != get_param(def, p.key))
      add(p.key.c_str(), p.key == "rounding" ? std::string(to_string(f.rounding)) : std::to_string(get_param(f, p.key)));
  return o.str();
}

void gnuplot_param(const fs::path& dir, const Param& P, const std::vector<std::string>& scenes,
                   const std::map<std::string, std::vector<std::pair<int, json>>>& rows) {
  // data: one block per scene (value, sample err, sample bound, bp err, bp bound, final PSNR)
  std::ostringstream dat;
  for (const auto& sc : scenes) {
    dat << "# " << sc << "\n";
    for (const auto& [v, r] : rows.at(sc)) {
      const int x = (P.key == "dda_frac_bits" && v == 0) ? r["formats"]["dda_frac_bits"].get<int>() : v;
      const auto& ps = r["vs_float"]["final"]["psnr_db"];
      // (exact results sit on the panels' floors: 1e-3 levels, 1e-7, 99 dB)
      dat << x << " " << std::max(1e-3, r["sample_max_err"].get<double>()) << " " << r["sample_bound"].get<double>()
          << " " << std::max(1e-7, r["bp_max_err"].get<double>()) << " " << r["bp_bound"].get<double>() << " "
          << (ps.is_null() ? 99.0 : std::min(99.0, ps.get<double>())) << "\n";
    }
    dat << "\n\n";
  }
  write_text_atomic((dir / ("data-" + P.key + ".dat")).string(), dat.str());
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1500,460 font 'sans,9'\n"
     << "set output '" << (dir / (P.key + ".png")).string() << "'\n"
     << "set multiplot layout 1,3 title '" << P.what << ": golden-fixed against its exact model and golden-float'\n"
     << "set key left bottom font ',7' noenhanced\nset grid\nset xlabel '" << P.key << "' noenhanced\n"
     << "set logscale y\nset format y '10^{%L}'\n";
  const std::string d = (dir / ("data-" + P.key + ".dat")).string();
  auto panel = [&](const char* title, int col_m, int col_b, const char* yrange) {
    gp << "set title '" << title << "' noenhanced\nset yrange " << yrange << "\nplot ";
    for (size_t i = 0; i < scenes.size(); ++i)
      gp << (i ? ", " : "") << "'" << d << "' index " << i << " using 1:" << col_m << " with linespoints lc " << i + 1
         << " pt 7 ps 0.5 title '" << scenes[i] << " measured', '" << d << "' index " << i << " using 1:" << col_b
         << " with lines lc " << i + 1 << " dt 2 title '" << scenes[i] << " bound'";
    gp << "\n";
  };
  panel("sample: max |s - s*| (levels; dashed: bound)", 2, 3, "[1e-3:*]");
  panel("compositing: max |bp - composite(s)| (dashed: bound)", 4, 5, "[1e-7:*]");
  gp << "unset logscale y\nset format y '%g'\nset title 'final image PSNR against golden-float (dB; 99: identical)'\n"
     << "set yrange [20:100]\nplot ";
  for (size_t i = 0; i < scenes.size(); ++i)
    gp << (i ? ", " : "") << "'" << d << "' index " << i << " using 1:6 with linespoints lc " << i + 1
       << " pt 7 ps 0.5 title '" << scenes[i] << "'";
  gp << ", 50 with lines lc rgb 'black' dt 3 title '50 dB', 40 with lines lc rgb 'gray' dt 3 title '40 dB'\n"
     << "unset multiplot\n";
  const fs::path gpf = dir / ("plot-" + P.key + ".gp");
  write_text_atomic(gpf.string(), gp.str());
  const std::string cmd = "gnuplot '" + gpf.string() + "' 2>'" + (dir / "gnuplot.err").string() + "'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gnuplot failed on " + gpf.string());
  fs::remove(dir / "gnuplot.err");
}

}  // namespace

CLI::App* add_fixed_sweep_subcommand(CLI::App& app, FixedSweepArgs& a) {
  auto* c = app.add_subcommand("fixed-sweep",
                               "The fixed-point error analysis: each format parameter swept from the default, "
                               "golden-fixed against its exact model (with the bounds) and golden-float, the "
                               "smallest formats for 50 and 40 dB");
  c->add_option("--out", a.out, "the output folder (sweep.csv, sweep.json, results.md, PARAM.png)")->required();
  c->add_flag("--quick", a.quick, "the scenes at reduced sizes (a minute; the test's)");
  c->add_option("--scene", a.scenes, "only this scene (fig11a..fig11e, brainsmall; repeatable)");
  c->add_option("--param", a.params, "only this parameter (repeatable; implies --no-search)");
  c->add_option("--threads", a.threads, "runs at a time")->capture_default_str();
  c->add_flag("--no-search", a.no_search, "the sweep only: no search of the smallest formats");
  c->add_flag("!--no-plot", a.plot, "write no PNG (no gnuplot needed)");
  return c;
}

int cmd_fixed_sweep(const FixedSweepArgs& a, const std::string& cmdline) {
  // bad input first
  for (const auto& n : a.scenes)
    if (std::find(scene_names().begin(), scene_names().end(), n) == scene_names().end())
      throw InputError(n, "--scene", "not a scene of the sweep (fig11a, fig11b, fig11c, fig11d, fig11e, brainsmall)");
  for (const auto& n : a.params) {
    bool ok = false;
    for (const auto& p : params()) ok |= p.key == n;
    if (!ok)
      throw InputError(n, "--param",
                       "not a swept parameter (weight_frac_bits, phase_bits, guard_bits, dda_frac_bits, lut_bits, "
                       "lut_index_bits, color_bits, alpha_bits, rounding)");
  }
  if (a.threads < 1 || a.threads > 256) throw InputError("--threads", "--threads", "must be 1..256");
  if (a.plot && std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    throw InputError(a.out, "--no-plot", "gnuplot is not installed (apt-get install gnuplot-nox), or pass --no-plot");
  {
    std::error_code ec;
    if (fs::exists(a.out, ec) && !fs::is_directory(a.out, ec)) throw InputError(a.out, "--out", "exists and is not a folder");
    fs::create_directories(a.out, ec);
    if (ec || access(a.out.c_str(), W_OK) != 0) throw InputError(a.out, "--out", "cannot be created or is not writable");
  }
  const bool search = !a.no_search && a.params.empty();
  const fs::path out(a.out);

  // the scenes, golden-float once each
  std::vector<std::string> names = a.scenes.empty() ? scene_names() : a.scenes;
  std::vector<Loaded> L(names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    L[i].s = sweep_scene(names[i], a.quick);
    L[i].scene = load_scene(L[i].s.base, L[i].s.sets);
    L[i].p = prepare(L[i].scene);
  }
  const Formats def = L[0].scene.format;  // the defaults (no Fig. 11 scene sets a format key)
  std::fprintf(stderr, "fixed-sweep: golden-float of %zu scenes\n", L.size());
  for (auto& l : L) {
    l.d = data_stats(l.p.volume);
    RenderOptions exact = l.p.render;
    exact.early_termination = 1.0;
    const auto ref = shearwarp_float(l.p.volume, l.p.fz, l.p.cfg.kernel, l.p.transfer, exact, a.threads);
    l.float_base = ref.baseplane;
    l.float_final = warp_to_final(ref.baseplane, l.p.fz, l.p.view.image_w, l.p.view.image_h);
  }
  auto formats_for = [&](const Loaded& l, Formats f) {
    f.voxel_bits = l.p.cfg.fmt.voxel_bits;
    return f;
  };

  // the sweep: every (parameter, value, scene)
  struct Job {
    const Param* P;
    int value;
    size_t scene;
    Formats f;
  };
  std::vector<Job> jobs;
  std::vector<std::string> skipped;
  for (const auto& P : params()) {
    if (!a.params.empty() && std::find(a.params.begin(), a.params.end(), P.key) == a.params.end()) continue;
    for (int v : P.values) {
      Formats f = def;
      set_param(f, P.key, v);
      std::string why;
      if (!valid(f, &why)) {
        skipped.push_back(P.key + "=" + std::to_string(v) + ": " + why);
        continue;
      }
      for (size_t s = 0; s < L.size(); ++s) jobs.push_back({&P, v, s, formats_for(L[s], f)});
    }
  }
  std::fprintf(stderr, "fixed-sweep: %zu runs of golden-fixed (%s)\n", jobs.size(), a.quick ? "quick" : "full size");
  const std::vector<json> res = run_all(jobs.size(), a.threads, "runs", [&](size_t i) {
    json j = run_one(L[jobs[i].scene], jobs[i].f);
    j["scene"] = L[jobs[i].scene].s.name;
    j["param"] = jobs[i].P->key;
    j["value"] = jobs[i].value;
    return j;
  });

  // CSV
  std::ostringstream csv;
  csv << "scene,param,value,W,P,G,F,L,lut_index,C,A,rounding,cost_bits,samples,sample_max_err,sample_bound,"
         "bp_max_err,bp_bound,bp_over_bound,bp_max_abs_vs_float,bp_rmse_vs_float,bp_psnr_db_vs_float,"
         "final_max_abs_vs_float,final_rmse_vs_float,final_psnr_db_vs_float\n";
  for (const auto& r : res) {
    const auto& f = r["formats"];
    auto ps = [](const json& x) { return x.is_null() ? std::string("inf") : fmt_num(x.get<double>(), 6); };
    csv << r["scene"].get<std::string>() << "," << r["param"].get<std::string>() << "," << r["value"] << ","
        << f["weight_frac_bits"] << "," << f["phase_bits"] << "," << f["guard_bits"] << "," << f["dda_frac_bits"] << ","
        << f["lut_bits"] << "," << f["lut_index_bits"] << "," << f["color_bits"] << "," << f["alpha_bits"] << ","
        << f["rounding"].get<std::string>() << "," << r["cost"]["total_bits"] << "," << r["samples"] << ","
        << fmt_num(r["sample_max_err"].get<double>(), 6) << "," << fmt_num(r["sample_bound"].get<double>(), 6) << ","
        << fmt_num(r["bp_max_err"].get<double>(), 6) << "," << fmt_num(r["bp_bound"].get<double>(), 6) << ","
        << r["bp_over_bound"] << "," << fmt_num(r["vs_float"]["baseplane"]["max_abs"].get<double>(), 6) << ","
        << fmt_num(r["vs_float"]["baseplane"]["rmse"].get<double>(), 6) << "," << ps(r["vs_float"]["baseplane"]["psnr_db"])
        << "," << fmt_num(r["vs_float"]["final"]["max_abs"].get<double>(), 6) << ","
        << fmt_num(r["vs_float"]["final"]["rmse"].get<double>(), 6) << "," << ps(r["vs_float"]["final"]["psnr_db"]) << "\n";
  }
  write_text_atomic((out / "sweep.csv").string(), csv.str());

  // per parameter: the rows by scene; bound violations; tightness
  std::ostringstream md;
  md << "# Fixed-point error analysis\n\nWritten by `" << cmdline << "`" << (a.quick ? " (reduced scene sizes)" : "")
     << ". golden-fixed against the exact model of its own schedule (golden/fixed_error.h, fixed_sweep.h): the largest "
        "sample error |s - s*| in voxel levels; the compositing error, golden-fixed's base plane against its own samples "
        "composited exactly (premultiplied RGBA); the end-to-end error, against the exact model's base plane; each beside "
        "its bound (the largest over the scenes; bound/err: the tightest scene's ratio); and against golden-float, the "
        "worst scene's final-image PSNR (RGBA, peak 1). The plots, PARAM.png, are written beside this file (with --no-plot, "
        "not).\n\n";
  uint64_t violations = 0;
  json jparams = json::object();
  for (const auto& P : params()) {
    std::map<std::string, std::vector<std::pair<int, json>>> by_scene;
    for (const auto& r : res)
      if (r["param"] == P.key) by_scene[r["scene"].get<std::string>()].push_back({r["value"].get<int>(), r});
    if (by_scene.empty()) continue;
    md << "## " << P.what << "\n\n![" << P.key << "](" << P.key << ".png)\n\n"
       << "| value | cost (bits) | sample err (levels) | sample bound (bound/err, tightest scene) | compositing err | "
          "compositing bound (bound/err, tightest scene) | end-to-end err | end-to-end bound | worst final PSNR vs golden-float |\n"
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (int v : P.values) {
      double se = 0, sbv = 0, be = 0, bbv = 0, sratio = INFINITY, bratio = INFINITY, psnr = INFINITY, ee = 0, ebv = 0;
      uint64_t cost = 0;
      bool any = false;
      int shown = v;
      for (auto& [sc, rows] : by_scene)
        for (auto& [vv, r] : rows) {
          if (vv != v) continue;
          any = true;
          const double e = r["sample_max_err"], b = r["sample_bound"], bpe = r["bp_max_err"], bpb = r["bp_bound"];
          violations += r["bp_over_bound"].get<uint64_t>() + r["e2e_over_bound"].get<uint64_t>() +
                        (e > b * (1 + 1e-9) ? 1 : 0);
          se = std::max(se, e);
          sbv = std::max(sbv, b);
          be = std::max(be, bpe);
          bbv = std::max(bbv, bpb);
          if (e > 0) sratio = std::min(sratio, b / e);
          if (bpe > 0) bratio = std::min(bratio, bpb / bpe);
          ee = std::max(ee, r["e2e_max_err"].get<double>());
          ebv = std::max(ebv, r["e2e_bound"].get<double>());
          const auto& ps = r["vs_float"]["final"]["psnr_db"];
          psnr = std::min(psnr, ps.is_null() ? INFINITY : ps.get<double>());
          cost = r["cost"]["total_bits"];
          if (P.key == "dda_frac_bits" && v == 0) shown = r["formats"]["dda_frac_bits"];
        }
      if (!any) continue;
      md << "| " << (P.key == "rounding" ? std::string(v ? "truncate" : "nearest")
                                         : std::to_string(shown) + (P.key == "dda_frac_bits" && v == 0 ? " (auto)" : ""))
         << (get_param(def, P.key) == v ? " (default)" : "") << " | " << cost << " | " << fmt_num(se) << " | "
         << fmt_num(sbv) << " (" << fmt_num(sratio, 3) << "x) | " << fmt_num(be) << " | " << fmt_num(bbv) << " ("
         << fmt_num(bratio, 3) << "x) | " << fmt_num(ee) << " | " << fmt_num(ebv) << " | " << fmt_num(psnr, 4) << " |\n";
    }
    md << "\n";
    if (a.plot && P.key != "rounding") {
      std::vector<std::string> scs;
      for (const auto& l : L) scs.push_back(l.s.name);
      gnuplot_param(out, P, scs, by_scene);
    }
  }
  md << "Bound violations (a sample or a base-plane channel above its bound): " << violations << "\n\n";
  if (!skipped.empty()) {
    md << "Values the format rules refuse (not run):\n\n";
    for (const auto& s : skipped) md << "- " << s << "\n";
    md << "\n";
  }

  // the search: per parameter the smallest value keeping the worst scene's final PSNR >= target,
  // then all together; while the combination misses, the parameter whose next value gains the
  // most PSNR per bit goes up one value.
  json jsearch = json::object();
  if (search) {
    auto eval = [&](const Formats& f) {
      std::vector<json> rows = run_all(L.size(), a.threads, "scenes",
                                       [&](size_t s) { return run_one(L[s], formats_for(L[s], f)); });
      return rows;
    };
    auto cost_of = [&](const Formats& f) {
      const Loaded& l = L[0];
      const Config c = elaborate(l.p.volume.dims, l.p.volume.bits, l.p.cfg.kernel, formats_for(l, f), l.p.cfg.Np,
                                 l.p.cfg.memory_cycle_ns, l.p.source, l.scene.hardware.V,
                                 std::max(l.p.fz.base_w, l.p.fz.base_h), l.p.cfg.border);
      return format_cost(c);
    };
    // each scene's requirement: the target, or where the default format itself is within 1 dB of
    // it or below (the slot rule's own deviation, fig11c's box), no more than 1 dB below the default
    std::vector<double> def_psnr(L.size(), INFINITY);
    for (const auto& r : res)
      if (r["param"] == "weight_frac_bits" && r["value"] == def.weight_frac_bits)
        for (size_t s = 0; s < L.size(); ++s)
          if (r["scene"] == L[s].s.name) {
            const auto& ps = r["vs_float"]["final"]["psnr_db"];
            def_psnr[s] = ps.is_null() ? INFINITY : ps.get<double>();
          }
    auto psnr_of = [](const json& r) {
      const auto& ps = r["vs_float"]["final"]["psnr_db"];
      return ps.is_null() ? INFINITY : ps.get<double>();
    };
    md << "## The smallest formats\n\nSearched one parameter at a time from the default (the smallest value of its "
          "sweep that keeps every scene's final-image PSNR against golden-float at its requirement; rounding: "
          "truncation if it does), then confirmed together; while the combination misses, the parameter whose next "
          "value gains the scene that misses most the most dB per bit of cost goes up one value. A scene's requirement is the "
          "target, or, where the default format itself is within 1 dB of the target or below it, 1 dB below the "
          "default's PSNR (the slot rule's deviation, not the format's: the widest formats do not raise it). "
          "Cost: format_cost (fixed_sweep.h) of " << L[0].s.name << "'s core (N_p " << L[0].p.cfg.Np << ", M "
       << L[0].p.cfg.M << ", V " << L[0].p.cfg.V << ").\n\nThe default format's final-image PSNR per scene:";
    for (size_t s = 0; s < L.size(); ++s) md << (s ? "," : "") << " " << L[s].s.name << " " << fmt_num(def_psnr[s], 4) << " dB";
    md << ".\n\n";
    for (double target : {50.0, 40.0}) {
      std::vector<double> req(L.size());
      for (size_t s = 0; s < L.size(); ++s) req[s] = def_psnr[s] < target + 1 ? std::min(target, def_psnr[s] - 1) : target;
      // the smallest margin over the scenes of a set of rows (one per scene)
      auto margin = [&](const std::vector<json>& rows) {
        double m = INFINITY;
        for (size_t s = 0; s < L.size(); ++s)
          for (const auto& r : rows)
            if (r["scene"] == L[s].s.name) m = std::min(m, psnr_of(r) - req[s]);
        return rows.size() == L.size() ? m : -INFINITY;
      };
      auto sweep_rows = [&](const std::string& key, int v) {
        std::vector<json> rows;
        for (const auto& r : res)
          if (r["param"] == key && r["value"] == v) rows.push_back(r);
        return rows;
      };
      Formats f = def;
      std::map<std::string, size_t> idx;  // each parameter's value index
      for (const auto& P : params()) {
        size_t best = 0;  // the default's index, then the smallest passing value
        for (size_t i = 0; i < P.values.size(); ++i)
          if (P.values[i] == get_param(def, P.key)) best = i;
        if (P.key == "rounding") {
          if (margin(sweep_rows(P.key, 1)) >= 0) best = 1;
        } else {
          for (size_t i = 0; i < P.values.size(); ++i)
            if (margin(sweep_rows(P.key, P.values[i])) >= 0) {
              best = i;
              break;
            }
        }
        idx[P.key] = best;
        set_param(f, P.key, P.values[best]);
      }
      std::string why;
      std::vector<json> rows;
      std::vector<std::string> steps;
      for (int iter = 0; iter < 60; ++iter) {
        if (!valid(f, &why)) {
          steps.push_back("invalid (" + why + ")");
          break;
        }
        rows = eval(f);
        for (size_t s = 0; s < rows.size(); ++s) rows[s]["scene"] = L[s].s.name;
        const double m = margin(rows);
        steps.push_back(formats_line(f) + ": margin " + fmt_num(m, 3) + " dB");
        if (m >= 0) break;
        // up one value: the parameter whose next value gains the scene that misses most the most dB
        // per bit of cost (each candidate run on that scene; rounding back to nearest costs no bit)
        size_t ws = 0;
        for (size_t s = 0; s < L.size(); ++s)
          if (psnr_of(rows[s]) - req[s] < psnr_of(rows[ws]) - req[ws]) ws = s;
        std::vector<std::pair<std::string, Formats>> cands;
        for (const auto& P : params()) {
          const size_t i = idx[P.key];
          Formats g = f;
          if (P.key == "rounding") {
            if (f.rounding != Rounding::truncate) continue;
            g.rounding = Rounding::nearest;
          } else {
            if (i + 1 >= P.values.size()) continue;
            set_param(g, P.key, P.values[i + 1]);
          }
          if (valid(g, &why)) cands.push_back({P.key, g});
        }
        const std::vector<json> tried = run_all(cands.size(), a.threads, "candidates",
                                                [&](size_t c) { return run_one(L[ws], formats_for(L[ws], cands[c].second)); });
        double best = -INFINITY;
        std::string key;
        for (size_t c = 0; c < cands.size(); ++c) {
          const double gain = std::min(psnr_of(tried[c]), 1e3) - psnr_of(rows[ws]);
          const double bits = double(cost_of(cands[c].second).total()) - double(cost_of(f).total());
          const double per = gain / std::max(1.0, bits);
          if (per > best) {
            best = per;
            key = cands[c].first;
          }
        }
        if (key == "rounding") {
          f.rounding = Rounding::nearest;
          idx["rounding"] = 0;
          continue;
        }
        if (key.empty()) break;
        idx[key] += 1;
        for (const auto& P : params())
          if (P.key == key) set_param(f, P.key, P.values[idx[key]]);
      }
      const FormatCost c0 = cost_of(def), c1 = cost_of(f);
      const std::string name = target == 50.0 ? "min50db" : "min40db";
      md << "### " << name << ": final PSNR >= " << target << " dB (each scene's requirement)\n\n- format: " << formats_line(f)
         << "\n- keys: `" << formats_keys(f, def) << "`\n- the search: " << steps.size() << " confirmation run(s):\n";
      for (const auto& s : steps) md << "  - " << s << "\n";
      md << "- per scene (final image against golden-float):";
      for (size_t s = 0; s < rows.size(); ++s) {
        const auto& ps = rows[s]["vs_float"]["final"]["psnr_db"];
        md << (s ? "," : "") << " " << L[s].s.name << " " << (ps.is_null() ? "identical" : fmt_num(ps.get<double>(), 4) + " dB");
      }
      md << "\n- cost: " << c1.total() << " bits against the default's " << c0.total() << " (saves "
         << int64_t(c0.total()) - int64_t(c1.total()) << " bits: delay lines " << c0.delay_line_bits << " -> "
         << c1.delay_line_bits << ", registers " << c0.register_bits << " -> " << c1.register_bits << ", LUT "
         << c0.lut_bits << " -> " << c1.lut_bits << "; a base-plane memory word " << c0.baseplane_word_bits << " -> "
         << c1.baseplane_word_bits << " bits)\n\n";
      json js;
      js["formats"] = rows.empty() ? json(nullptr) : rows[0]["formats"];
      js["keys"] = formats_keys(f, def);
      js["steps"] = steps;
      js["cost_bits"] = c1.total();
      js["default_cost_bits"] = c0.total();
      js["per_scene"] = json::array();
      for (size_t s = 0; s < rows.size(); ++s)
        js["per_scene"].push_back({{"scene", L[s].s.name}, {"vs_float", rows[s]["vs_float"]}});
      jsearch[name] = js;
    }
  }
  json all = {{"command", cmdline}, {"quick", a.quick}, {"rows", res}, {"skipped", skipped},
              {"bound_violations", violations}, {"search", jsearch}};
  write_text_atomic((out / "sweep.json").string(), all.dump(1) + "\n");
  write_text_atomic((out / "results.md").string(), md.str());
  std::printf("fixed-sweep: %zu runs, %llu bound violations; %s\n", res.size(), (unsigned long long)violations,
              (out / "results.md").c_str());
  for (auto& [name, js] : jsearch.items())
    std::printf("%s: %s (%llu bits, default %llu)\n", name.c_str(), js["keys"].get<std::string>().c_str(),
                (unsigned long long)js["cost_bits"].get<uint64_t>(), (unsigned long long)js["default_cost_bits"].get<uint64_t>());
  return violations ? 1 : 0;
}

}  // namespace ppconv
