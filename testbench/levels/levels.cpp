#include "levels/levels.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>

#include "golden/error.h"
#include "golden/shearwarp.h"
#include "golden/skip.h"
#include "levels/tlm_level.h"

namespace ppconv {

const std::vector<std::string>& available_levels() {
  static const std::vector<std::string> levels = {"golden-float", "golden-fixed", "raycast", "tlm", "cycle", "rtl"};
  return levels;
}

PartFrames part_frames(const Prepared& p) {
  PartFrames out;
  for (size_t n = 1; n < p.parts.size(); ++n) {
    Prepared q;
    q.source = p.source;
    q.description = p.description;
    q.volume.dims = p.volume.dims;
    q.volume.bits = p.volume.bits;
    q.transfer = p.transfer;
    q.view = p.view;
    q.render = p.render;
    q.fz = p.parts[n];
    q.cfg = p.cfg;
    out.rest.push_back(std::move(q));
  }
  out.frames.push_back(&p);
  for (const Prepared& q : out.rest) out.frames.push_back(&q);
  return out;
}

nlohmann::json parts_report(const Prepared& p) {
  nlohmann::json parts = nlohmann::json::array();
  for (const Factorization& f : p.parts)
    parts.push_back({{"principal_axis", std::string(1, "xyz"[f.axis_k])},
                     {"mirrored", f.mirror_k},
                     {"first_slice", f.k_first},
                     {"slices", f.Nk - f.k_first},
                     {"sigma_max", f.sigma_max()},
                     {"baseplane", {f.base_w, f.base_h}},
                     {"frame_voxels", p.cfg.frame_voxels(f)}});
  return parts;
}

namespace {

// golden-float of every part of the view (the empty-space map built once for the frame)
ShearWarpResult golden_float_parts(const Prepared& p, const RenderOptions& ro, int threads, const SkipMap* skip,
                                   std::vector<Image>* bases) {
  ShearWarpResult total;
  for (const Factorization& f : p.parts) {
    auto res = shearwarp_float(p.volume, f, p.cfg.kernel, p.transfer, ro, threads, skip);
    total.samples += res.samples;
    total.sums += res.sums;
    bases->push_back(std::move(res.baseplane));
  }
  return total;
}

}  // namespace

RenderRun render_level(const Prepared& p, const std::string& level, const LevelOptions& opt) {
  RenderRun r;
  const int threads = opt.threads;
  const auto t0 = std::chrono::steady_clock::now();
  if (p.multi_part() && level == "golden-float") {
    SkipMap skip;
    if (p.render.empty_space_skipping)
      skip = SkipMap::build(MinMaxBricks::build(p.volume, threads), p.volume, p.transfer, p.cfg.kernel, p.render, threads);
    const auto res = golden_float_parts(p, p.render, threads, p.render.empty_space_skipping ? &skip : nullptr,
                                        &r.part_baseplanes);
    r.samples = res.samples;
    r.extra["golden_float"] = {{"empty_space_skipping", p.render.empty_space_skipping},
                               {"early_termination", p.render.early_termination},
                               {"exact", p.render.early_termination >= 1.0},
                               {"sums", res.sums}};
  } else if (p.multi_part() && level == "golden-fixed") {
    for (const Factorization& f : p.parts) {
      auto res = shearwarp_fixed(p.volume, f, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border);
      r.samples += res.samples;
      r.part_baseplanes.push_back(std::move(res.baseplane));
    }
  } else if (level == "golden-float") {
    // the empty-space map, built once for the frame (its time is part of wall_s)
    SkipMap skip;
    double skip_s = 0;
    if (p.render.empty_space_skipping) {
      skip = SkipMap::build(MinMaxBricks::build(p.volume, threads), p.volume, p.transfer, p.cfg.kernel, p.render, threads);
      skip_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    auto res = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, p.render, threads,
                               p.render.empty_space_skipping ? &skip : nullptr);
    r.baseplane = std::move(res.baseplane);
    r.samples = res.samples;
    r.extra["golden_float"] = {
        {"empty_space_skipping", p.render.empty_space_skipping},
        {"bricks", skip.transparent.size()},
        {"transparent_bricks", skip.transparent_bricks},
        {"skip_build_s", skip_s},
        {"early_termination", p.render.early_termination},
        {"exact", p.render.early_termination >= 1.0},
        {"sums", res.sums},
    };
  } else if (level == "golden-fixed") {
    auto res = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border);
    r.baseplane = std::move(res.baseplane);
    r.samples = res.samples;
  } else if (level == "raycast") {
    r.final_image = raycast(p.volume, p.fz, p.transfer, p.render, p.view.image_w, p.view.image_h, &r.samples, threads);
  } else if (level == "tlm") {
    TlmOptions t;
    t.fault = opt.cycle.fault;
    t.progress = opt.cycle.progress;
    r = tlm_render_run(p, t);
  } else if (level == "cycle") {
    CycleOptions c = opt.cycle;
    c.core = "cycle";
    r = cycle_render_run(p, c);
  } else if (level == "rtl") {
    CycleOptions c = opt.cycle;
    c.core = "rtl";
    r = cycle_render_run(p, c);
  } else {
    throw InputError("--level", "level", "unknown or unavailable level '" + level + "'");
  }
  r.level = level;
  if (p.multi_part()) r.extra["parts"] = parts_report(p);
  if (!r.part_baseplanes.empty()) {
    // a view of several parts: each warped, every pixel from the part that owns its ray
    if (r.final_image.width == 0)
      r.final_image = warp_parts_to_final(r.part_baseplanes, p.parts, p.view.image_w, p.view.image_h);
    r.baseplane = baseplane_mosaic(r.part_baseplanes);
  }
  if (r.final_image.width == 0) r.final_image = warp_to_final(r.baseplane, p.fz, p.view.image_w, p.view.image_h);
  if (r.wall_s == 0) r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (opt.compare) {
    // against the exact golden-float image (no early ray termination)
    RenderOptions exact = p.render;
    exact.early_termination = 1.0;
    if (level == "golden-float" && p.render.early_termination >= 1.0) {
      r.vs_float = compare_images(r.final_image, r.final_image);
    } else if (p.multi_part()) {
      std::vector<Image> bases;
      golden_float_parts(p, exact, threads, nullptr, &bases);
      r.vs_float = compare_images(r.final_image, warp_parts_to_final(bases, p.parts, p.view.image_w, p.view.image_h));
    } else {
      auto ref = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, exact, threads);
      r.vs_float = compare_images(r.final_image, warp_to_final(ref.baseplane, p.fz, p.view.image_w, p.view.image_h));
    }
  }
  return r;
}

uint64_t peak_rss_bytes() {
  // VmHWM: this process image's own high-water mark. getrusage's ru_maxrss carries the parent's
  // across a vfork-and-exec (posix_spawn), so a child started by a large process (ppconv bench)
  // would report the parent's peak.
  if (FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    unsigned long long kb = 0;
    bool found = false;
    while (std::fgets(line, sizeof line, f))
      if (std::sscanf(line, "VmHWM: %llu kB", &kb) == 1) {
        found = true;
        break;
      }
    std::fclose(f);
    if (found) return uint64_t(kb) * 1024;
  }
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return uint64_t(ru.ru_maxrss) * 1024;
}

}  // namespace ppconv
