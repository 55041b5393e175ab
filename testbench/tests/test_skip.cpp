// golden-float's fast end: empty-space skipping is exact (the same bits as without it, on scenes
// where it does skip work), and early ray termination changes only the rays that reached its
// opacity, each by at most what was left to add (1 - its opacity); the scene key is validated.
#include <gtest/gtest.h>

#include <cstring>

#include "frontend/render.h"
#include "golden/error.h"
#include "golden/shearwarp.h"
#include "golden/skip.h"

using namespace ppconv;

namespace {

// A scene with empty space the transfer function makes transparent: the demo's engine (its
// opacity is 0 up to 40, so the air and the bores vanish), or the blobs with a threshold.
Prepared scene(const std::string& base, std::vector<std::string> sets) {
  sets.push_back("view.image=[96,96]");
  return prepare(load_scene(base, sets));
}

ShearWarpResult render(const Prepared& p, bool skip, double term = 1.0, int threads = 1, bool skip_stopped = true) {
  RenderOptions o = p.render;
  o.empty_space_skipping = skip;
  o.early_termination = term;
  o.skip_stopped_rays = skip_stopped;
  return shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, o, threads);
}

bool same_bits(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.px.size() == b.px.size() &&
         std::memcmp(a.px.data(), b.px.data(), a.px.size() * sizeof(a.px[0])) == 0;
}

struct Case {
  std::string base;
  std::vector<std::string> sets;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  const std::string blobs_tf = "transfer.opacity=[[0,0.0],[90,0.0],[140,0.3],[255,0.9]]";
  for (const char* k : {"nearest", "lagrange2", "lagrange3", "box", "aa-box", "aa-tent"}) {
    // perspective (the demo's view of before, one part) and parallel, the engine and the blobs
    c.push_back({"builtin:demo", {"volume.size=96", "view.yaw=25", std::string("kernel.name=") + k}});
    c.push_back({"builtin:demo", {"volume.size=96", std::string("kernel.name=") + k, "view.projection=parallel",
                                  "view.yaw=-130", "view.pitch=35"}});
    c.push_back({"builtin:sphere256", {"volume.name=blobs", "volume.size=[80,72,88]", blobs_tf,
                                       std::string("kernel.name=") + k, "view.yaw=200", "view.pitch=-50"}});
  }
  // VolPack's mode (pre-classification, opacity correction, 8-bit alpha), mirrored along x
  c.push_back({"builtin:demo", {"volume.size=96", "render.classification=pre", "render.opacity_correction=true",
                                "render.opacity_bits=8", "view.yaw=-80"}});
  c.push_back({"builtin:demo", {"volume.size=96", "render.classification=pre", "kernel.name=lagrange3", "view.yaw=100",
                                "view.pitch=70"}});
  return c;
}

}  // namespace

TEST(EmptySpaceSkipping, SameBitsAsWithoutOnEveryKernelViewAndClassification) {
  uint64_t with_total = 0, without_total = 0;
  for (const Case& c : cases()) {
    const Prepared p = scene(c.base, c.sets);
    const SkipMap map = SkipMap::build(MinMaxBricks::build(p.volume), p.volume, p.transfer, p.cfg.kernel, p.render);
    std::string what = c.base;
    for (const auto& s : c.sets) what += " " + s;
    ASSERT_GT(map.transparent_bricks, 0u) << what << ": the scene has bricks to skip";
    for (int threads : {1, 2}) {
      const ShearWarpResult with = render(p, true, 1.0, threads), without = render(p, false, 1.0, threads);
      EXPECT_TRUE(same_bits(with.baseplane, without.baseplane)) << what << ", " << threads << " threads";
      EXPECT_EQ(with.samples, without.samples) << what;
      EXPECT_LE(with.sums, without.sums) << what;
      // the blobs' transfer function is 0 up to 90: voxels that are not 0 are skipped there
      if (c.sets[0] == "volume.name=blobs") {
        EXPECT_LT(with.sums, without.sums) << what << ": the skipping forms fewer sums";
      }
      with_total += with.sums;
      without_total += without.sums;
    }
  }
  EXPECT_LT(with_total, without_total);
  std::cout << "i-pass sums formed: " << with_total << " with skipping, " << without_total << " without ("
            << 100.0 * double(with_total) / double(without_total) << "%)\n";
}

