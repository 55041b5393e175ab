// Factorisation (ARCHITECTURE.md §1, 2.2): warp o shear o permutation equals the view matrix on the eight
// corners, for views in all 48 axis/sign octants and on both sides of each 45 degree switch;
// sigma(k) and the equation 2 footprint for perspective.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "golden/error.h"
#include "golden/kernel.h"
#include "golden/view.h"

using namespace ppconv;

namespace {

const std::array<int, 3> kDims{40, 32, 24};

// warp(shear(permute(p))) for an object point p.
std::array<double, 2> through_factorisation(const Factorization& fz, const Vec3& p) {
  const Vec3 s = fz.to_sheared(p);
  const int k = static_cast<int>(std::lround(s[2]));
  const double u = (s[0] - fz.Bi(k)) / fz.A(k), w = (s[1] - fz.Bj(k)) / fz.A(k);
  return fz.warp_point(u, w);
}

void expect_corners_match(const Factorization& fz, const std::string& what) {
  for (int c = 0; c < 8; ++c) {
    const Vec3 p{(c & 1) ? kDims[0] - 1.0 : 0.0, (c & 2) ? kDims[1] - 1.0 : 0.0, (c & 4) ? kDims[2] - 1.0 : 0.0};
    const auto a = fz.project(p), b = through_factorisation(fz, p);
    EXPECT_NEAR(a[0], b[0], 1e-9) << what << " corner " << c;
    EXPECT_NEAR(a[1], b[1], 1e-9) << what << " corner " << c;
  }
}

// The octant of a direction: principal axis and its sign, the order of the other two
// magnitudes, and their signs: 3 * 2 * 2 * 4 = 48.
std::tuple<int, int, int, int, int> octant(const Vec3& d) {
  int k = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(d[a]) > std::fabs(d[k])) k = a;
  const int a1 = (k + 1) % 3, a2 = (k + 2) % 3;
  return {k, d[k] > 0, std::fabs(d[a1]) > std::fabs(d[a2]), d[a1] > 0, d[a2] > 0};
}

}  // namespace

TEST(Factorisation, CornersMatchTheViewMatrixInAll48Octants) {
  std::set<std::tuple<int, int, int, int, int>> seen_par, seen_persp;
  for (double yaw = -177; yaw < 180; yaw += 11.3)
    for (double pitch = -85; pitch <= 85; pitch += 9.7) {
      ViewSpec v;
      v.yaw = yaw;
      v.pitch = pitch;
      v.image_w = 300;
      v.image_h = 200;
      const Factorization par = factorize(v, kDims, -0.5, "test");
      expect_corners_match(par, "parallel yaw " + std::to_string(yaw) + " pitch " + std::to_string(pitch));
      EXPECT_LE(std::fabs(par.si), 1.0);
      EXPECT_LE(std::fabs(par.sj), 1.0);
      seen_par.insert(octant(par.view_dir));
      v.perspective = true;
      v.distance = 8;
      try {
        const Factorization per = factorize(v, kDims, 0.0, "test");
        expect_corners_match(per, "perspective yaw " + std::to_string(yaw) + " pitch " + std::to_string(pitch));
        seen_persp.insert(octant(per.view_dir));
      } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "view.distance");  // near a 45 degree diagonal the rays split
      }
    }
  EXPECT_EQ(seen_par.size(), 48u);
  EXPECT_EQ(seen_persp.size(), 48u);
}

TEST(Factorisation, BothSidesOfEach45DegreeSwitch) {
  struct Case {
    double yaw, pitch;
  };
  // yaw 45 switches z <-> x; pitch 45 (at yaw 0) switches z <-> y.
  for (auto [yaw, pitch] : {Case{44.9, 0}, Case{45.1, 0}, Case{0, 44.9}, Case{0, 45.1}, Case{-44.9, 0}, Case{-45.1, 0},
                            Case{134.9, 0}, Case{135.1, 0}}) {
    ViewSpec v;
    v.yaw = yaw;
    v.pitch = pitch;
    const Factorization fz = factorize(v, kDims, -0.5, "test");
    expect_corners_match(fz, "yaw " + std::to_string(yaw) + " pitch " + std::to_string(pitch));
    EXPECT_LE(std::fabs(fz.si), 1.0);
    EXPECT_GT(std::max(std::fabs(fz.si), std::fabs(fz.sj)), 0.99);  // shear near 1: grazing
  }
  ViewSpec a, b;
  a.yaw = 44.9;
  b.yaw = 45.1;
  a.pitch = b.pitch = 0;
  EXPECT_EQ(factorize(a, kDims, -0.5, "t").axis_k, 2);
  EXPECT_EQ(factorize(b, kDims, -0.5, "t").axis_k, 0);
}

