// golden-fixed's output for every built-in scene, pinned by hash in vectors/golden-fixed/ (the
// base plane's bits and the sample count), so that a change to the reference is seen: a change
// needs the explicit update command (scripts/update-golden.sh, which reruns this test with
// PPCONV_UPDATE_GOLDEN=1) and a line in the commit saying why.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>

#include "frontend/render.h"
#include "levels/levels.h"
#include "golden/shearwarp.h"
#include "support/atomic_file.h"

using namespace ppconv;
using nlohmann::json;

namespace {

uint64_t image_hash(const Image& img) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the floats' bits
  for (const auto& px : img.px)
    for (float f : px) {
      uint32_t u;
      std::memcpy(&u, &f, 4);
      h = (h ^ u) * 1099511628211ull;
    }
  return h;
}

const std::string kFile = std::string(PPCONV_SOURCE_DIR) + "/vectors/golden-fixed/expected.json";

std::string hash_hex(const Image& img) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)image_hash(img));
  return hex;
}

// Writes `got` to `file` under PPCONV_UPDATE_GOLDEN; otherwise expects every entry of `got` as
// `file` pins it, and as many. (`model`, `prefix`: the messages' words for the model and its keys)
void check_pinned(const std::string& file, const json& got, const std::string& model, const std::string& prefix) {
  if (std::getenv("PPCONV_UPDATE_GOLDEN")) {
    write_text_atomic(file, got.dump(1) + "\n");
    std::cout << "updated " << file << "\n";
    return;
  }
  std::ifstream in(file);
  ASSERT_TRUE(in) << file << " is missing: scripts/update-golden.sh writes it";
  const json want = json::parse(in);
  for (const auto& [key, g] : got.items()) {
    ASSERT_TRUE(want.contains(key)) << prefix << key << " is not pinned (scripts/update-golden.sh)";
    EXPECT_EQ(g, want[key]) << model << "'s image of " << prefix << key
                            << " changed; if that is intended, run scripts/update-golden.sh and say why in the commit";
  }
  EXPECT_EQ(got.size(), want.size()) << "a pinned entry is no longer rendered";
}

}  // namespace

TEST(PinnedGolden, GoldenFixedOfEveryBuiltinSceneIsItsPinnedHash) {
  json got = json::object();
  for (const auto& b : builtin_scenes()) {
    const Prepared p = prepare(load_scene(std::string("builtin:") + b.name));
    // (a view in parts: their base planes side by side, the samples of all)
    const RenderRun r = render_level(p, "golden-fixed");
    got[b.name] = {{"hash", hash_hex(r.baseplane)}, {"samples", r.samples},
                   {"baseplane", {r.baseplane.width, r.baseplane.height}}};
  }
  check_pinned(kFile, got, "golden-fixed", "builtin:");
}

// golden-float's images pinned the same way (vectors/golden-float/expected.json): its speed work
// keeps every bit, and this is what shows it. The variants cover its code paths: post-classified
// with and without the empty-space skipping, with early termination, the pre-classified path, the
// opacity correction (the scalar compositing), a view in parts, and kernels along k (box, aa-).
TEST(PinnedGolden, GoldenFloatOfItsCodePathsIsItsPinnedHash) {
  const std::string file = std::string(PPCONV_SOURCE_DIR) + "/vectors/golden-float/expected.json";
  const std::vector<std::pair<std::string, std::vector<std::string>>> variants = {
      {"builtin:sphere256", {"volume.size=64"}},
      {"builtin:sphere256", {"volume.size=64", "render.empty_space_skipping=false"}},
      {"builtin:sphere256", {"volume.size=64", "transfer.opacity=[[0,0.0],[255,1.0]]", "render.early_termination=0.95"}},
      {"builtin:brainsmall", {"render.classification=pre", "render.opacity_bits=8"}},
      {"builtin:brainsmall", {"render.opacity_correction=true"}},
      {"builtin:demo", {"volume.size=48"}},
      {"builtin:fig11c", {"volume.size=32"}},
      {"builtin:extreme-perspective", {}},
  };
  json got = json::object();
  for (const auto& [scene, sets] : variants) {
    std::string key = scene;
    for (const auto& x : sets) key += " " + x;
    const Prepared p = prepare(load_scene(scene, sets));
    const RenderRun r = render_level(p, "golden-float");
    got[key] = {{"hash", hash_hex(r.baseplane)}, {"samples", r.samples}};
  }
  check_pinned(file, got, "golden-float", "");
}
