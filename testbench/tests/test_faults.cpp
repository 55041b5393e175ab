// The regression can fail: every fault of the catalogue (modules/register_map.h), injected into
// the model under test through its FAULT register, makes the cross-check against golden-fixed
// fail, at the cycle level and, for the faults whose block it has, at the tlm level; golden-fixed,
// which never sees the fault, renders the frame exactly as in a clean run.
#include <gtest/gtest.h>

#include <iostream>
#include <map>

#include "arch_common.h"
#include "golden/error.h"
#include "levels/tlm_level.h"

using namespace ppconv;
using namespace ppconv::test;
using nlohmann::json;

namespace {

// A scene that shows every fault: lagrange3 (phase-dependent weights, two taps of each group, a
// fold and a row wrap at N_p = 4), perspective (disabled slots, varying phases), partial opacity.
const std::vector<std::string> kScene = {"volume.name=blobs", "volume.size=16", "kernel.name=lagrange3",
                                         "view.projection=perspective", "view.yaw=25", "view.pitch=10",
                                         "view.distance=3"};
// The stage registers' saturation is reached only when they are narrower than the overshoot of
// lagrange3 needs: a checkerboard of 0 and 255 with stage_bits = voxel_bits + G + 1.
const std::vector<std::string> kSaturating = {"format.stage_bits=13"};

std::pair<std::string, std::vector<std::string>> scene_for(hw::Fault f) {
  if (f == hw::FAULT_SATURATION_OFF) return {"builtin:saturated", kSaturating};
  return {"builtin:sphere256", kScene};
}

}  // namespace

TEST(Faults, TheCleanDesignPassesTheScenes) {
  for (hw::Fault f : {hw::FAULT_NONE, hw::FAULT_SATURATION_OFF}) {
    const auto [scene, sets] = scene_for(f);
    const json o = cycle_run(scene, sets);
    EXPECT_FALSE(o["mismatch"].get<bool>()) << scene << ": " << o["message"];
  }
}

TEST(Faults, EveryFaultFailsTheCycleLevelsCrossCheckAndLeavesGoldenFixedAlone) {
  std::map<std::string, json> clean;
  for (const auto& info : hw::fault_catalogue()) {
    const auto [scene, sets] = scene_for(info.fault);
    const std::string key = scene + json(sets).dump();
    if (!clean.count(key)) clean[key] = cycle_run(scene, sets);
    CycleOptions o;
    o.fault = info.fault;
    const json r = cycle_run(scene, sets, o);
    EXPECT_TRUE(r["mismatch"].get<bool>()) << info.name << " went unnoticed";
    EXPECT_EQ(r["golden_hash"], clean[key]["golden_hash"]) << info.name << ": golden-fixed's image changed";
    EXPECT_EQ(r["golden_samples"], clean[key]["golden_samples"]) << info.name;
    std::cout << info.name << ": " << r["message"].get<std::string>() << "\n";
  }
}

TEST(Faults, EveryFaultOfTheTlmLevelsBlocksFailsItsCrossCheck) {
  for (const auto& info : hw::fault_catalogue()) {
    if (!info.tlm) continue;
    const auto [scene, sets] = scene_for(info.fault);
    const json r = in_child([&, scene = scene, sets = sets] {
      const Prepared p = prepare(load_scene(scene, sets));
      TlmOptions o;
      o.fault = info.fault;
      const RenderRun run = tlm_render_run(p, o);
      return json{{"failure", run.failure ? *run.failure : ""}};
    });
    EXPECT_NE(r["failure"], "") << info.name << " went unnoticed at the tlm level";
    std::cout << info.name << " (tlm): " << r["failure"].get<std::string>() << "\n";
  }
}

TEST(Faults, TheTlmLevelRefusesAFaultOfABlockItDoesNotHave) {
  const json r = in_child([] {
    const Prepared p = prepare(load_scene("builtin:sphere256", kScene));
    TlmOptions o;
    o.fault = hw::FAULT_J_DELAY_LONG;
    try {
      run_tlm_level(p, o);
    } catch (const InputError& e) {
      return json{{"message", e.what()}};
    }
    return json{{"message", ""}};
  });
  EXPECT_NE(r["message"].get<std::string>().find("j-delay+1"), std::string::npos) << r["message"];
}
