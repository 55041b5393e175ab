// Perspective from any eye outside the volume: a view whose rays span several principal axes is
// rendered as parts (golden/view.h factorize_view), one per axis and direction, each its own pass
// through the architecture, warped and merged by each pixel's ray. Against the ray caster (which
// samples every ray on the planes of its own principal axis), at the seams, and bit-exact across
// the hardware levels.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "frontend/render.h"
#include "golden/error.h"
#include "golden/shearwarp.h"
#include "levels/child.h"
#include "levels/levels.h"
#include "tests/arch_common.h"

using namespace ppconv;

namespace {

// The smooth scene of the single-axis tests (test_shearwarp.cpp: blobs 64^3 into 160^2 at
// distance 3), from any yaw, pitch and distance.
Prepared smooth(double yaw, double pitch, double distance = 3.0, const std::string& kernel = "lagrange2",
                const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets = {"volume.name=blobs", "volume.size=[64,64,64]", "view.image=[160,160]",
                                   "kernel.name=" + kernel, "view.yaw=" + std::to_string(yaw),
                                   "view.pitch=" + std::to_string(pitch), "view.distance=" + std::to_string(distance),
                                   "transfer.opacity=[[0,0.0],[255,0.25]]"};
  sets.insert(sets.end(), more.begin(), more.end());
  Scene s = load_scene("builtin:sphere256", sets);
  s.view.perspective = true;
  return prepare(s);
}

Image shear_warp(const Prepared& p) { return render_level(p, "golden-float").final_image; }
Image ray_cast(const Prepared& p) { return render_level(p, "raycast").final_image; }

// test_shearwarp.cpp's bound for the same scene under one principal axis (measured there 63.3-63.4
// dB perspective): an RMSE of half an 8-bit display level.
constexpr double kSameImageDb = 55.0;

// Pixels within `r` of a pixel of another part: the band along the seams.
std::vector<uint8_t> seam_band(const std::vector<Factorization>& parts, int w, int h, int r) {
  std::vector<int> part(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) part[size_t(y) * size_t(w) + size_t(x)] = ray_part(parts, x, y);
  std::vector<uint8_t> band(part.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int X = x + dx, Y = y + dy;
          if (X >= 0 && Y >= 0 && X < w && Y < h &&
              part[size_t(Y) * size_t(w) + size_t(X)] != part[size_t(y) * size_t(w) + size_t(x)])
            band[size_t(y) * size_t(w) + size_t(x)] = 1;
        }
  return band;
}

}  // namespace

TEST(ViewParts, TheDemoAtYaw30_45And60IsTwoPartsAlongXAndZ) {
  for (double yaw : {30.0, 45.0, 60.0}) {
    const Prepared p = prepare(load_scene("builtin:demo", {"view.yaw=" + std::to_string(yaw)}));
    ASSERT_EQ(p.parts.size(), 2u) << yaw;
    std::set<char> axes;
    for (const Factorization& f : p.parts) {
      axes.insert("xyz"[f.axis_k]);
      // the part of the view's own principal axis (z below 45 degrees, x above) starts at slice
      // 0; at yaw 30 the x part starts where its rays first meet the volume, past the gap between
      // the eye and the volume along z
      if (f.axis_k == (yaw < 45 ? 2 : 0)) {
        EXPECT_EQ(f.k_first, 0);
      }
      if (yaw == 30.0 && f.axis_k == 0) {
        EXPECT_GT(f.k_first, 0);
      }
    }
    EXPECT_EQ(axes, (std::set<char>{'x', 'z'})) << yaw;
  }
  // the demo's own view (yaw 35) needs two parts; at yaw 15 one serves it
  EXPECT_EQ(prepare(load_scene("builtin:demo", {})).parts.size(), 2u);
  EXPECT_EQ(prepare(load_scene("builtin:demo", {"view.yaw=15"})).parts.size(), 1u);
}