TEST(Factorisation, PerspectiveScaleIsSigmaOfK) {
  ViewSpec v;
  v.perspective = true;
  v.yaw = 12;
  v.pitch = -7;
  v.distance = 2.5;
  const Factorization fz = factorize(v, kDims, -0.5, "test");
  ASSERT_LT(fz.k0, 0);
  for (int k = 0; k < fz.Nk; ++k) {
    EXPECT_DOUBLE_EQ(fz.sigma(k), 1 - k / fz.k0);
    // Neighbouring rays meet slice k sigma(k) voxels apart, measured from the eye geometry:
    // the rays from the eye through base points (u, w) and (u + 1, w) on slice 0.
    const double i0 = fz.ei + (0.0 - fz.ei) * (k - fz.k0) / (0 - fz.k0);
    const double i1 = fz.ei + (1.0 - fz.ei) * (k - fz.k0) / (0 - fz.k0);
    EXPECT_NEAR(i1 - i0, fz.sigma(k), 1e-12);
    EXPECT_NEAR(fz.A(k) * 1 + fz.Bi(k) - (fz.A(k) * 0 + fz.Bi(k)), fz.sigma(k), 1e-12);
  }
  // Equation 2: the worst case, at k_max = N_k - 1.
  EXPECT_DOUBLE_EQ(fz.sigma_max(), 1 - (fz.Nk - 1) / fz.k0);
  EXPECT_EQ(kernel_taps(KernelKind::aa_box, 3, fz.sigma_max()), int(std::ceil(fz.sigma_max())) + 1);
  EXPECT_GT(fz.sigma_max(), 1.0);
}

TEST(Factorisation, ParallelIsThePerspectiveLimit) {
  ViewSpec p, q;
  p.yaw = q.yaw = 20;
  p.pitch = q.pitch = 10;
  q.perspective = true;
  q.distance = 1e7;
  const Factorization a = factorize(p, kDims, -0.5, "t"), b = factorize(q, kDims, -0.5, "t");
  EXPECT_NEAR(b.sigma_max(), 1.0, 1e-5);
  for (int c = 0; c < 8; ++c) {
    const Vec3 pt{(c & 1) ? 39.0 : 0.0, (c & 2) ? 31.0 : 0.0, (c & 4) ? 23.0 : 0.0};
    EXPECT_NEAR(a.project(pt)[0], b.project(pt)[0], 1e-3);
    EXPECT_NEAR(a.project(pt)[1], b.project(pt)[1], 1e-3);
  }
}

TEST(Factorisation, FrontSliceIsNearestTheEye) {
  for (double yaw : {0.0, 180.0, 90.0, -90.0}) {
    ViewSpec v;
    v.yaw = yaw;
    v.pitch = 0;
    v.perspective = true;
    v.distance = 3;
    const Factorization fz = factorize(v, kDims, -0.5, "t");
    const Vec3 e = fz.to_sheared(fz.eye_object());
    EXPECT_LT(e[2], 0) << "yaw " << yaw;  // the eye is in front of slice 0
  }
}

TEST(Factorisation, RejectsAnEyeInsideOrTooCloseToTheVolume) {
  ViewSpec v;
  v.perspective = true;
  v.distance = 0.2;
  try {
    factorize(v, kDims, -0.5, "scene.toml");
    FAIL() << "an eye inside the volume was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "view.distance");
    EXPECT_NE(std::string(e.what()).find("scene.toml"), std::string::npos);
  }
  v.distance = 0.9;
  v.yaw = 30;
  EXPECT_THROW(factorize(v, kDims, -0.5, "scene.toml"), InputError);
  v.distance = 4;
  EXPECT_NO_THROW(factorize(v, kDims, -0.5, "scene.toml"));
}

TEST(Factorisation, RejectsNonFiniteNumbers) {
  ViewSpec v;
  v.yaw = std::nan("");
  EXPECT_THROW(factorize(v, kDims, -0.5, "s"), InputError);
  v.yaw = 0;
  v.perspective = true;
  v.distance = INFINITY;
  EXPECT_THROW(factorize(v, kDims, -0.5, "s"), InputError);
}
