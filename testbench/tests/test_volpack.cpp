// ppconv — golden-float against VolPack (Lacroute's shear-warp library, libvolpack1-dev), the
// outside reference: the same volume (builtin:brainsmall, VolPack's own MRI head), transfer
// function and parallel view, no shading.
//
// What differs between the two renderers (see volpack/volpack_ref.cpp for how VolPack works):
//  1. classification order: VolPack classifies voxels and interpolates premultiplied
//     (alpha c, alpha) in the slice; golden-float by default interpolates the scalar and
//     classifies the sample (post-classification, ARCHITECTURE.md §1);
//  2. opacity correction: VolPack corrects each voxel's alpha for the path length through a slice,
//     1 - (1 - a)^L, L = sqrt(1 + s_i^2 + s_j^2); golden-float's default does not;
//  3. VolPack truncates voxel alpha to 8 bits, floor(255 a)/255, before correcting it;
//  4. VolPack's final image is 8 bits per channel, truncated (an opaque ray gives 254/255);
//  5. VolPack's 2D warp takes its bilinear weights from a 64-entry table; golden-float's are exact;
//  6. at the edges of a slice VolPack's compositing differs from golden-float's "taps outside the
//     volume read 0" (measured below: only voxels on a volume face that is a slice edge matter).
// golden-float's VolPack-matching mode (render.classification = "pre",
// render.opacity_correction = true, render.opacity_bits = 8) removes 1-3; 4-6 remain.
//
// Measured on this build (Debian 12, libvolpack1 1.0b3), PSNR in dB over RGBA, peak 1:
//
//   view (yaw, pitch)   axis  post   pre    pre, 8-bit-truncated  yaw+10 (pre)  yaw+0.25 (pre)
//   (30, 20)            z     37.08  58.24  67.54                 27.92         50.35
//   (-60, 10)           x     36.74  56.71  60.86                 27.14         45.81
//   (150, -30)          z, mirrored  34.89  57.94  68.49          25.88         49.94
//   (45, -60)           y, mirrored  37.39  57.74  65.92          24.57         48.99
//
// Where the error comes from (measured with throw-away variants, not kept as tests):
//  - post with opacity correction added: 40.7-42.7 dB, so the missing correction (item 2, which
//    grows with the shear: L = 1.2-1.4 here) costs 4-8 dB and the classification order and the
//    8-bit voxel alpha (items 1, 3) the remaining ~20 dB up to the pre mode;
//  - pre without the 8-bit voxel alpha (opacity_bits = 0): 51.7-55.0 dB, item 3 alone is ~5 dB;
//  - truncating golden-float's pre image to 8 bits the way VolPack does raises the PSNR by 4-10 dB
//    (to 60.9-68.5): item 4 is most of the remaining difference;
//  - what is left after that is item 5 (max |error| 3/255, no mean shift: a least-squares fit of
//    the error to the image gradient gives a sub-pixel offset below 0.005 px, so the geometry
//    agrees) and item 6: with the 46 visible voxels (density > 30) on brainsmall's z = 0 and
//    z = 83 faces set to 0, the x- and y-axis views also reach 67.4-67.7 dB (max |error|
//    0.012 instead of up to 0.09 on a handful of pixels).
//
// Bounds (each set a margin below the worst measured view, and far above every wrong answer):
//  - post >= 32 dB: the worst view measures 34.9; the post rendering of a view 10 degrees off in
//    yaw measures 24.4-26.6, so the bound separates "same picture, different classification"
//    from "different picture";
//  - pre >= 54 dB: the worst view measures 56.7 (2.7 dB margin = RMSE may grow by 1.36x); a yaw
//    error of only 0.25 degrees (about half a pixel at the rim of the volume's bounding sphere)
//    already drops it to 45.8-50.4, so this bound pins down the view to a fraction of a pixel;
//  - pre, with golden-float truncated to 8 bits as VolPack does: >= 58 dB (worst 60.9), and at
//    least 2 dB above the untruncated comparison (measured +4.2 to +10.6), which checks that the
//    8-bit output truncation is really what remains;
//  - pre - post >= 15 dB in every view (measured 19.3-23.1): matching mode is "much higher".
// Checked by mutation (throw-away copies of this file): leaving out render.opacity_bits = 8 fails
// the pre bound in 3 of the 4 views (51.7-53.2 dB; 55.0 in the fourth) and the truncated bound in
// 3; leaving out render.opacity_correction fails all 16 assertions of (b).
// The views cover all three principal axes and both slice orders (asserted below, so that the
// coverage claim cannot silently rot if view conventions change).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "frontend/render.h"
#include "volpack/volpack_ref.h"

