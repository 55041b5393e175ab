// Shear-warp (golden-float, golden-fixed) against the ray caster and against what can be
// computed by hand: sample counts, opacity over 1024 slices, opaque data, thread invariance.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "golden/shearwarp.h"
#include "frontend/render.h"
#include "border_util.h"

using namespace ppconv;

namespace {

Prepared smooth_scene(bool perspective, const std::string& kernel, double yaw = 28, double pitch = 17,
                      bool border = true) {
  Scene s = load_scene("builtin:sphere256", {"volume.name=blobs", "volume.size=[64,64,64]", "view.image=[160,160]", "kernel.name=" + kernel,
                                             "view.yaw=" + std::to_string(yaw), "view.pitch=" + std::to_string(pitch),
                                             "transfer.opacity=[[0,0.0],[255,0.25]]",
                                             std::string("hardware.border_slots=") + (border ? "true" : "false")});
  s.view.perspective = perspective;
  s.view.distance = 3.0;
  return prepare(s);
}

double psnr(const Image& a, const Image& b) { return compare_images(a, b).psnr_db; }

Image render_float(const Prepared& p, int threads = 0) {
  auto r = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, p.render, threads);
  return warp_to_final(r.baseplane, p.fz, p.view.image_w, p.view.image_h);
}

Image render_ray(const Prepared& p) {
  return raycast(p.volume, p.fz, p.transfer, p.render, p.view.image_w, p.view.image_h);
}

}  // namespace

// Bound: both renderers take the same samples (on the slice planes; trilinear is lagrange2
// within a slice) and composite them alike; they differ by the base-plane resampling of the 2D
// warp (bilinear, a smoothing of up to half a pixel) and by where the rays run (through
// base-plane pixels vs through final-image pixels). On the smooth blobs at 64^3 into 160^2
// this measured 66.9-68.6 dB parallel and 63.3-63.4 dB perspective (ctest -R ShearWarpAgainst,
// 2026-12-13). 55 dB is an RMSE of 1.8e-3, half of one 8-bit display level: "the same image".
// The same scene 2 degrees off measured 47.4 dB, so the bound does tell views apart
// (BoundRejectsAWrongView).
constexpr double kSameImageDb = 55.0;

TEST(ShearWarpAgainstRayCaster, ParallelSmoothSceneRendersTheSameImage) {
  for (auto [yaw, pitch] : {std::pair{28.0, 17.0}, {-70.0, 25.0}, {150.0, -40.0}}) {
    const Prepared p = smooth_scene(false, "lagrange2", yaw, pitch);
    const double db = psnr(render_float(p), render_ray(p));
    std::cout << "parallel yaw " << yaw << " pitch " << pitch << ": PSNR " << db << " dB\n";
    EXPECT_GT(db, kSameImageDb);
  }
}

TEST(ShearWarpAgainstRayCaster, PerspectiveSmoothSceneRendersTheSameImage) {
  for (auto [yaw, pitch] : {std::pair{20.0, 12.0}, {-160.0, 8.0}}) {
    const Prepared p = smooth_scene(true, "lagrange2", yaw, pitch);
    const double db = psnr(render_float(p), render_ray(p));
    std::cout << "perspective yaw " << yaw << " pitch " << pitch << ": PSNR " << db << " dB\n";
    EXPECT_GT(db, kSameImageDb);
  }
}

TEST(ShearWarpAgainstRayCaster, BoundRejectsAWrongView) {
  const Prepared p = smooth_scene(false, "lagrange2", 28, 17);
  const Prepared q = smooth_scene(false, "lagrange2", 30, 17);
  const double db = psnr(render_float(p), render_ray(q));
  std::cout << "2 degrees off: PSNR " << db << " dB\n";
  EXPECT_LT(db, kSameImageDb);
}

