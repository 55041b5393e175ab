// ppconv — what the architecture tests share: a cycle-level run in a child process of its own
// (SystemC elaborates once per process), its outcome as JSON, and the frame's program.
#pragma once
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/driver.h"
#include "frontend/render.h"
#include "levels/cycle_level.h"
#include "levels/child.h"
#include "levels/tables.h"
#include "modules/core_timing.h"
#include "modules/register_file.h"

namespace ppconv::test {

inline std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The frame's register writes from the driver, and the register file they give.
inline FrameProgram program_of(const Prepared& p, hw::Fault fault = hw::FAULT_NONE) {
  return program_scene(p, p.cfg.core, fault);
}
inline void apply(const FrameProgram& prog, hw::RegisterFile& regs) {
  for (const auto& [a, d] : prog.writes) regs.write(a, d);
}

// FNV-1a over an image's bits.
inline uint64_t image_hash(const Image& img) {
  uint64_t h = 1469598103934665603ull;
  for (const auto& px : img.px)
    for (float f : px) {
      uint32_t u;
      std::memcpy(&u, &f, 4);
      h = (h ^ u) * 1099511628211ull;
    }
  return h;
}

// One cycle-level run of a scene (with --set overrides), cross-checked, in a child.
inline nlohmann::json cycle_run(const std::string& scene, const std::vector<std::string>& sets, CycleOptions o = {},
                                const std::function<void(Prepared&)>& adjust = {}) {
  return in_child([&] {
    Prepared p = prepare(load_scene(scene, sets));
    if (adjust) adjust(p);
    const CycleResult r = run_cycle_level(p, o);
    const CycleFrame& f = r.frame();
    // the named sums of core_timing.h, from the frame's registers
    const FrameProgram prog = program_of(p, o.fault);
    hw::RegisterFile regs(p.cfg.core);
    apply(prog, regs);
    return nlohmann::json{{"mismatch", r.mismatch},
                          {"message", r.first_mismatch},
                          {"cycles", f.cycles},
                          {"register_write_cycles", f.register_write_cycles},
                          {"stream_cycles", f.stream_cycles},
                          {"reads", f.read_cycles},
                          {"latency", f.latency},
                          {"voxels", f.voxels},
                          {"Np", p.cfg.Np},
                          {"writes", prog.writes.size()},
                          {"stream_formula", hw::stream_cycles(p.cfg.core, regs)},
                          {"samples", f.samples},
                          {"hash", image_hash(f.baseplane)},
                          {"golden_samples", f.golden_samples},
                          {"golden_hash", image_hash(f.golden_baseplane)},
                          {"errors", r.sc_errors},
                          {"warnings", r.sc_warnings},
                          {"sim_s", r.sim_s}};
  });
}

}  // namespace ppconv::test
