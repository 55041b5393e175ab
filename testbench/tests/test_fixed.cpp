// golden-fixed against the exact sample (ARCHITECTURE.md §8): for each format tested, every enabled
// sample stays within the bound derived from that format; the DDA keeps its accumulated error
// below one weight step for V up to 1024.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "golden/dda.h"
#include "golden/fixed_error.h"
#include "golden/shearwarp.h"
#include "frontend/render.h"

using namespace ppconv;

namespace {

struct Collect : FixedSampleSink {
  struct S {
    int i, j, k, u, w, s;
  };
  std::vector<S> v;
  void sample(int i, int j, int k, int u, int w, int s) override { v.push_back({i, j, k, u, w, s}); }
};

// The exact sample of ray (u, w) on slice k, in double, for an interpolating kernel (its
// k-weights are one-hot: the sample is the 2D resampling of slice k at the ray's position).
double exact_sample(const Prepared& p, int u, int w, int k, int* slot_i, int* slot_j) {
  const auto& fz = p.fz;
  const Kernel& kr = p.cfg.kernel;
  const double x = fz.A(k) * u + fz.Bi(k) - kr.phi(), y = fz.A(k) * w + fz.Bj(k) - kr.phi();
  const int si = int(std::floor(x)), sj = int(std::floor(y));
  *slot_i = si;
  *slot_j = sj;
  double wi[64], wj[64];
  kr.weights(x - si, 1.0, wi);
  kr.weights(y - sj, 1.0, wj);
  double s = 0;
  for (int m = 0; m < kr.M; ++m)
    for (int l = 0; l < kr.M; ++l) {
      const int i = si + kr.first_tap_offset() + l, j = sj + kr.first_tap_offset() + m;
      if (i < 0 || j < 0 || i >= fz.Ni || j >= fz.Nj) continue;
      Vec3 obj = fz.to_object({double(i), double(j), double(k)});
      s += wi[l] * wj[m] * p.volume.at(int(obj[0]), int(obj[1]), int(obj[2]));
    }
  return s;
}

// The bound of golden/fixed_error.h (sample_bound), derived from the format and the data's
// range and step, on golden-fixed's sample against the exact model of its own schedule.
double derived_bound(const Prepared& p) { return sample_bound(p.fz, p.cfg.kernel, p.cfg.fmt, data_stats(p.volume)).s; }

struct Outcome {
  double max_err = 0, bound = 0;  // against the exact model (golden/fixed_error.h)
  double max_err_ray = 0;         // against the ray's own exact sample (exact_sample)
  size_t samples = 0, slot_changes = 0;
};

Outcome run(const std::string& kernel, bool persp, const std::vector<std::string>& fmt) {
  std::vector<std::string> sets = {"volume.name=blobs", "volume.size=[48,40,36]", "view.image=[96,96]",
                                   "kernel.name=" + kernel, "view.yaw=23", "view.pitch=-14", "view.distance=3"};
  if (persp) sets.push_back("view.projection=perspective");
  sets.insert(sets.end(), fmt.begin(), fmt.end());
  const Prepared p = prepare(load_scene("builtin:sphere256", sets));
  Collect c;
  shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, &c);
  Outcome o;
  o.bound = derived_bound(p);
  o.samples = c.v.size();
  const double vmax = (1 << p.cfg.fmt.voxel_bits) - 1;
  ExactModel model(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt);
  for (const auto& s : c.v) {
    o.max_err = std::max(o.max_err, std::fabs(s.s - std::clamp(model.sample(s.i, s.j, s.k), 0.0, vmax)));
    int si, sj;
    const double e = std::clamp(exact_sample(p, s.u, s.w, s.k, &si, &sj), 0.0, vmax);
    if (si != s.i || sj != s.j) {  // the DDA put the ray in the neighbouring cell (at a cell edge)
      ++o.slot_changes;
      if (p.cfg.kernel.kind == KernelKind::nearest) continue;  // nearest jumps there by design
    }
    o.max_err_ray = std::max(o.max_err_ray, std::fabs(s.s - e));
  }
  return o;
}

const std::map<std::string, std::vector<std::string>> kFormats = {
    {"default W10 P8 G4", {}},
    {"narrow W8 P6 G2", {"format.weight_frac_bits=8", "format.phase_bits=6", "format.guard_bits=2"}},
    {"wide W14 P12 G6", {"format.weight_frac_bits=14", "format.phase_bits=12", "format.guard_bits=6"}},
    {"truncating W10 P8 G4", {"format.rounding=truncate"}},
    // wrap and saturate agree here: the stage registers keep 2 bits of headroom, so even
    // lagrange3's overshoot (1.25 vmax) never reaches their range; the mode only matters for
    // formats a scene narrows by hand, which the data path does not allow below voxel + G + 2.
    {"wrapping W10 P8 G4", {"format.saturation=wrap"}},
};

}  // namespace