namespace ppconv {
namespace {

constexpr double kPostBoundDb = 32.0;
constexpr double kPreBoundDb = 54.0;
constexpr double kPreTruncatedBoundDb = 58.0;
constexpr double kTruncationGainDb = 2.0;
constexpr double kPreOverPostDb = 15.0;

struct ViewCase {
  double yaw, pitch;
};
const ViewCase kViews[] = {{30, 20}, {-60, 10}, {150, -30}, {45, -60}};

const std::vector<std::string> kVolpackMode = {"render.classification=pre", "render.opacity_correction=true",
                                               "render.opacity_bits=8"};

std::string view_name(double yaw, double pitch) {
  std::ostringstream s;
  s << "yaw" << yaw << "_pitch" << pitch;
  std::string n = s.str();
  for (char& c : n)
    if (c == '-') c = 'm';
    else if (c == '.') c = 'p';
  return n;
}

Prepared prepare_brain(double yaw, double pitch, bool volpack_mode) {
  std::vector<std::string> sets = volpack_mode ? kVolpackMode : std::vector<std::string>{};
  sets.push_back("view.yaw=" + std::to_string(yaw));
  sets.push_back("view.pitch=" + std::to_string(pitch));
  return prepare(load_scene("builtin:brainsmall", sets));
}

Image golden_float(const Prepared& p) { return render_level(p, "golden-float", false).final_image; }

Image truncate_to_8_bits(Image im) {
  for (auto& px : im.px)
    for (auto& c : px) c = std::floor(c * 255.0f) / 255.0f;
  return im;
}

// One view rendered by VolPack and by golden-float in both modes, computed once and shared.
struct ViewRenders {
  char axis = '?';
  bool mirrored = false;
  Image volpack, post, pre;
};

const ViewRenders& renders(const ViewCase& v) {
  static std::map<std::pair<double, double>, ViewRenders> cache;
  auto it = cache.find({v.yaw, v.pitch});
  if (it != cache.end()) return it->second;
  ViewRenders r;
  const Prepared post = prepare_brain(v.yaw, v.pitch, false);
  const Prepared pre = prepare_brain(v.yaw, v.pitch, true);
  r.axis = "xyz"[post.fz.axis_k];
  r.mirrored = post.fz.mirror_k;
  r.volpack = volpack_render(post.volume, post.transfer, post.view, VolpackPath::raw).image;
  r.post = golden_float(post);
  r.pre = golden_float(pre);
  return cache.emplace(std::make_pair(v.yaw, v.pitch), std::move(r)).first->second;
}

void record(const std::string& key, double value) {
  ::testing::Test::RecordProperty(key, std::to_string(value));
  std::cout << "  " << key << " = " << value << "\n";
}

TEST(Volpack, ViewsCoverAllAxesAndBothOrders) {
  std::set<char> axes;
  bool mirrored = false, unmirrored = false;
  for (const auto& v : kViews) {
    const ViewRenders& r = renders(v);
    std::cout << "  view (" << v.yaw << ", " << v.pitch << "): principal axis " << r.axis
              << (r.mirrored ? ", mirrored" : "") << "\n";
    axes.insert(r.axis);
    (r.mirrored ? mirrored : unmirrored) = true;
  }
  EXPECT_EQ(axes.size(), 3u);
  EXPECT_TRUE(mirrored);
  EXPECT_TRUE(unmirrored);
}

// (a) golden-float's default (post-classification, no correction) against VolPack.
TEST(Volpack, PostClassificationIsClose) {
  for (const auto& v : kViews) {
    const ViewRenders& r = renders(v);
    const double psnr = compare_images(r.volpack, r.post).psnr_db;
    record("psnr_post_" + view_name(v.yaw, v.pitch), psnr);
    EXPECT_GT(psnr, kPostBoundDb) << "view (" << v.yaw << ", " << v.pitch << ")";
  }
}

// (b) golden-float in VolPack-matching mode (pre-classification, opacity correction, 8-bit
// voxel alpha) against VolPack: much closer; what remains is VolPack's 8-bit output.
TEST(Volpack, MatchingModeIsMuchCloser) {
  for (const auto& v : kViews) {
    const ViewRenders& r = renders(v);
    const std::string n = view_name(v.yaw, v.pitch);
    const double post = compare_images(r.volpack, r.post).psnr_db;
    const double pre = compare_images(r.volpack, r.pre).psnr_db;
    const double pre8 = compare_images(r.volpack, truncate_to_8_bits(r.pre)).psnr_db;
    record("psnr_pre_" + n, pre);
    record("psnr_pre_truncated8_" + n, pre8);
    EXPECT_GT(pre, kPreBoundDb) << n;
    EXPECT_GT(pre - post, kPreOverPostDb) << n;
    EXPECT_GT(pre8, kPreTruncatedBoundDb) << n;
    EXPECT_GT(pre8 - pre, kTruncationGainDb) << n;
  }
}

// (c) The comparison can fail: a wrong view is caught by either bound, and in matching mode
// even a quarter of a degree is.
TEST(Volpack, WrongViewFails) {
  for (const auto& v : kViews) {
    const ViewRenders& r = renders(v);
    const std::string n = view_name(v.yaw, v.pitch);
    const double post_off10 = compare_images(r.volpack, golden_float(prepare_brain(v.yaw + 10, v.pitch, false))).psnr_db;
    const double pre_off10 = compare_images(r.volpack, golden_float(prepare_brain(v.yaw + 10, v.pitch, true))).psnr_db;
    const double pre_off025 = compare_images(r.volpack, golden_float(prepare_brain(v.yaw + 0.25, v.pitch, true))).psnr_db;
    record("psnr_post_yaw_plus10_" + n, post_off10);
    record("psnr_pre_yaw_plus10_" + n, pre_off10);
    record("psnr_pre_yaw_plus0p25_" + n, pre_off025);
    EXPECT_LT(post_off10, kPostBoundDb) << n;
    EXPECT_LT(pre_off10, kPostBoundDb) << n;  // far below the pre bound
    EXPECT_LT(pre_off025, kPreBoundDb) << n;
  }
}

// Volumes whose data reaches their faces (an opaque cube and a 0/255 checkerboard filling 64^3):
// with the border slots, golden-float in VolPack's mode agrees with VolPack as closely as on
// brainsmall, whose data stays off the faces. With the paper's slots the samples next to the low
// faces are lost and the same views measured 28.6-32.3 dB (cube) and 31.7 dB (checkerboard),
// which the second half checks still happens (the comparison can fail).
TEST(Volpack, AVolumeThatFillsItsBoxAgreesAsCloselyAsOneWithEmptyFaces) {
  for (const char* kind : {"cube", "checker"})
    for (const auto& v : kViews) {
      std::vector<std::string> sets = kVolpackMode;
      for (const std::string& s : {std::string("volume.name=") + kind, std::string("volume.size=64"),
                                   std::string("volume.period=16"), std::string("transfer.opacity=[[0,0.0],[255,0.9]]"),
                                   "view.yaw=" + std::to_string(v.yaw), "view.pitch=" + std::to_string(v.pitch)})
        sets.push_back(s);
      Prepared border = prepare(load_scene("builtin:sphere256", sets));
      for (auto& x : border.volume.data)
        if (std::string(kind) == "cube") x = 255;  // the phantom's cube leaves its faces empty
      sets.push_back("hardware.border_slots=false");
      Prepared paper = prepare(load_scene("builtin:sphere256", sets));
      paper.volume = border.volume;
      const Image vp = volpack_render(border.volume, border.transfer, border.view, VolpackPath::raw).image;
      const double with = compare_images(vp, golden_float(border)).psnr_db;
      const double without = compare_images(vp, golden_float(paper)).psnr_db;
      const std::string n = std::string(kind) + "_" + view_name(v.yaw, v.pitch);
      record("psnr_pre_border_" + n, with);
      record("psnr_pre_paper_slots_" + n, without);
      EXPECT_GT(with, kPreBoundDb) << n;
      EXPECT_LT(without, kPreBoundDb - 10) << n;
    }
}

// VolPack's two paths (the benchmark times both) render the same picture: measured identical
// (max |error| 0) for every view here; one 8-bit step is allowed.
TEST(Volpack, RawAndClassifiedPathsAgree) {
  const Prepared p = prepare_brain(kViews[0].yaw, kViews[0].pitch, false);
  const auto raw = volpack_render(p.volume, p.transfer, p.view, VolpackPath::raw);
  const auto cls = volpack_render(p.volume, p.transfer, p.view, VolpackPath::classified);
  const ImageError e = compare_images(raw.image, cls.image);
  record("max_abs_raw_vs_classified", e.max_abs);
  EXPECT_LE(e.max_abs, 1.0 / 255 + 1e-6);
  // And they are not trivially empty pictures: the head covers a good part of the image.
  double coverage = 0;
  for (const auto& px : raw.image.px) coverage += px[3];
  coverage /= double(raw.image.px.size());
  record("mean_alpha", coverage);
  EXPECT_GT(coverage, 0.05);
}

}  // namespace
}  // namespace ppconv
