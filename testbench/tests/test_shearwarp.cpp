// Shear-warp (golden-float, golden-fixed) against the ray caster and against what can be
// computed by hand: sample counts, opacity over 1024 slices, opaque data, thread invariance.
#include <gtest/gtest.h>

#include <cmath>

#include "golden/shearwarp.h"
#include "frontend/render.h"

using namespace ppconv;

namespace {

Prepared smooth_scene(bool perspective, const std::string& kernel, double yaw = 28, double pitch = 17) {
  Scene s = load_scene("builtin:sphere256", {"volume.name=blobs", "volume.size=[64,64,64]", "view.image=[160,160]", "kernel.name=" + kernel,
                                             "view.yaw=" + std::to_string(yaw), "view.pitch=" + std::to_string(pitch),
                                             "transfer.opacity=[[0,0.0],[255,0.25]]"});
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

TEST(ShearWarp, ParallelProjectionSamplesEveryVoxelExactlyOnce) {
  for (const char* k : {"nearest", "lagrange2", "lagrange3"}) {
    const Prepared p = smooth_scene(false, k);
    const auto r = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, p.render);
    EXPECT_EQ(r.samples, p.volume.voxels()) << k;
    const auto f = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer);
    EXPECT_EQ(f.samples, p.volume.voxels()) << k;
  }
}

TEST(ShearWarp, PerspectiveDisablesTheVoxelsNoRayMeets) {
  const Prepared p = smooth_scene(true, "lagrange3");
  const auto r = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, p.render);
  // Slice k is met by about (N / sigma(k))^2 rays: sum over k of N_i N_j / sigma(k)^2.
  double expect = 0;
  for (int k = 0; k < p.fz.Nk; ++k) expect += double(p.fz.Ni) * p.fz.Nj / (p.fz.sigma(k) * p.fz.sigma(k));
  EXPECT_LT(r.samples, p.volume.voxels());
  EXPECT_NEAR(double(r.samples), expect, 0.03 * expect);
  const auto f = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer);
  EXPECT_NEAR(double(f.samples), double(r.samples), 1e-3 * r.samples);
}

TEST(ShearWarp, ThreadsDoNotChangeTheImage) {
  const Prepared p = smooth_scene(true, "lagrange3");
  const Image a = render_float(p, 1), b = render_float(p, 2), c = render_float(p, 5);
  EXPECT_EQ(compare_images(a, b).max_abs, 0.0);
  EXPECT_EQ(compare_images(a, c).max_abs, 0.0);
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
  const auto fx = shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer);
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
  const std::vector<std::string> small = {"view.image=[128,128]"};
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