TEST(FixedAgainstExact, EverySampleStaysInsideTheBoundDerivedFromItsFormat) {
  for (const auto& [name, fmt] : kFormats)
    for (const char* k : {"nearest", "lagrange2", "lagrange3"})
      for (bool persp : {false, true}) {
        const Outcome o = run(k, persp, fmt);
        std::cout << name << " " << k << (persp ? " perspective" : " parallel") << ": " << o.samples
                  << " samples, max error " << o.max_err << " (bound " << o.bound << ", " << o.bound / o.max_err
                  << "x), against the ray's own sample " << o.max_err_ray << ", " << o.slot_changes
                  << " at a cell edge\n";
        ASSERT_GT(o.samples, 1000u);
        EXPECT_LE(o.max_err, o.bound) << name << " " << k;
        // and tight: on these smooth blobs within a factor 4 of the measured error (1.07-3.6 here;
        // the bound it replaced, sum |w| vmax-based, was 10.6x for default lagrange3: 7.1 against 0.67)
        if (std::string(k) != "nearest") {
          EXPECT_LT(o.bound, 4 * o.max_err) << name << " " << k;
        }
        // and the ray's own exact sample (golden-float's for these kernels) differs from the
        // model's only by the DDA's cell-edge choice: within the bound plus its extrapolation
        EXPECT_LE(o.max_err_ray, o.bound + 0.01) << name << " " << k;
        EXPECT_LT(o.slot_changes, o.samples / 500 + 1) << name << " " << k;  // only at cell edges
      }
}

TEST(FixedAgainstExact, ErrorShrinksWithTheWeightAndPhaseBits) {
  const Outcome narrow = run("lagrange3", true, kFormats.at("narrow W8 P6 G2"));
  const Outcome wide = run("lagrange3", true, kFormats.at("wide W14 P12 G6"));
  EXPECT_GT(narrow.max_err, wide.max_err);
  EXPECT_GT(narrow.max_err, 1.0);  // 6 phase bits are visible: the bound is not vacuous
}

TEST(FixedAgainstExact, SixteenBitVoxelsKeepTheirRange) {
  Prepared p = prepare(load_scene("builtin:sphere256", {"volume.name=blobs", "volume.size=[32,32,32]",
                                                         "kernel.name=lagrange3", "view.image=[64,64]"}));
  for (auto& v : p.volume.data) v = uint16_t(v * 257);  // 0..65535
  p.volume.bits = 16;
  p.cfg.fmt.voxel_bits = 16;
  Collect c;
  shearwarp_fixed(p.volume, p.fz, p.cfg.kernel, p.cfg.fmt, p.transfer, &c);
  double max_err = 0;
  for (const auto& s : c.v) {
    int si, sj;
    max_err = std::max(max_err, std::fabs(s.s - std::clamp(exact_sample(p, s.u, s.w, s.k, &si, &sj), 0.0, 65535.0)));
  }
  EXPECT_LE(max_err, derived_bound(p));
  EXPECT_GT(max_err, 0.0);
}

TEST(ShearDDA, AccumulatedErrorStaysBelowOneWeightStepUpToV1024) {
  // Perspective 1024^3, the worst scale at the last slice; every slot of several slices.
  ViewSpec v;
  v.perspective = true;
  v.yaw = 9;
  v.pitch = -6;
  v.distance = 1.3;
  Kernel kr;
  kr.kind = KernelKind::lagrange3;
  kr.M = 3;
  const Factorization fz = factorize(v, {1024, 1024, 1024}, kr.phi(), "test");
  Formats f;
  const int F = f.dda_bits(1024, kr.M);
  const double step = std::ldexp(1.0, -f.phase_bits);
  ASSERT_GT(fz.sigma_max(), 2.0);
  // The worst distance, over the enabled slots of slice k, between the DDA's offset of the ray in
  // its cell (F fraction bits) and the exact one; with check_cell, the exact offset must lie in
  // the cell.
  auto worst_error = [&](int bits, int k, bool check_cell) {
    const SliceDDA s = slice_dda(fz, kr, bits, k);
    double worst = 0;
    for (int n = 0; n < 1024; ++n) {
      const SlotRay r = slot_ray(s, s.T0i, n, f.phase_bits);
      if (!r.enabled) continue;
      const double x = fz.A(k) * double(r.ray) + fz.Bi(k) - kr.phi() - n;  // exact
      const int64_t rem = (r.ray << bits) - (s.T0i + int64_t(n) * s.D);
      worst = std::max(worst, std::fabs(std::ldexp(double((rem * s.A) >> bits), -bits) - x));
      if (!check_cell) continue;
      EXPECT_GE(x, -step) << "slice " << k << " slot " << n;
      EXPECT_LT(x, 1 + step) << "slice " << k << " slot " << n;
    }
    return worst;
  };
  double worst = 0;
  for (int k : {0, 1, 511, 1022, 1023}) worst = std::max(worst, worst_error(F, k, true));
  std::cout << "DDA: F = " << F << ", worst offset error " << worst << " voxel (one weight step " << step << ")\n";
  EXPECT_LT(worst, step);
  // And with too few fraction bits it would not: the auto rule is needed.
  const double worst_short = worst_error(f.phase_bits + 2, 1023, false);
  EXPECT_GT(worst_short, std::ldexp(1.0, -f.phase_bits));
}