// The paper's slots: every voxel once. The border slots: every slot whose taps touch the volume,
// (N_i + M - 1)(N_j + M - 1) a slice, each met by one ray under a parallel projection.
TEST(ShearWarp, ParallelProjectionSamplesEveryVoxelExactlyOnce) {
  for (const char* k : {"nearest", "lagrange2", "lagrange3"})
    for (bool border : {false, true}) {
      const Prepared p = smooth_scene(false, k, 28, 17, border);
      const uint64_t M = uint64_t(p.cfg.M);
      const uint64_t slots = border ? (uint64_t(p.fz.Ni) + M - 1) * (uint64_t(p.fz.Nj) + M - 1) * uint64_t(p.fz.Nk)
                                    : p.volume.voxels();
      const auto r = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, p.render);
      EXPECT_EQ(r.samples, slots) << k << (border ? " border" : "");
      const auto f = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border);
      EXPECT_EQ(f.samples, slots) << k << (border ? " border" : "");
    }
}

TEST(ShearWarp, PerspectiveDisablesTheVoxelsNoRayMeets) {
  for (bool border : {false, true}) {
    const Prepared p = smooth_scene(true, "lagrange3", 28, 17, border);
    const auto r = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, p.render);
    // Slice k is met by about (N / sigma(k))^2 rays: sum over k of N_i N_j / sigma(k)^2 (with the
    // border slots N + M - 1 slots along i and j).
    const double e = border ? p.cfg.M - 1 : 0;
    double expect = 0;
    for (int k = 0; k < p.fz.Nk; ++k) expect += (p.fz.Ni + e) * (p.fz.Nj + e) / (p.fz.sigma(k) * p.fz.sigma(k));
    EXPECT_LT(r.samples, (p.fz.Ni + e) * (p.fz.Nj + e) * p.fz.Nk);
    EXPECT_NEAR(double(r.samples), expect, 0.03 * expect);
    const auto f = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border);
    EXPECT_NEAR(double(f.samples), double(r.samples), 1e-3 * r.samples);
  }
}

TEST(ShearWarp, ThreadsDoNotChangeTheImage) {
  const Prepared p = smooth_scene(true, "lagrange3");
  const Image a = render_float(p, 1), b = render_float(p, 2), c = render_float(p, 5);
  EXPECT_EQ(compare_images(a, b).max_abs, 0.0);
  EXPECT_EQ(compare_images(a, c).max_abs, 0.0);
  // and with kernels along k (the k-pass combines several slices' sums) on opaque data, where rays
  // stop: Fig. 11(c)'s box, an aa- kernel, parallel and perspective; the image is rendered in bands
  // of rows, as many as 4 per thread
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"volume.size=32"}, {"volume.size=32", "kernel.name=aa-tent"},
        {"volume.size=32", "view.projection=parallel"}, {"volume.size=48", "view.yaw=200"}}) {
    const Prepared q = prepare(load_scene("builtin:fig11c", sets));
    const Image one = shearwarp_float(q.volume, q.fz, q.cfg.kernel, q.transfer, q.render, 1).baseplane;
    for (int t : {2, 3, 4, 8}) {
      const Image many = shearwarp_float(q.volume, q.fz, q.cfg.kernel, q.transfer, q.render, t).baseplane;
      size_t first = one.px.size();
      for (size_t x = 0; x < one.px.size() && first == one.px.size(); ++x)
        if (one.px[x] != many.px[x]) first = x;
      EXPECT_EQ(first, one.px.size()) << sets.back() << ", " << t << " threads: first differing pixel ("
                                      << first % size_t(one.width) << "," << first / size_t(one.width) << ") of "
                                      << one.width << "x" << one.height;
    }
  }
}

TEST(ShearWarp, NearTransparentDataOver1024SlicesMatchesTheClosedForm) {
  // 16 x 16 x 1024 of constant 255, alpha(255) = 0.002, viewed along the long axis: the
  // central rays meet 1024 samples of alpha 0.002, A = 1 - (1 - 0.002)^1024.
  Scene s = load_scene("builtin:transparent-deep", {"view.yaw=90", "view.pitch=0", "kernel.name=lagrange2",
                                                     "transfer.opacity=[[0,0.002],[255,0.002]]", "view.image=[64,64]"});
  Prepared p = prepare(s);
  std::fill(p.volume.data.begin(), p.volume.data.end(), 255);
  ASSERT_EQ(p.fz.Nk, 1024);
  const double expect = 1 - std::pow(1 - 0.002, 1024);
  const auto fl = shearwarp_float(p.volume, p.fz, p.cfg.kernel, s.transfer, s.render);
  const auto fx = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, nullptr, p.cfg.border);
  const int u = p.fz.base_w / 2, w = p.fz.base_h / 2;
  EXPECT_NEAR(fl.baseplane.at(u, w)[3], expect, 1e-4);
  // Fixed: alpha 0.002 is 8.19 in Q1.12 and rounds to 8 (error 0.023 relative); each of the
  // 1024 compositing steps rounds to 2^-17. A = 1 - (1 - 8/4096)^1024 within 1024 * 2^-17.
  const double expect_q = 1 - std::pow(1 - 8.0 / 4096, 1024);
  EXPECT_NEAR(fx.baseplane.at(u, w)[3], expect_q, 1024 * std::ldexp(1.0, -17));
  EXPECT_GT(std::fabs(expect_q - expect), 1e-3);  // the LUT quantisation is visible, and measured
}

