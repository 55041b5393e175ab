// ppconv_bench — speed of the golden model against VolPack, and a VolPack image comparison.
//
//   ppconv_bench [golden] [--repeats N] [--sizes 128,256] [--json FILE] [--opacity-max A] [--termination T]
//     Frame times of golden-float (all cores and 1 thread), golden-fixed and VolPack (raw path
//     vpRenderRawVolume, classified path vpRenderClassifiedVolume plus its one-off
//     vpClassifyVolume) on the sphere with a radial ramp of builtin:sphere256 at 128^3 and 256^3,
//     yaw 30, 256x256 image, lagrange2, parallel. Best of N repeats of the render calls only:
//     volume generation, scene parsing, factorisation and VolPack's context set-up are outside
//     the timed region. The golden levels' time is split into the shear-warp compositing into the
//     base plane and the 2D warp; their frame time is the sum (best single repeat). VolPack's
//     render call includes its own warp, so "frame" compares like with like.
//   ppconv_bench volpack-compare [--out DIR] [--scene SCENE] [--set key=value]...
//     Renders SCENE (default builtin:brainsmall) with VolPack and with golden-float in
//     post-classification and in VolPack-matching mode (pre-classification, opacity correction,
//     8-bit voxel alpha); writes DIR/volpack.exr, DIR/ppconv-post.exr, DIR/ppconv-pre.exr (and
//     .png previews) and prints the PSNRs. scripts/volpack-compare.sh drives it.
//
// Exit status: 0 success, 2 bad input, 3 internal error (as the ppconv CLI).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "golden/error.h"
#include "frontend/image_io.h"
#include "frontend/render.h"
#include "golden/shearwarp.h"
#include "golden/skip.h"
#include "volpack/volpack_ref.h"

namespace {

using namespace ppconv;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) {
      const auto c = line.find(':');
      if (c != std::string::npos) return line.substr(line.find_first_not_of(" \t", c + 1));
    }
  return "unknown";
}

// One row of the table.
struct Row {
  std::string renderer;
  int threads = 1;
  double composite_s = kInf;  // golden: shear-warp into the base plane (best repeat)
  double warp_s = kInf;       // golden: 2D warp (best repeat)
  double frame_s = kInf;      // best repeat of the whole frame (VolPack: its render call)
  double classify_s = -1;     // VolPack classified path: one-off vpClassifyVolume
  uint64_t samples = 0;       // golden: enabled samples composited (0: unknown)
};

template <class Composite>
Row time_golden(const std::string& name, int threads, const Prepared& p, int repeats, Composite composite) {
  Row row;
  row.renderer = name;
  row.threads = threads;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    ShearWarpResult sw = composite();
    const auto t1 = Clock::now();
    const Image fin = warp_to_final(sw.baseplane, p.fz, p.view.image_w, p.view.image_h);
    const auto t2 = Clock::now();
    if (fin.px.empty()) throw std::runtime_error("empty final image");
    row.composite_s = std::min(row.composite_s, seconds_between(t0, t1));
    row.warp_s = std::min(row.warp_s, seconds_between(t1, t2));
    row.frame_s = std::min(row.frame_s, seconds_between(t0, t2));
    row.samples = sw.samples;
  }
  return row;
}

struct SizeResult {
  int size = 0;
  std::array<int, 2> base{0, 0};
  std::vector<Row> rows;
  double psnr_post_vs_volpack = 0;
  double skip_build_s = kInf;        // the empty-space map (min-max bricks + map), best repeat, once per volume and TF
  uint64_t transparent_bricks = 0, bricks = 0;
  ImageError et_vs_exact{}, volpack_et_vs_exact{};  // early termination against the exact image
  const Row& row(const std::string& name, int threads = 0) const {
    for (const Row& r : rows)
      if (r.renderer == name && (threads == 0 || r.threads == threads)) return r;
    throw std::runtime_error("no row " + name);
  }
};

