#include "levels/levels.h"

#include <sys/resource.h>

#include <chrono>

#include "golden/error.h"
#include "golden/shearwarp.h"
#include "levels/tlm_level.h"

namespace ppconv {

const std::vector<std::string>& available_levels() {
  static const std::vector<std::string> levels = {"golden-float", "golden-fixed", "raycast", "tlm", "cycle", "rtl"};
  return levels;
}

RenderRun render_level(const Prepared& p, const std::string& level, const LevelOptions& opt) {
  RenderRun r;
  const int threads = opt.threads;
  const auto t0 = std::chrono::steady_clock::now();
  if (level == "golden-float") {
    auto res = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, p.render, threads);
    r.baseplane = std::move(res.baseplane);
    r.samples = res.samples;
  } else if (level == "golden-fixed") {
    auto res = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border);
    r.baseplane = std::move(res.baseplane);
    r.samples = res.samples;
  } else if (level == "raycast") {
    r.final_image = raycast(p.volume, p.fz, p.transfer, p.render, p.view.image_w, p.view.image_h, &r.samples, threads);
  } else if (level == "tlm") {
    TlmOptions t;
    t.fault = opt.cycle.fault;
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
  if (r.final_image.width == 0) r.final_image = warp_to_final(r.baseplane, p.fz, p.view.image_w, p.view.image_h);
  if (r.wall_s == 0) r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (opt.compare) {
    if (level == "golden-float") {
      r.vs_float = compare_images(r.final_image, r.final_image);
    } else {
      auto ref = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, p.render, threads);
      r.vs_float = compare_images(r.final_image, warp_to_final(ref.baseplane, p.fz, p.view.image_w, p.view.image_h));
    }
  }
  return r;
}

uint64_t peak_rss_bytes() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return uint64_t(ru.ru_maxrss) * 1024;
}

}  // namespace ppconv
