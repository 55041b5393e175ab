#include "frontend/estimate.h"

#include <algorithm>
#include <cmath>

#include "driver/driver.h"
#include "golden/error.h"
#include "levels/levels.h"
#include "levels/rtl_select.h"
#include "modules/core_timing.h"
#include "modules/register_file.h"

namespace ppconv {

namespace {

// The time and memory models' constants, fitted to this machine's measurements (2 shared cores,
// 2026-12-19): per-voxel and per-cycle costs of each level, from the result.json (wall_s,
// max_rss_bytes) of the runs of regress/cosim.toml (16^3-64^3, N_p 1-16, transparent-deep) and a
// 256^3 cycle-level frame (fig11a: 4.2 M cycles, 6.9 s of CPU, 226 MB). They order runs by cost
// and size time limits; they are not promises (a loaded machine takes longer).
constexpr double kStartS = 0.2;                 // the process, the scene, the warp to the final image
constexpr double kFloatPerVoxelS = 30e-9;       // golden-float (the comparison every render makes)
constexpr double kFixedPerVoxelS = 120e-9;      // golden-fixed (the cross-check's reference)
constexpr double kRayPerSampleS = 40e-9;        // the ray caster, per sample along a ray
constexpr double kTlmPerCycleS = 20e-9;         // the tlm level, per annotated cycle
constexpr double kTlmPerVoxelS = 60e-9;         //   and per voxel (its convolution block)
constexpr double kElaborateS = 0.05;            // SystemC's elaboration
constexpr double kCyclePerCycleS = 0.35e-6;     // the cycle level: per cycle ...
constexpr double kCyclePerPipeCycleS = 0.22e-6; //   ... and per pipeline-cycle
constexpr double kRtlPerCycleS = 1.2e-6;        // the verilated core, per cycle ...
constexpr double kRtlPerPipeCycleS = 0.5e-6;    //   ... and per pipeline-cycle (the cycle core beside it when --lockstep)
constexpr double kBaseRss = 14e6;               // the process before the volume
constexpr double kVolumeCopies = 6;             // the golden renderers' working copies of the volume
constexpr double kElementBytes = 24;            // a delay line's element (the cycle level's struct)

long frame_cycles(const Prepared& p, const hw::CoreParams& params) {
  const FrameProgram prog = program_scene(p, params);
  hw::RegisterFile regs(params);
  for (const auto& [addr, value] : prog.writes) regs.write(addr, value);
  // the register writes (one a cycle), the cycle that raises frame_start_i, the stream
  return long(prog.writes.size()) + 1 + hw::stream_cycles(params, regs);
}

}  // namespace

nlohmann::json Estimate::to_json() const {
  nlohmann::json j = {{"level", level},
                      {"cycles", cycles ? nlohmann::json(*cycles) : nlohmann::json(nullptr)},
                      {"voxels", voxels},
                      {"time_s", time_s},
                      {"memory_bytes", memory_bytes}};
  if (!rtl_configuration.empty()) j["rtl_configuration"] = rtl_configuration;
  return j;
}

Estimate estimate_run(const Prepared& p, const std::string& level) {
  bool known = false;
  for (const auto& l : available_levels()) known |= l == level;
  if (!known) throw InputError("--level", "level", "unknown or unavailable level '" + level + "'");
  Estimate e;
  e.level = level;
  // a view in parts: each part a frame (its voxels and cycles), the largest base plane
  const PartFrames parts = part_frames(p);
  const std::vector<const Prepared*>& frames = parts.frames;
  e.voxels = 0;
  double base_px = 0;
  int base_side = 1;
  for (const Prepared* f : frames) {
    e.voxels += p.cfg.frame_voxels(f->fz);
    base_px = std::max(base_px, double(f->fz.base_w) * double(f->fz.base_h));
    base_side = std::max({base_side, f->fz.base_w, f->fz.base_h});
  }
  const double vox = double(e.voxels);
  const double Np = p.cfg.Np;
  const double image_px = double(p.view.image_w) * double(p.view.image_h);
  const double vol_bytes = double(p.volume.data.size()) * sizeof(uint16_t);
  double t = kStartS + kFloatPerVoxelS * vox;  // every render compares with golden-float
  // golden-float's and golden-fixed's base planes (4 floats or accumulators a pixel), the images
  double mem = kBaseRss + kVolumeCopies * vol_bytes + 2 * base_px * 16 + 3 * image_px * 16;
  hw::CoreParams params = p.cfg.core;
  if (level == "rtl") {
    const RtlChoice ch = select_rtl_config(frames, base_side, false);
    params = ch.params;
    e.rtl_configuration = ch.config->name;
  }
  if (level == "golden-fixed") t += kFixedPerVoxelS * vox;
  if (level == "raycast") {
    const int n = std::max({p.volume.dims[0], p.volume.dims[1], p.volume.dims[2]});
    t += kRayPerSampleS * image_px * n * std::max(1, p.render.raycast_supersample * p.render.raycast_supersample);
    mem += vol_bytes * (p.render.raycast_mipmap ? 0.15 : 0);
  }
  if (level == "tlm" || level == "cycle" || level == "rtl") {
    e.cycles = 0;
    for (const Prepared* f : frames) *e.cycles += frame_cycles(*f, params);
    const double cyc = double(*e.cycles);
    t += kFixedPerVoxelS * vox + kElaborateS;  // the cross-check's golden-fixed
    const double bank_bytes = double(p.cfg.layout.bank_words()) * Np * sizeof(uint16_t);
    mem += bank_bytes * 2;  // the banks, and the words the host loads them from
    if (level == "tlm") {
      t += kTlmPerCycleS * cyc + kTlmPerVoxelS * vox;
      mem += base_px * 16 + double(p.cfg.M) * double(params.V_max) * double(params.V_max) * 8;  // its slice buffers
    } else {
      const double lines = Np * std::max(0, p.cfg.M - 1) *
                           double(params.j_delay_capacity + params.k_delay_capacity + params.left_folding_capacity);
      mem += base_px * 16 + lines * kElementBytes * (level == "rtl" ? 0.25 : 1.0);
      t += level == "cycle" ? kCyclePerCycleS * cyc + kCyclePerPipeCycleS * Np * cyc
                            : kRtlPerCycleS * cyc + kRtlPerPipeCycleS * Np * cyc;
    }
  }
  e.time_s = t;
  e.memory_bytes = uint64_t(std::llround(mem));
  return e;
}

}  // namespace ppconv