// Every pixel whose ray meets the volume belongs to a part whose base plane holds its whole
// bilinear footprint (the apron beyond each seam): its unwarped point lies in [0, W - 1] x [0, H - 1].
TEST(ViewParts, EveryPixelThatSeesTheVolumeHasItsWholeFootprintInItsPart) {
  for (auto [yaw, pitch, dist] : {std::tuple{45.0, 0.0, 3.0}, {38.0, 30.0, 1.2}, {10.0, 5.0, 0.62}}) {
    const Prepared p = smooth(yaw, pitch, dist);
    ASSERT_GE(p.parts.size(), 2u) << yaw;
    const Image ref = ray_cast(p);
    long seen = 0;
    for (int y = 0; y < ref.height; ++y)
      for (int x = 0; x < ref.width; ++x) {
        if (ref.at(x, y)[3] <= 0) continue;
        ++seen;
        const int n = ray_part(p.parts, x, y);
        ASSERT_GE(n, 0) << x << "," << y;
        const Factorization& f = p.parts[size_t(n)];
        const auto uw = f.unwarp_point(x, y);
        EXPECT_TRUE(uw[0] >= 0 && uw[0] <= f.base_w - 1 && uw[1] >= 0 && uw[1] <= f.base_h - 1)
            << "pixel " << x << "," << y << " of part " << n << " at (" << uw[0] << ", " << uw[1] << ") of "
            << f.base_w << "x" << f.base_h;
      }
    EXPECT_GT(seen, 1000);
  }
}

// Views whose rays span two and three principal axes meet the single-axis bound against the ray
// caster at the same distance; the same scene 2 degrees off does not (the bound tells views apart).
TEST(ViewParts, TwoAndThreeAxisViewsMeetTheSingleAxisBoundAgainstTheRayCaster) {
  for (auto [yaw, pitch] : {std::pair{35.0, 0.0}, {45.0, 0.0}, {55.0, 0.0}, {45.0, 35.0}, {-135.0, -30.0}}) {
    const Prepared p = smooth(yaw, pitch);
    const double db = compare_images(shear_warp(p), ray_cast(p)).psnr_db;
    std::cout << "yaw " << yaw << " pitch " << pitch << ": " << p.parts.size() << " parts, PSNR " << db << " dB\n";
    EXPECT_EQ(p.parts.size(), pitch == 0 ? 2u : 3u);
    EXPECT_GT(db, kSameImageDb) << yaw << " " << pitch;
  }
  const double off = compare_images(shear_warp(smooth(45, 0)), ray_cast(smooth(47, 0))).psnr_db;
  std::cout << "2 degrees off: " << off << " dB\n";
  EXPECT_LT(off, kSameImageDb);
}

// The demo (a hard-edged engine block, 128^3 into 256^2 at distance 2.5, not supersampled: 27-28 dB
// against the ray caster from yaw 0 and 15, where one part serves it) at yaw 30, 45 and 60, in two
// parts, within 1.5 dB of the worst single-axis view (measured 2026-12-20: 27.6 and 28.0 dB single,
// 27.2, 26.3 and 27.1 dB in parts; the diagonal view's rays cross the most slices obliquely), and
// from close, in five.
TEST(ViewParts, TheDemoAtYaw30_45And60MeetsItsSingleAxisPsnr) {
  auto db_at = [](double yaw, double distance = 2.5) {
    const Prepared p = prepare(load_scene("builtin:demo", {"view.yaw=" + std::to_string(yaw), "view.distance=" + std::to_string(distance)}));
    return std::pair{compare_images(shear_warp(p), ray_cast(p)).psnr_db, p.parts.size()};
  };
  double single = 1e9;
  for (double yaw : {0.0, 15.0}) {
    const auto [db, n] = db_at(yaw);
    ASSERT_EQ(n, 1u);
    single = std::min(single, db);
    std::cout << "demo yaw " << yaw << ": one part, " << db << " dB\n";
  }
  for (double yaw : {30.0, 45.0, 60.0}) {
    const auto [db, n] = db_at(yaw);
    std::cout << "demo yaw " << yaw << ": " << n << " parts, " << db << " dB\n";
    EXPECT_EQ(n, 2u);
    EXPECT_GT(db, single - 1.5) << yaw;
  }
  // and from close (distance 0.8, yaw 10): five parts, the four side ones starting where their
  // rays first meet the volume (k_first > 0), 27.6 dB measured
  const auto [db, n] = db_at(10, 0.8);
  std::cout << "demo yaw 10 at distance 0.8: " << n << " parts, " << db << " dB\n";
  EXPECT_EQ(n, 5u);
  EXPECT_GT(db, single - 1.5);
}