SizeResult bench_size(int size, int repeats, double opacity_max, double term) {
  std::vector<std::string> sets = {"volume.size=[" + std::to_string(size) + ", " + std::to_string(size) + ", " +
                                   std::to_string(size) + "]"};
  if (opacity_max >= 0) sets.push_back("transfer.opacity=[[0, 0.0], [255, " + std::to_string(opacity_max) + "]]");
  const Scene scene = load_scene("builtin:sphere256", sets);
  const Prepared p = prepare(scene);  // volume generation: not timed
  const auto& s = p;
  const int all = int(std::max(1u, std::thread::hardware_concurrency()));
  // shearwarp_float caps its bands at base_h / 8 + 1 threads.
  const int all_used = std::max(1, std::min(all, p.fz.base_h / 8 + 1));

  SizeResult res;
  res.size = size;
  res.base = {p.fz.base_w, p.fz.base_h};
  // the empty-space map, built once per volume and transfer function (as VolPack classifies once)
  SkipMap map;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    map = SkipMap::build(MinMaxBricks::build(p.volume), p.volume, p.transfer, p.cfg.kernel, p.render);
    res.skip_build_s = std::min(res.skip_build_s, seconds_between(t0, Clock::now()));
  }
  res.transparent_bricks = map.transparent_bricks;
  res.bricks = map.transparent.size();
  RenderOptions before = s.render, exact = s.render, et = s.render;
  before.empty_space_skipping = false;  // every sum formed, as golden-float did before the skipping
  before.skip_stopped_rays = false;
  exact.early_termination = 1.0;
  et.early_termination = term;
  res.rows.push_back(time_golden("golden-float-before", all_used, p, repeats, [&] {
    return shearwarp_float(p.volume, p.fz, p.cfg.kernel, s.transfer, before, all);
  }));
  for (int th : {all, 1})
    res.rows.push_back(time_golden("golden-float", th == all ? all_used : 1, p, repeats, [&] {
      return shearwarp_float(p.volume, p.fz, p.cfg.kernel, s.transfer, exact, th, &map);
    }));
  for (int th : {all, 1})
    res.rows.push_back(time_golden("golden-float-et", th == all ? all_used : 1, p, repeats, [&] {
      return shearwarp_float(p.volume, p.fz, p.cfg.kernel, s.transfer, et, th, &map);
    }));
  res.rows.push_back(
      time_golden("golden-fixed", 1, p, repeats, [&] { return shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border); }));

  const VolpackResult raw = volpack_render(p.volume, s.transfer, s.view, VolpackPath::raw, repeats);
  Row vr;
  vr.renderer = "volpack-raw";
  vr.frame_s = raw.render_s;
  res.rows.push_back(vr);
  const VolpackResult cls = volpack_render(p.volume, s.transfer, s.view, VolpackPath::classified, repeats);
  Row vc;
  vc.renderer = "volpack-classified";
  vc.frame_s = cls.render_s;
  vc.classify_s = cls.classify_s;
  res.rows.push_back(vc);
  const VolpackResult cls_et = volpack_render(p.volume, s.transfer, s.view, VolpackPath::classified, repeats, term);
  Row ve;
  ve.renderer = "volpack-classified-et";
  ve.frame_s = cls_et.render_s;
  ve.classify_s = cls_et.classify_s;
  res.rows.push_back(ve);

  // Sanity: both render the same picture (post-classification vs VolPack: a few tens of dB).
  const Image gf = render_level(p, "golden-float", false).final_image;
  res.psnr_post_vs_volpack = compare_images(gf, raw.image).psnr_db;
  const auto fin = [&](const RenderOptions& o) {
    return warp_to_final(shearwarp_float(p.volume, p.fz, p.cfg.kernel, s.transfer, o, all, &map).baseplane, p.fz,
                         p.view.image_w, p.view.image_h);
  };
  res.et_vs_exact = compare_images(fin(et), fin(exact));
  res.volpack_et_vs_exact = compare_images(cls_et.image, cls.image);
  return res;
}

std::string fmt_ms(double s) {
  if (!(s >= 0) || !std::isfinite(s)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", s * 1e3);
  return b;
}

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

void write_json_file(const std::string& path, const json& j) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw InputError(path, "--json", "cannot write " + tmp);
    f << j.dump(2) << "\n";
    if (!f) throw InputError(path, "--json", "write failed");
  }
  std::filesystem::rename(tmp, path);
}