TEST(EmptySpaceSkipping, StoppedRaysSkippedSameBitsAsFormingEverySum) {
  // the rays that saturated (opacity 1, they add exactly nothing) form no more sums: the same bits
  // as forming them, as golden-float did before
  const Prepared p = scene("builtin:sphere256", {"volume.size=64", "transfer.opacity=[[0,0.0],[255,1.0]]"});
  const ShearWarpResult skip = render(p, false, 1.0, 1, true), all = render(p, false, 1.0, 1, false);
  EXPECT_TRUE(same_bits(skip.baseplane, all.baseplane));
  EXPECT_LT(skip.sums, all.sums);
}

TEST(EmptySpaceSkipping, TheMapIsWhatDecides) {
  // a map that marks every brick transparent removes the image: the renderer does read it
  const Prepared p = scene("builtin:demo", {"volume.size=48"});
  SkipMap all = SkipMap::build(MinMaxBricks::build(p.volume), p.volume, p.transfer, p.cfg.kernel, p.render);
  std::fill(all.transparent.begin(), all.transparent.end(), 1);
  all.transparent_bricks = all.transparent.size();
  const auto r = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, p.render, 1, &all);
  float sum = 0;
  for (const auto& px : r.baseplane.px) sum += px[3];
  EXPECT_EQ(sum, 0.0f);
  EXPECT_GT(render(p, false).baseplane.px.size(), 0u);
}

TEST(EmptySpaceSkipping, BricksOnlyWhereTheTransferFunctionIsZeroAround) {
  // the sphere's opacity ramp starts at 0: only bricks whose reach holds nothing but 0 are
  // transparent; lagrange3's overshoot is the sum of its negative weights, 1/8 per axis
  const Prepared p = scene("builtin:sphere256", {"volume.size=96", "kernel.name=lagrange3"});
  const MinMaxBricks mm = MinMaxBricks::build(p.volume);
  const SkipMap map = SkipMap::build(mm, p.volume, p.transfer, p.cfg.kernel, p.render);
  EXPECT_NEAR(negative_weight_sum(p.cfg.kernel, {1.0}), 0.125, 1e-6);
  EXPECT_NEAR(map.overshoot, (1.25 * 1.25 * 1.25 - 1) / 2, 1e-6);
  EXPECT_EQ(map.reach, 10);
  uint64_t zero_bricks = 0;
  for (size_t b = 0; b < mm.mx.size(); ++b) zero_bricks += mm.mx[b] == 0;
  EXPECT_GT(map.transparent_bricks, 0u);
  EXPECT_LT(map.transparent_bricks, zero_bricks);  // the reach keeps the bricks next to the sphere
  for (size_t b = 0; b < mm.mx.size(); ++b)
    if (map.transparent[b]) {
      EXPECT_EQ(mm.mx[b], 0) << "brick " << b;
    }
}

TEST(EmptySpaceSkipping, TheMapIsTheSameOnAnyNumberOfThreads) {
  // (built in chunks of brick slices, rows and axes, one thread each) on a volume that is not a
  // cube, so that every axis has its own extent; and each row extent is the row's non-zero voxels
  const Prepared p = scene("builtin:sphere256", {"volume.size=[88,96,80]"});
  const MinMaxBricks m1 = MinMaxBricks::build(p.volume, 1), m3 = MinMaxBricks::build(p.volume, 3);
  EXPECT_EQ(m1.mn, m3.mn);
  EXPECT_EQ(m1.mx, m3.mx);
  const SkipMap s1 = SkipMap::build(m1, p.volume, p.transfer, p.cfg.kernel, p.render, 1);
  const SkipMap s3 = SkipMap::build(m1, p.volume, p.transfer, p.cfg.kernel, p.render, 3);
  EXPECT_EQ(s1.transparent, s3.transparent);
  EXPECT_EQ(s1.transparent_bricks, s3.transparent_bricks);
  EXPECT_GT(s1.transparent_bricks, 0u);
  EXPECT_EQ(s1.row_first, s3.row_first);
  EXPECT_EQ(s1.row_last, s3.row_last);
  const auto& d = p.volume.dims;
  for (int a = 0; a < 3; ++a) {
    const int b = a == 0 ? 1 : 0, c = a == 2 ? 1 : 2;
    for (int cc = 0; cc < d[size_t(c)]; ++cc)
      for (int cb = 0; cb < d[size_t(b)]; ++cb) {
        int lo = d[size_t(a)], hi = -1;
        for (int x = 0; x < d[size_t(a)]; ++x) {
          int q[3];
          q[a] = x, q[b] = cb, q[c] = cc;
          if (p.volume.at(q[0], q[1], q[2]) != 0) lo = std::min(lo, x), hi = x;
        }
        const size_t row = size_t(cb) + size_t(d[size_t(b)]) * size_t(cc);
        if (hi < 0) {
          ASSERT_GT(s1.row_first[size_t(a)][row], s1.row_last[size_t(a)][row]) << "axis " << a << " row " << row;
        } else {
          ASSERT_EQ(s1.row_first[size_t(a)][row], lo) << "axis " << a << " row " << row;
          ASSERT_EQ(s1.row_last[size_t(a)][row], hi) << "axis " << a << " row " << row;
        }
      }
  }
}