// The seams show no line: the error against the ray caster in a band of two pixels along each
// seam is no larger than elsewhere on the volume's footprint (RMSE within a factor 1.5).
TEST(ViewParts, TheSeamsShowNoLine) {
  for (auto [yaw, pitch] : {std::pair{45.0, 0.0}, {45.0, 35.0}, {-135.0, -30.0}}) {
    const Prepared p = smooth(yaw, pitch);
    const Image a = shear_warp(p), b = ray_cast(p);
    const auto band = seam_band(p.parts, a.width, a.height, 2);
    double se_band = 0, se_rest = 0;
    long n_band = 0, n_rest = 0;
    for (size_t i = 0; i < a.px.size(); ++i) {
      if (a.px[i][3] <= 0.01 && b.px[i][3] <= 0.01) continue;  // off the volume
      double e = 0;
      for (int c = 0; c < 4; ++c) e += double(a.px[i][size_t(c)] - b.px[i][size_t(c)]) * (a.px[i][size_t(c)] - b.px[i][size_t(c)]);
      (band[i] ? se_band : se_rest) += e;
      ++(band[i] ? n_band : n_rest);
    }
    ASSERT_GT(n_band, 50) << "the seam crosses the volume's footprint";
    const double rb = std::sqrt(se_band / double(n_band)), rr = std::sqrt(se_rest / double(n_rest));
    std::cout << "yaw " << yaw << " pitch " << pitch << ": RMSE in the seam band " << rb << " (" << n_band
              << " pixels), elsewhere " << rr << " (" << n_rest << ")\n";
    EXPECT_LT(rb, 1.5 * rr);
  }
}

// An eye near a corner (yaw 45, pitch 35.26): three parts. At distance 3 and 2 it meets the
// single-axis bound; closer it cannot, and the loss is measured here. Why: a part's base plane is
// its first slice, one ray per voxel there (the hardware serves one ray per slot, so no slice may
// have rays closer than its voxels). Seen from a corner, each part's first slice lies outside the
// volume where the part's rays cross it: they enter the volume through the other faces, deeper,
// where they have spread to sigma(k) = (k - k_0) / (k_first - k_0) voxels apart (3.6 at distance
// 1.5), while the ray caster's rays stay one pixel apart. A face-on view at the same distance
// meets its volume at the first slice (62.2 dB at 1.5). Measured 2026-12-20 (distance: dB):
// 3: 61.9, 2: 57.6, 1.5: 52.5, 1.2: 46.3, 0.9: 31.3 (sigma_max 37; there the eye is inside the
// bounding sphere, and the focal length fits the box's corners instead).
TEST(ViewParts, AnEyeCloseToACornerRendersInThreePartsAndLosesWhatItsRaysSpread) {
  double last = 1e9;
  for (auto [dist, floor_db] : {std::pair{3.0, kSameImageDb}, {2.0, kSameImageDb}, {1.5, 50.0}, {1.2, 43.5}, {0.9, 28.5}}) {
    const Prepared p = smooth(45, 35.26, dist);
    ASSERT_EQ(p.parts.size(), 3u) << dist;
    double smax = 0;
    for (const Factorization& f : p.parts) smax = std::max(smax, f.sigma_max());
    const double db = compare_images(shear_warp(p), ray_cast(p)).psnr_db;
    std::cout << "eye near a corner at distance " << dist << ": sigma_max " << smax << ", PSNR " << db << " dB\n";
    EXPECT_GT(db, floor_db) << dist;
    EXPECT_LT(db, last) << "closer is worse: the rays spread more";
    last = db;
  }
}