int cmd_golden(int repeats, const std::vector<int>& sizes, const std::string& json_path, const std::string& cmdline,
               double opacity_max, double term) {
  if (repeats < 1) throw InputError("--repeats", "repeats", "must be at least 1");
  if (opacity_max != -1 && !(opacity_max >= 0 && opacity_max <= 1))
    throw InputError("--opacity-max", "--opacity-max", "must be an opacity in [0, 1]");
  if (!(term > 0 && term <= 1)) throw InputError("--termination", "--termination", "must be an opacity in (0, 1]");
  for (int sz : sizes)
    if (sz < 8 || sz > 1024) throw InputError("--sizes", "size", "must be in 8..1024");
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::printf("ppconv_bench golden: %s\n", cmdline.c_str());
  std::printf("machine: %u hardware threads, %s\n", cores, cpu_model().c_str());
  std::printf("scene: builtin:sphere256 (sphere, radial ramp) at size^3, yaw 30, pitch 0, 256x256, lagrange2, "
              "parallel; opacity ramp 0 to %s\n",
              opacity_max >= 0 ? std::to_string(opacity_max).c_str() : "0.08 (the scene's)");
  std::printf("rows: golden-float-before forms every sum (no empty-space skipping, stopped rays too: the code before\n"
              "      the skipping); golden-float is exact (empty-space map built once, timed apart); golden-float-et and\n"
              "      volpack-classified-et stop rays at opacity %g; volpack-classified stops them at 1 (exact)\n",
              term);
  std::printf("timing: best of %d repeats of the render calls only (no volume generation or set-up);\n"
              "        golden frame = shear-warp composite + 2D warp; VolPack frame = its render call (warp "
              "included);\n"
              "        Msamples/s (golden: enabled samples composited) and Mvoxels/s (size^3) are per frame time\n",
              repeats);

  json jr;
  jr["command"] = cmdline;
  jr["hardware_threads"] = cores;
  jr["cpu"] = cpu_model();
  jr["repeats"] = repeats;
  jr["scene"] = "builtin:sphere256";
  jr["view"] = {{"yaw", 30}, {"pitch", 0}, {"image", {256, 256}}, {"kernel", "lagrange2"}, {"projection", "parallel"}};
  jr["timing"] = "best of repeats, render calls only; golden frame_s = composite_s + warp_s of the best repeat; "
                 "VolPack frame_s = vpRender*Volume (includes its warp); classify_s = vpClassifyVolume, once";
  jr["opacity_max"] = opacity_max >= 0 ? json(opacity_max) : json(0.08);
  jr["termination"] = term;
  jr["sizes"] = json::array();

  for (int sz : sizes) {
    const SizeResult r = bench_size(sz, repeats, opacity_max, term);
    const double voxels = double(sz) * sz * sz;
    std::printf("\n%d^3 (base plane %dx%d; golden-float vs VolPack image: PSNR %.1f dB, post-classification)\n", sz,
                r.base[0], r.base[1], r.psnr_post_vs_volpack);
    std::printf("  empty-space map: %.2f ms (best of %d), %llu of %llu bricks transparent\n", r.skip_build_s * 1e3, repeats,
                (unsigned long long)r.transparent_bricks, (unsigned long long)r.bricks);
    std::printf("  early termination at %g against the exact image: golden-float max_abs %.3g rmse %.3g; VolPack max_abs "
                "%.3g rmse %.3g\n",
                term, r.et_vs_exact.max_abs, r.et_vs_exact.rmse, r.volpack_et_vs_exact.max_abs, r.volpack_et_vs_exact.rmse);
    std::printf("  %-22s %7s %12s %9s %10s %12s %12s %12s\n", "renderer", "threads", "composite ms", "warp ms",
                "frame ms", "classify ms", "Msamples/s", "Mvoxels/s");
    json js;
    js["size"] = sz;
    js["base_plane"] = r.base;
    js["psnr_golden_float_post_vs_volpack_db"] = finite_or_null(r.psnr_post_vs_volpack);
    js["rows"] = json::array();
    for (const Row& row : r.rows) {
      const bool golden = row.renderer.rfind("golden", 0) == 0;
      char sps[32] = "-";
      if (golden && row.frame_s > 0) std::snprintf(sps, sizeof sps, "%.1f", row.samples / row.frame_s / 1e6);
      std::printf("  %-22s %7d %12s %9s %10s %12s %12s %12.1f\n", row.renderer.c_str(), row.threads,
                  golden ? fmt_ms(row.composite_s).c_str() : "-", golden ? fmt_ms(row.warp_s).c_str() : "-",
                  fmt_ms(row.frame_s).c_str(), row.classify_s >= 0 ? fmt_ms(row.classify_s).c_str() : "-", sps,
                  voxels / row.frame_s / 1e6);
      json jrow = {{"renderer", row.renderer}, {"threads", row.threads}, {"frame_s", finite_or_null(row.frame_s)},
                   {"voxels_per_s", voxels / row.frame_s}};
      if (golden) {
        jrow["composite_s"] = finite_or_null(row.composite_s);
        jrow["warp_s"] = finite_or_null(row.warp_s);
        jrow["samples"] = row.samples;
        jrow["samples_per_s"] = row.samples / row.frame_s;
      }
      if (row.classify_s >= 0) jrow["classify_s"] = row.classify_s;
      js["rows"].push_back(jrow);
    }
    // Time ratios: > 1 means golden-float is slower than VolPack.
    const int T = r.row("golden-float").threads;
    const double gf_all = r.row("golden-float", T).frame_s, gf_one = r.row("golden-float", 1).frame_s,
                 et_all = r.row("golden-float-et", T).frame_s, et_one = r.row("golden-float-et", 1).frame_s,
                 before = r.row("golden-float-before").frame_s, vraw = r.row("volpack-raw").frame_s,
                 vcls = r.row("volpack-classified").frame_s, vet = r.row("volpack-classified-et").frame_s;
    std::printf("  time ratio golden-float / golden-float-before:               %.2f (%d threads)\n", gf_all / before, T);
    std::printf("  time ratio golden-float / VolPack raw:                       %.2f (%d threads)  %.2f (1 thread)\n",
                gf_all / vraw, T, gf_one / vraw);
    std::printf("  time ratio golden-float / VolPack classified (exact):        %.2f (%d threads)  %.2f (1 thread)\n",
                gf_all / vcls, T, gf_one / vcls);
    std::printf("  time ratio golden-float-et / VolPack classified-et (%.2f):   %.2f (%d threads)  %.2f (1 thread)\n", term,
                et_all / vet, T, et_one / vet);
    js["skip_build_s"] = r.skip_build_s;
    js["transparent_bricks"] = r.transparent_bricks;
    js["bricks"] = r.bricks;
    js["early_termination_vs_exact"] = {{"golden_float", {{"max_abs", r.et_vs_exact.max_abs}, {"rmse", r.et_vs_exact.rmse}}},
                                        {"volpack", {{"max_abs", r.volpack_et_vs_exact.max_abs}, {"rmse", r.volpack_et_vs_exact.rmse}}}};
    js["ratios"] = {{"golden_float_all_over_before", gf_all / before},
                    {"golden_float_all_over_volpack_raw", gf_all / vraw},
                    {"golden_float_1thread_over_volpack_raw", gf_one / vraw},
                    {"golden_float_all_over_volpack_classified", gf_all / vcls},
                    {"golden_float_1thread_over_volpack_classified", gf_one / vcls},
                    {"golden_float_et_all_over_volpack_classified_et", et_all / vet},
                    {"golden_float_et_1thread_over_volpack_classified_et", et_one / vet}};
    jr["sizes"].push_back(js);
  }
  std::printf("\nVolPack is single-threaded; golden-fixed runs on 1 thread.\n");
  if (!json_path.empty()) {
    write_json_file(json_path, jr);
    std::printf("report: %s\n", json_path.c_str());
  }
  return 0;
}