TEST(ShearWarp, FullyOpaqueDataGivesAlphaOneWithTheFrontColour) {
  const Prepared p = prepare(load_scene("builtin:opaque"));
  for (const std::string level : {"golden-float", "golden-fixed"}) {
    const RenderRun r = render_level(p, level, false);
    const auto& c = r.baseplane.at(p.fz.base_w / 2, p.fz.base_h / 2);
    EXPECT_EQ(c[3], 1.0f) << level;
    // alpha(0) = 1 too: the first sample (a border voxel of value 0) is all that is seen.
    EXPECT_NEAR(c[0], 0.2f, 1e-3) << level;
  }
}

TEST(ShearWarp, FixedAgreesWithFloatOnInterpolatingKernels) {
  for (const char* k : {"nearest", "lagrange2", "lagrange3"})
    for (bool persp : {false, true}) {
      const Prepared p = smooth_scene(persp, k);
      const RenderRun r = render_level(p, "golden-fixed", true);
      std::cout << k << (persp ? " perspective" : " parallel") << ": fixed vs float PSNR " << r.vs_float->psnr_db
                << " dB\n";
      // Measured 73-78 dB (W = 10, P = 8, L = 12, 16-bit accumulators); 60 dB is a quarter of
      // an 8-bit level. The bound derived from the formats is tested per sample in test_fixed.
      EXPECT_GT(r.vs_float->psnr_db, 60.0) << k;
    }
}

TEST(Figure11, BoxKernelAliasesLessThanNearestOnTheOpaqueCheckerboard) {
  // Fig. 11(b)/(c): the 128^3 checkerboard at 64 cycles, perspective, nearest against the 3x3x3
  // box, each measured against a 4x4 supersampled ray cast of the same view on the mip-mapped
  // volume (the reference for "what a non-aliased image looks like").
  // The paper's slots: the aliasing is measured inside the checkerboard, against a ray cast whose
  // silhouette stops at the volume's faces; the border slots add the box kernel's band around
  // them (a voxel wide, opaque here), which measured 26.3 dB against nearest's 26.2 (33.3 dB with
  // the paper's slots, 2026-12-19).
  const std::vector<std::string> small = {"view.image=[128,128]", "hardware.border_slots=false"};
  Prepared b = prepare(load_scene("builtin:fig11b", small));
  Prepared c = prepare(load_scene("builtin:fig11c", small));
  Prepared ref = b;
  ref.render.raycast_supersample = 4;
  ref.render.raycast_mipmap = 1;
  const Image reference = render_ray(ref);
  const double nearest_db = psnr(render_float(b), reference), box_db = psnr(render_float(c), reference);
  std::cout << "Fig. 11(b) nearest: " << nearest_db << " dB, Fig. 11(c) box: " << box_db
            << " dB against the supersampled ray cast\n";
  EXPECT_GT(box_db, nearest_db + 3.0);
}

// ---- The border slots: every sample whose taps touch the volume is computed. A volume that
// fills its box renders the same base plane as the same volume padded with empty voxels along
// the resampled axes (moved by whole pixels), along every principal axis and from either side,
// parallel and perspective, for every kernel with taps on both sides of a sample.
namespace {

using namespace ppconv::border_test;

std::vector<Case> border_cases() {
  std::vector<Case> cs;
  for (const char* k : {"lagrange2", "lagrange3", "box"})
    for (const View& v : axis_views())
      for (bool persp : {false, true})
        for (bool checker : {false, true}) cs.push_back({k, v, persp, checker});
  return cs;
}

std::string name(const Case& c) {
  return c.kernel + (c.perspective ? " perspective" : " parallel") + (c.checker ? " checkerboard" : " cube") +
         " yaw " + std::to_string(int(c.view.yaw)) + " pitch " + std::to_string(int(c.view.pitch));
}

}  // namespace