TEST(EarlyTermination, OnlyRaysThatReachedItChangeAndByLessThanWhatWasLeft) {
  for (const double term : {0.95, 0.8}) {
    const Prepared p = scene("builtin:sphere256", {"volume.size=64", "transfer.opacity=[[0,0.0],[255,1.0]]"});
    const Image exact = render(p, true, 1.0).baseplane, fast = render(p, true, term).baseplane;
    int changed = 0;
    for (size_t i = 0; i < exact.px.size(); ++i) {
      const auto &e = exact.px[i], &f = fast.px[i];
      if (std::memcmp(&e, &f, sizeof e) == 0) continue;
      ++changed;
      ASSERT_GE(f[3], float(term)) << "pixel " << i << ": a ray that did not reach " << term << " changed";
      ASSERT_LE(f[3], e[3] + 1e-6f) << "pixel " << i;
      for (int c = 0; c < 4; ++c) ASSERT_LE(std::abs(e[c] - f[c]), 1.0f - f[3] + 1e-6f) << "pixel " << i << " channel " << c;
    }
    EXPECT_GT(changed, 100) << term << ": rays do reach it on the opaque sphere";
    const ImageError err = compare_images(exact, fast);
    std::cout << "early termination " << term << ": " << changed << " base-plane pixels changed, max_abs " << err.max_abs
              << ", rmse " << err.rmse << "\n";
    EXPECT_LE(err.max_abs, 1.0 - term + 1e-6);
  }
}

TEST(EarlyTermination, OneIsOffAndTheRenderReportsTheErrorAgainstTheExactImage) {
  const Prepared p = scene("builtin:sphere256", {"volume.size=48", "transfer.opacity=[[0,0.0],[255,1.0]]"});
  EXPECT_TRUE(same_bits(render(p, true, 1.0).baseplane, render(p, true).baseplane));
  const Prepared q = scene("builtin:sphere256", {"volume.size=48", "transfer.opacity=[[0,0.0],[255,1.0]]",
                                                 "render.early_termination=0.9"});
  EXPECT_EQ(q.render.early_termination, 0.9);
  const RenderRun r = render_level(q, "golden-float", true, 1);
  ASSERT_TRUE(r.vs_float);
  EXPECT_GT(r.vs_float->rmse, 0) << "measured against the exact image, not against itself";
  EXPECT_LE(r.vs_float->max_abs, 0.1 + 1e-6);
  EXPECT_FALSE(r.extra["golden_float"]["exact"].get<bool>());
  const RenderRun e = render_level(p, "golden-float", true, 1);
  EXPECT_EQ(e.vs_float->rmse, 0);
}

TEST(EarlyTermination, SceneKeyIsValidated) {
  for (const char* bad : {"0", "-0.5", "1.5", "\"soon\"", "nan"}) {
    try {
      load_scene("builtin:sphere256", {std::string("render.early_termination=") + bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "render.early_termination") << bad << ": " << e.what();
      EXPECT_EQ(e.file(), "builtin:sphere256");
    }
  }
  try {
    load_scene("builtin:sphere256", {"render.empty_space_skipping=\"maybe\""});
    ADD_FAILURE() << "render.empty_space_skipping=\"maybe\" was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "render.empty_space_skipping");
  }
  EXPECT_EQ(load_scene("builtin:sphere256", {"render.early_termination=1"}).render.early_termination, 1.0);
  EXPECT_FALSE(load_scene("builtin:sphere256", {"render.empty_space_skipping=false"}).render.empty_space_skipping);
}