// golden-fixed, tlm and cycle are bit-exact with each other on reduced-size multi-part views: a
// two-part view and a five-part one whose side parts start past the eye's plane (k_first > 0).
TEST(ViewPartsBitExact, GoldenFixedTlmAndCycleOnAReducedSizeMultiPartView) {
  const std::vector<std::vector<std::string>> views = {
      {"view.yaw=45", "view.distance=2"}, {"view.yaw=10", "view.pitch=0", "view.distance=0.6"}};
  for (const auto& v : views) {
    std::vector<std::string> sets = {"volume.size=[32,32,32]", "view.image=[64,64]"};
    sets.insert(sets.end(), v.begin(), v.end());
    auto run = [&](const std::string& level) {
      return in_child([&] {
        const Prepared p = prepare(load_scene("builtin:demo", sets));
        const RenderRun r = render_level(p, level);
        nlohmann::json j = {{"parts", p.parts.size()}, {"samples", r.samples}, {"final", test::image_hash(r.final_image)},
                            {"failure", r.failure ? *r.failure : ""}};
        for (const Image& b : r.part_baseplanes) j["bases"].push_back(test::image_hash(b));
        int first = 0;
        for (const Factorization& f : p.parts) first = std::max(first, f.k_first);
        j["k_first"] = first;
        if (r.extra.contains("passes")) j["passes"] = r.extra["passes"];
        return j;
      });
    };
    const auto g = run("golden-fixed"), t = run("tlm"), c = run("cycle");
    EXPECT_GE(g["parts"].get<size_t>(), 2u);
    EXPECT_EQ(t["failure"], "") << t["failure"];
    EXPECT_EQ(c["failure"], "") << c["failure"];
    EXPECT_EQ(g["bases"], t["bases"]);
    EXPECT_EQ(g["bases"], c["bases"]);
    EXPECT_EQ(g["final"], c["final"]);
    EXPECT_EQ(g["samples"], c["samples"]);
    // each part a pass of its own, with the same cycles at tlm (estimated) and cycle (measured)
    ASSERT_EQ(c["passes"].size(), g["parts"].get<size_t>());
    for (size_t n = 0; n < c["passes"].size(); ++n) EXPECT_EQ(t["passes"][n]["cycles"], c["passes"][n]["cycles"]);
    if (v.size() == 3) {
      EXPECT_GT(g["k_first"].get<int>(), 0) << "a part starts past the eye's plane";
      // ... and its pass streams only the slices from the first its taps read: fewer read cycles
      // than the pass of the part that starts at slice 0
      long fewest = 1L << 60, most = 0;
      for (const auto& ps : c["passes"]) {
        fewest = std::min(fewest, ps["read_cycles"].get<long>());
        most = std::max(most, ps["read_cycles"].get<long>());
      }
      EXPECT_LT(fewest, most);
    }
  }
}

// Random views (a fixed seed): perspective eyes anywhere outside small boxes of random sides.
// Each either is refused with one InputError naming view.distance (an eye inside or on the box)
// or renders: every pixel whose ray caster ray sees the volume belongs to a part, and golden-fixed
// stays close to golden-float (PSNR above 60 dB; measured 82 dB at worst, 2026-12-20).
TEST(ViewParts, RandomEyesAroundRandomBoxes) {
  uint64_t st = 0x9e3779b97f4a7c15ull;
  auto rnd = [&st] {
    st ^= st << 13, st ^= st >> 7, st ^= st << 17;
    return double(st % 1000000) / 1e6;
  };
  int rendered = 0, multi = 0, refused = 0;
  double worst = 1e9;
  for (int n = 0; n < 60; ++n) {
    const int sx = 8 + int(rnd() * 3) * 8, sy = 8 + int(rnd() * 3) * 8, sz = 8 + int(rnd() * 3) * 8;
    const double yaw = rnd() * 360 - 180, pitch = rnd() * 170 - 85, dist = 0.45 + rnd() * 2.5;
    const std::vector<std::string> sets = {
        "volume.name=blobs", "volume.size=[" + std::to_string(sx) + "," + std::to_string(sy) + "," + std::to_string(sz) + "]",
        "view.image=[40,32]", "view.projection=perspective", "view.yaw=" + std::to_string(yaw),
        "view.pitch=" + std::to_string(pitch), "view.distance=" + std::to_string(dist), "kernel.name=lagrange3"};
    Prepared p;
    try {
      p = prepare(load_scene("builtin:sphere256", sets));
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("view.distance"), std::string::npos) << e.what();
      ++refused;
      continue;
    }
    ++rendered;
    multi += p.multi_part();
    // every pixel whose ray caster ray sees the volume has a part (the footprints at the seams:
    // EveryPixelThatSeesTheVolumeHasItsWholeFootprintInItsPart; where a seam meets the volume's
    // silhouette the texel past the served cells is empty in every part)
    const Image ref = ray_cast(p);
    for (int y = 0; y < ref.height; ++y)
      for (int x = 0; x < ref.width; ++x)
        if (ref.at(x, y)[3] > 0) {
          ASSERT_GE(ray_part(p.parts, x, y), 0) << "view " << n << " pixel " << x << "," << y;
        }
    const double db = compare_images(render_level(p, "golden-fixed").final_image, shear_warp(p)).psnr_db;
    EXPECT_GT(db, 60.0) << "view " << n;
    worst = std::min(worst, db);
  }
  std::cout << rendered << " rendered (" << multi << " in parts), " << refused << " refused; golden-fixed against golden-float at worst " << worst << " dB\n";
  EXPECT_GT(multi, 15);
}
