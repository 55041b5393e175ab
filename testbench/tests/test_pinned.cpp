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

}  // namespace

TEST(PinnedGolden, GoldenFixedOfEveryBuiltinSceneIsItsPinnedHash) {
  json got = json::object();
  for (const auto& b : builtin_scenes()) {
    const Prepared p = prepare(load_scene(std::string("builtin:") + b.name));
    // (a view in parts: their base planes side by side, the samples of all)
    const RenderRun r = render_level(p, "golden-fixed");
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)image_hash(r.baseplane));
    got[b.name] = {{"hash", hex}, {"samples", r.samples}, {"baseplane", {r.baseplane.width, r.baseplane.height}}};
  }
  if (std::getenv("PPCONV_UPDATE_GOLDEN")) {
    write_text_atomic(kFile, got.dump(1) + "\n");
    std::cout << "updated " << kFile << "\n";
    return;
  }
  std::ifstream in(kFile);
  ASSERT_TRUE(in) << kFile << " is missing: scripts/update-golden.sh writes it";
  const json want = json::parse(in);
  for (const auto& [name, g] : got.items()) {
    ASSERT_TRUE(want.contains(name)) << "builtin:" << name << " is not pinned (scripts/update-golden.sh)";
    EXPECT_EQ(g, want[name]) << "golden-fixed's image of builtin:" << name
                             << " changed; if that is intended, run scripts/update-golden.sh and say why in the commit";
  }
  EXPECT_EQ(got.size(), want.size()) << "a pinned scene is no longer built in";
}
