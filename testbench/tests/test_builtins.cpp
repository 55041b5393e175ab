// The built-in scenes: names, descriptions, each one parses, the small ones prepare, the fig11
// set matches the paper.
#include "tests/scene_test_util.h"

using namespace ppconv;
using namespace ppconv::scene_test;

// ----------------------------------------------------------------------------- builtins

namespace {

const BuiltinScene* find_builtin(const std::string& name) {
  for (const auto& b : builtin_scenes())
    if (name == b.name) return &b;
  return nullptr;
}

}  // namespace

TEST(SceneBuiltins, IncludeTheDemoTheFig11SetAndBrainsmall) {
  for (const char* n : {"demo", "fig11a", "fig11b", "fig11c", "fig11d", "fig11e", "fig11f", "brainsmall"})
    EXPECT_NE(find_builtin(n), nullptr) << n;
}

TEST(SceneBuiltins, HaveUniqueNamesAndOneLineDescriptions) {
  std::set<std::string> names;
  for (const auto& b : builtin_scenes()) {
    EXPECT_TRUE(names.insert(b.name).second) << "duplicate " << b.name;
    const std::string desc = builtin_description(b);
    EXPECT_FALSE(desc.empty()) << b.name;
    EXPECT_EQ(desc.find('\n'), std::string::npos) << b.name;
    EXPECT_EQ(std::string(b.name).find(' '), std::string::npos) << b.name;
  }
}

TEST(SceneBuiltins, EveryOneParses) {
  for (const auto& b : builtin_scenes()) {
    SCOPED_TRACE(b.name);
    Scene s;
    ASSERT_NO_THROW(s = load_scene(std::string("builtin:") + b.name));
    EXPECT_EQ(s.file, std::string("builtin:") + b.name);
    EXPECT_FALSE(s.description.empty());  // every scene file says what it is
  }
}

TEST(SceneBuiltins, SmallOnesPrepare) {
  int prepared = 0;
  for (const auto& b : builtin_scenes()) {
    SCOPED_TRACE(b.name);
    const Scene s = load_scene(std::string("builtin:") + b.name);
    if (s.volume.source == "builtin") {
      const auto& z = s.volume.size;
      if (uint64_t(z[0]) * z[1] * z[2] > uint64_t(128) * 128 * 128) continue;  // the 256^3 ones: parsed only
    } else if (!fs::exists(s.volume.path)) {
      continue;  // brainsmall without libvolpack1-dev: see SceneBuiltins.BrainsmallLoadsTheVolPackMri
    }
    Prepared p;
    ASSERT_NO_THROW(p = prepare(s));
    const int side = std::max({p.volume.dims[0], p.volume.dims[1], p.volume.dims[2]});
    // the largest side, with the border slots' M - 1 (unless it leaves no room), padded to N_p
    const int streamed = side + (p.cfg.border ? p.cfg.M - 1 : 0);
    EXPECT_GE(p.cfg.V, streamed);
    EXPECT_LT(p.cfg.V, streamed + p.cfg.Np);
    EXPECT_EQ(p.cfg.V % p.cfg.Np, 0);
    EXPECT_GE(p.cfg.M, 1);
    ++prepared;
  }
  EXPECT_GE(prepared, 8);
}

TEST(SceneBuiltins, BrainsmallLoadsTheVolPackMri) {
  const Scene s = load_scene("builtin:brainsmall");
  EXPECT_EQ(s.volume.source, "den");
  if (!fs::exists(s.volume.path)) GTEST_SKIP() << s.volume.path << " is not installed (libvolpack1-dev)";
  const Volume v = load_scene_volume(s);
  EXPECT_EQ(v.dims, (std::array<int, 3>{128, 128, 84}));
}

TEST(SceneBuiltins, Fig11MatchesThePaper) {
  // the paper's results: (a) opaque 64^3 cube, perspective, lagrange2; (b)/(c) opaque 128^3
  // checkerboard, perspective, nearest vs 3x3x3 box; (d)/(e) 256^3 engine, perspective and
  // parallel, lagrange3; (f) the ray caster on the view of (d).
  const Scene a = load_scene("builtin:fig11a");
  EXPECT_EQ(a.volume.name, "cube");
  EXPECT_EQ(a.volume.size, (std::array<int, 3>{64, 64, 64}));
  EXPECT_TRUE(a.view.perspective);
  EXPECT_EQ(a.kernel.kind, KernelKind::lagrange2);
  for (const char* n : {"fig11b", "fig11c"}) {
    const Scene s = load_scene(std::string("builtin:") + n);
    EXPECT_EQ(s.volume.name, "checker") << n;
    EXPECT_EQ(s.volume.size, (std::array<int, 3>{128, 128, 128})) << n;
    EXPECT_TRUE(s.view.perspective) << n;
  }
  EXPECT_EQ(load_scene("builtin:fig11b").kernel.kind, KernelKind::nearest);
  const Scene c = load_scene("builtin:fig11c");
  EXPECT_EQ(c.kernel.kind, KernelKind::box);
  EXPECT_EQ(c.kernel.width, 3);
  const Scene d = load_scene("builtin:fig11d"), e = load_scene("builtin:fig11e"), f = load_scene("builtin:fig11f");
  for (const Scene* s : {&d, &e, &f}) {
    EXPECT_EQ(s->volume.name, "engine") << s->file;
    EXPECT_EQ(s->volume.size, (std::array<int, 3>{256, 256, 256})) << s->file;
  }
  EXPECT_TRUE(d.view.perspective);
  EXPECT_FALSE(e.view.perspective);
  EXPECT_EQ(d.kernel.kind, KernelKind::lagrange3);
  EXPECT_EQ(e.kernel.kind, KernelKind::lagrange3);
  EXPECT_EQ(f.render.level, "raycast");
  EXPECT_TRUE(f.render.raycast_mipmap);
  EXPECT_EQ(f.view.perspective, d.view.perspective);
  EXPECT_DOUBLE_EQ(f.view.yaw, d.view.yaw);
  EXPECT_DOUBLE_EQ(f.view.pitch, d.view.pitch);
  EXPECT_DOUBLE_EQ(f.view.distance, d.view.distance);
}
