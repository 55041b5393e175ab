// ppconv — the level runners behind one call: golden-float, golden-fixed, raycast, tlm, cycle.
// A SystemC level elaborates once per process: run at most one of tlm and cycle per process.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "golden/image.h"
#include "levels/cycle_level.h"
#include "levels/job.h"

namespace ppconv {

// The levels this build renders, in the model's order.
const std::vector<std::string>& available_levels();

struct RenderRun {
  std::string level;
  std::optional<long> cycles;          // simulated cycles (tlm, cycle, rtl)
  nlohmann::json extra = nlohmann::json::object();  // level-specific report fields (merged)
  std::optional<std::string> failure;  // a cross-check mismatch: the run failed
  Image baseplane, final_image;  // (a view of several parts: baseplane is their mosaic)
  std::vector<Image> part_baseplanes;  // a view of several parts: each part's base plane
  uint64_t samples = 0;
  double wall_s = 0;
  std::optional<ImageError> vs_float;  // final image against golden-float's
};

struct LevelOptions {
  bool compare = false;  // also render golden-float and fill vs_float
  int threads = 0;       // the golden levels' threads; 0: all cores
  CycleOptions cycle;    // the cycle level's (waves, progress)
};

// Renders at `level` (one of available_levels()); throws InputError for an unknown one.
RenderRun render_level(const Prepared& p, const std::string& level, const LevelOptions& opt = {});
inline RenderRun render_level(const Prepared& p, const std::string& level, bool compare, int threads = 0) {
  LevelOptions o;
  o.compare = compare;
  o.threads = threads;
  return render_level(p, level, o);
}

uint64_t peak_rss_bytes();

// The report's "parts" of a view of several parts: each part's axis, order, slices, base plane.
nlohmann::json parts_report(const Prepared& p);

}  // namespace ppconv