TEST(BorderSlots, AFilledVolumeRendersAsTheSameVolumePaddedWithEmptyVoxels) {
  std::set<std::pair<int, bool>> axes;  // (principal axis, mirrored) met
  double worst = 0;
  for (const Case& c : border_cases()) {
    const Prepared a = scene(c, true);
    const Prepared b = padded_scene(c, a);
    axes.insert({a.fz.axis_k, a.fz.mirror_k});
    const auto ra = shearwarp_float(a.volume, a.fz, a.cfg.kernel, a.transfer, a.render, 1);
    const auto rb = shearwarp_float(b.volume, b.fz, b.cfg.kernel, b.transfer, b.render, 1);
    const Difference d = compare_shifted(ra.baseplane, a.fz, rb.baseplane, b.fz);
    ASSERT_TRUE(d.aligned) << name(c);
    // float rounding: the two sums are the same terms, the padded one with zero terms between
    EXPECT_LE(d.inside, 1e-6) << name(c);
    EXPECT_LE(d.outside, 1e-6) << name(c);  // the padded plane holds nothing beyond
    worst = std::max(worst, d.inside);
  }
  std::cout << "largest difference over " << border_cases().size() << " views: " << worst << "\n";
  EXPECT_EQ(axes.size(), 6u);  // x, y and z, each from both sides
}

// The check can fail: the paper's slots (those in the volume) lose the samples next to the low
// faces, a staircase up to two pixels wide along the silhouette.
TEST(BorderSlots, ThePapersSlotsLoseTheSamplesNextToTheLowFaces) {
  int lost = 0, n = 0;
  for (const Case& c : border_cases()) {
    if (c.checker || c.perspective) continue;
    const Prepared a = scene(c, false);
    const Prepared b = padded_scene(c, a);
    const auto ra = shearwarp_float(a.volume, a.fz, a.cfg.kernel, a.transfer, a.render, 1);
    const auto rb = shearwarp_float(b.volume, b.fz, b.cfg.kernel, b.transfer, b.render, 1);
    const Difference d = compare_shifted(ra.baseplane, a.fz, rb.baseplane, b.fz);
    ++n;
    if (d.inside > 0.1 || d.outside > 0.1) ++lost;
  }
  EXPECT_EQ(lost, n);
}

// golden-fixed, the hardware's arithmetic: the same. Both scenes use the same DDA width, and the
// base-plane grids coincide (moved by whole pixels), so the DDAs' start values T0 = (phi - B(k)) /
// A(k) differ by whole cells: measured bit-exact in 72 of 72 views (2026-12-19, ctest -R
// BorderSlots); the bound allows only the float conversion of the composited words.
TEST(BorderSlots, GoldenFixedAgreesWithThePaddedVolumeWithinItsFormat) {
  double worst = 0;
  int exact = 0, n = 0;
  for (const Case& c : border_cases()) {
    const Prepared a = scene(c, true);
    const Prepared b = padded_scene(c, a);
    const auto ra = shearwarp_fixed(a.volume, a.fz, a.cfg.kernel, a.cfg.fmt, a.transfer, nullptr, a.cfg.border);
    const auto rb = shearwarp_fixed(b.volume, b.fz, b.cfg.kernel, b.cfg.fmt, b.transfer, nullptr, b.cfg.border);
    const Difference d = compare_shifted(ra.baseplane, a.fz, rb.baseplane, b.fz);
    ASSERT_TRUE(d.aligned) << name(c);
    EXPECT_EQ(d.outside, 0.0) << name(c);
    worst = std::max(worst, d.inside);
    exact += d.inside == 0.0;
    ++n;
    EXPECT_LE(d.inside, 1e-6) << name(c);
  }
  std::cout << "golden-fixed: " << exact << " of " << n << " views bit-exact, largest difference " << worst << "\n";
}