Image truncate_to_8_bits(Image im) {
  for (auto& px : im.px)
    for (auto& c : px) c = std::floor(c * 255.0f) / 255.0f;
  return im;
}

int cmd_volpack_compare(const std::string& out, const std::string& scene_arg, const std::vector<std::string>& sets) {
  std::vector<std::string> post_sets = sets, pre_sets = sets;
  for (const char* s : {"render.classification=post", "render.opacity_correction=false", "render.opacity_bits=0"})
    post_sets.push_back(s);
  for (const char* s : {"render.classification=pre", "render.opacity_correction=true", "render.opacity_bits=8"})
    pre_sets.push_back(s);
  const Prepared post = prepare(load_scene(scene_arg, post_sets));
  const Prepared pre = prepare(load_scene(scene_arg, pre_sets));
  if (post.view.perspective)
    throw InputError(post.source, "view.projection", "VolPack renders parallel views only");
  if (post.volume.bits != 8)
    throw InputError(post.source, "volume.type", "VolPack needs an 8-bit volume");

  const VolpackResult vp = volpack_render(post.volume, post.transfer, post.view, VolpackPath::raw);
  const RenderRun rpost = render_level(post, "golden-float", false);
  const RenderRun rpre = render_level(pre, "golden-float", false);

  std::filesystem::create_directories(out);
  const auto path = [&](const char* n) { return (std::filesystem::path(out) / n).string(); };
  write_exr(vp.image, path("volpack.exr"));
  write_exr(rpost.final_image, path("ppconv-post.exr"));
  write_exr(rpre.final_image, path("ppconv-pre.exr"));
  write_png(vp.image, path("volpack.png"));
  write_png(rpost.final_image, path("ppconv-post.png"));
  write_png(rpre.final_image, path("ppconv-pre.png"));

  const auto& v = post.view;
  std::printf("scene    %s  (yaw %g, pitch %g, %dx%d, kernel %s, principal axis %c%s)\n", post.source.c_str(),
              v.yaw, v.pitch, v.image_w, v.image_h, to_string(post.cfg.kernel.kind), "xyz"[post.fz.axis_k],
              post.fz.mirror_k ? ", mirrored" : "");
  const auto line = [](const char* what, const ImageError& e) {
    std::printf("%-56s PSNR %7.2f dB  rmse %.3g  max_abs %.3g\n", what, e.psnr_db, e.rmse, e.max_abs);
  };
  line("VolPack vs golden-float post-classification", compare_images(vp.image, rpost.final_image));
  line("VolPack vs golden-float VolPack-matching (pre)", compare_images(vp.image, rpre.final_image));
  line("VolPack vs golden-float pre, truncated to 8 bits", compare_images(vp.image, truncate_to_8_bits(rpre.final_image)));
  std::printf("outputs  %s/{volpack,ppconv-post,ppconv-pre}.{exr,png}\n", out.c_str());
  std::printf("(the EXR files hold half floats: PSNRs computed from them differ slightly from these)\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string cmdline;
  for (int i = 0; i < argc; ++i) cmdline += (i ? " " : "") + std::string(argv[i]);

  // `golden` is the default subcommand.
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || (args[0].rfind("-", 0) == 0 && args[0] != "-h" && args[0] != "--help"))
    args.insert(args.begin(), "golden");
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments reversed

  CLI::App app{"ppconv_bench: golden-model speed against VolPack, and a VolPack image comparison", "ppconv_bench"};
  app.require_subcommand(1);

  auto* golden = app.add_subcommand("golden", "frame times of golden-float, golden-fixed and VolPack (the default)");
  int repeats = 5;
  std::vector<int> sizes = {128, 256};
  std::string json_path;
  golden->add_option("--repeats", repeats, "best of N repeats")->capture_default_str();
  golden->add_option("--sizes", sizes, "cube sides of the sphere volume")->delimiter(',')->capture_default_str();
  golden->add_option("--json", json_path, "also write a JSON report to FILE");
  double opacity_max = -1, term = 0.95;
  golden->add_option("--opacity-max", opacity_max, "the opacity ramp's top, 0 at 0 to this at 255 (default: the scene's, 0.08)");
  golden->add_option("--termination", term, "the early ray termination's opacity, golden-float's and VolPack's")
      ->capture_default_str();

  auto* cmp = app.add_subcommand("volpack-compare", "render a scene with VolPack and golden-float; write EXRs, "
                                                    "print PSNRs");
  std::string out = "out/volpack-compare", scene = "builtin:brainsmall";
  std::vector<std::string> sets;
  cmp->add_option("--out", out, "output folder (created if missing)")->capture_default_str();
  cmp->add_option("--scene", scene, "scene file (TOML) or builtin:NAME; 8-bit volume, parallel view")
      ->capture_default_str();
  cmp->add_option("--set", sets, "override a scene key: section.key=value (repeatable)");

  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*golden) return cmd_golden(repeats, sizes, json_path, cmdline, opacity_max, term);
    if (*cmp) return cmd_volpack_compare(out, scene, sets);
  } catch (const InputError& e) {
    std::fprintf(stderr, "ppconv_bench: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ppconv_bench: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
