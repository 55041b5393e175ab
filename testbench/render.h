// ppconv — the front door every model level shares: scene -> elaborated configuration ->
// render at a level -> outputs (final.exr, baseplane.exr, final.png, report.json).
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "golden/image.h"
#include "golden/shearwarp.h"
#include "scene/config.h"
#include "scene/scene.h"

namespace ppconv {

// The levels this build renders, in the SPEC's order; later levels add themselves here.
const std::vector<std::string>& available_levels();

struct Prepared {
  Scene scene;
  Volume volume;
  Factorization fz;
  Config cfg;
};

// Loads the volume, factorises the view, elaborates M (equation 2 for the aa- kernels) and the
// configuration. Throws InputError for bad input.
Prepared prepare(const Scene& scene);

struct RenderRun {
  std::string level;
  std::optional<long> cycles;          // simulated cycles (tlm, cycle, rtl)
  nlohmann::json extra = nlohmann::json::object();  // level-specific report fields (merged)
  std::optional<std::string> failure;  // a cross-check mismatch: the run failed
  Image baseplane, final_image;
  uint64_t samples = 0;
  double wall_s = 0;
  std::optional<ImageError> vs_float;  // final image against golden-float's
};

// Levels beyond the golden ones register themselves (the SystemC levels, from ppconv_arch).
using LevelFn = std::function<RenderRun(const Prepared&)>;
void register_level(const std::string& name, LevelFn fn);

// Renders at `level` (one of available_levels()). compare: also render golden-float and fill
// vs_float. threads = 0: all cores (the golden levels).
RenderRun render_level(const Prepared& p, const std::string& level, bool compare, int threads = 0);

nlohmann::json make_report(const Prepared& p, const RenderRun& r);
uint64_t peak_rss_bytes();

// Writes the four outputs to dir (created if missing), each atomically.
void write_outputs(const Prepared& p, const RenderRun& r, const std::string& dir);

}  // namespace ppconv
