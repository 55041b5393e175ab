// ppconv — what the extremes suites share (test_extremes.cpp, test_extremes_slow.cpp): golden-fixed
// against the exact model of its own schedule within the bounds the format analysis derives
// (golden/fixed_error.h: per sample and per base-plane pixel), and the hardware levels bit-exact
// with golden-fixed.
#pragma once
#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "arch_common.h"
#include "frontend/fixed_sweep.h"
#include "frontend/scene.h"
#include "levels/tlm_level.h"

namespace ppconv::test {

inline Prepared prepared(const std::string& scene, const std::vector<std::string>& sets) {
  return prepare(load_scene(scene, sets));
}

inline FixedError fixed_error(const Prepared& p) { return measure_fixed_error(p, p.cfg); }

// golden-fixed within its bounds: every sample (|s - s*| <= E_s) and every base-plane channel.
inline void expect_within_bounds(const FixedError& e, const std::string& what) {
  EXPECT_GT(e.samples, 0u) << what;
  EXPECT_LE(e.sample_err, e.sb.s) << what << ": a sample outside its bound";
  EXPECT_EQ(e.over, 0u) << what << ": base-plane channels above their bound";
  std::cout << what << ": " << e.samples << " samples, max |s - s*| " << e.sample_err << " (bound " << e.sb.s
            << "), base plane max " << e.bp_err << " (bound " << e.bp_bound << ", worst pixel at "
            << e.worst_pixel_ratio << " of its bound)\n";
}

// The tlm level on the scene, cross-checked bit for bit against golden-fixed (in a child: SystemC
// elaborates once per process).
inline nlohmann::json tlm_run(const std::string& scene, const std::vector<std::string>& sets) {
  return in_child([&] {
    const Prepared p = prepared(scene, sets);
    const RenderRun r = tlm_render_run(p);
    return nlohmann::json{{"failure", r.failure ? *r.failure : ""},
                          {"samples", r.samples},
                          {"cycles", r.cycles ? *r.cycles : -1},
                          {"hash", image_hash(r.baseplane)}};
  });
}

inline void expect_tlm_bit_exact(const std::string& scene, const std::vector<std::string>& sets,
                                 const std::string& what) {
  const nlohmann::json t = tlm_run(scene, sets);
  EXPECT_EQ(t["failure"], "") << what << " (tlm)";
  EXPECT_GT(t["samples"].get<uint64_t>(), 0u) << what;
  // and its base plane is golden-fixed's
  const Prepared p = prepared(scene, sets);
  EXPECT_EQ(t["hash"].get<uint64_t>(), image_hash(fixed_error(p).baseplane)) << what << " (tlm base plane)";
  std::cout << what << " (tlm): " << t["samples"] << " samples bit-exact, " << t["cycles"] << " cycles\n";
}

inline void expect_cycle_bit_exact(const std::string& scene, const std::vector<std::string>& sets,
                                   const std::string& what) {
  const nlohmann::json o = cycle_run(scene, sets);
  EXPECT_FALSE(o["mismatch"].get<bool>()) << what << " (cycle): " << o["message"];
  EXPECT_GT(o["samples"].get<uint64_t>(), 0u) << what;
  EXPECT_EQ(o["hash"], o["golden_hash"]) << what << " (cycle base plane)";
  std::cout << what << " (cycle): " << o["samples"] << " samples bit-exact, " << o["cycles"] << " cycles\n";
}

}  // namespace ppconv::test
