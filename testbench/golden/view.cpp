#include "golden/view.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <limits>

#include "golden/error.h"

namespace ppconv {
namespace {

constexpr double kPi = 3.14159265358979323846;

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

Vec3 apply(const Mat3& m, const Vec3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

Vec3 apply_t(const Mat3& m, const Vec3& v) {  // m^T v
  return {m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2], m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
          m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2]};
}

}  // namespace

Mat3 invert(const Mat3& m) {
  const double a = m[0][0], b = m[0][1], c = m[0][2], d = m[1][0], e = m[1][1], f = m[1][2], g = m[2][0],
               h = m[2][1], i = m[2][2];
  const double A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
  const double det = a * A + b * B + c * C;
  Mat3 r{};
  r[0] = {A / det, -(b * i - c * h) / det, (b * f - c * e) / det};
  r[1] = {B / det, (a * i - c * g) / det, -(a * f - c * d) / det};
  r[2] = {C / det, -(a * h - b * g) / det, (a * e - b * d) / det};
  return r;
}

double Factorization::Bi(int k) const {
  if (!perspective) return -Ti - si * k;
  const double sg = sigma(k);
  return ei * (1.0 - sg) - Ti * sg;
}

double Factorization::Bj(int k) const {
  if (!perspective) return -Tj - sj * k;
  const double sg = sigma(k);
  return ej * (1.0 - sg) - Tj * sg;
}

Vec3 Factorization::to_sheared(const Vec3& p) const {
  const double k = mirror_k ? (dims[axis_k] - 1) - p[axis_k] : p[axis_k];
  return {p[axis_i], p[axis_j], k};
}

Vec3 Factorization::to_object(const Vec3& sh) const {
  Vec3 p{};
  p[axis_i] = sh[0];
  p[axis_j] = sh[1];
  p[axis_k] = mirror_k ? (dims[axis_k] - 1) - sh[2] : sh[2];
  return p;
}

std::array<double, 2> Factorization::project(const Vec3& p) const {
  double r[3];
  for (int row = 0; row < 3; ++row)
    r[row] = view[row][0] * p[0] + view[row][1] * p[1] + view[row][2] * p[2] + view[row][3];
  return {r[0] / r[2], r[1] / r[2]};
}

std::array<double, 2> Factorization::warp_point(double u, double w) const {
  double r[3];
  for (int row = 0; row < 3; ++row) r[row] = warp[row][0] * u + warp[row][1] * w + warp[row][2];
  return {r[0] / r[2], r[1] / r[2]};
}

std::array<double, 2> Factorization::unwarp_point(double x, double y) const {
  const Mat3 inv = invert(warp);
  double r[3];
  for (int row = 0; row < 3; ++row) r[row] = inv[row][0] * x + inv[row][1] * y + inv[row][2];
  return {r[0] / r[2], r[1] / r[2]};
}

Vec3 Factorization::eye_object() const {
  const Vec3 q = apply_t(R, {0, 0, -D});
  return {q[0] + eye_frame_origin[0], q[1] + eye_frame_origin[1], q[2] + eye_frame_origin[2]};
}

namespace {

// Whether every ray from the perspective eye of `v` to the volume shares one principal axis (the
// axis of the eye-to-centre direction): for every corner, that component of the direction from
// the eye is positive (after mirroring) and the largest.
bool rays_share_one_axis(const ViewSpec& v, const std::array<int, 3>& dims) {
  const double yaw = v.yaw * kPi / 180, pitch = v.pitch * kPi / 180;
  const Mat3 Ry = {{{std::cos(yaw), 0, std::sin(yaw)}, {0, 1, 0}, {-std::sin(yaw), 0, std::cos(yaw)}}};
  const Mat3 Rx = {{{1, 0, 0}, {0, std::cos(pitch), -std::sin(pitch)}, {0, std::sin(pitch), std::cos(pitch)}}};
  const Mat3 R = mul(Rx, Ry);
  const double D = v.distance * std::max({dims[0], dims[1], dims[2]});
  const Vec3 q = apply_t(R, {0, 0, -D});
  const Vec3 e = {q[0] + (dims[0] - 1) / 2.0, q[1] + (dims[1] - 1) / 2.0, q[2] + (dims[2] - 1) / 2.0};
  const Vec3 d = apply_t(R, {0, 0, 1});
  int k = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(d[a]) > std::fabs(d[k])) k = a;
  const double sign = d[k] < 0 ? -1 : 1;
  for (int c = 0; c < 8; ++c) {
    Vec3 w{};
    for (int a = 0; a < 3; ++a) w[a] = ((c >> a) & 1 ? dims[a] - 1 : 0) - e[a];
    const double dk = sign * w[k];
    for (int a = 0; a < 3; ++a)
      if (a != k && !(dk > 0 && std::fabs(w[a]) <= dk)) return false;
  }
  return true;
}

// What to change when the rays of a perspective view span more than one principal axis: the
// smallest distance that works at this yaw and pitch, else the nearest yaw that works here.
[[noreturn]] void refuse_perspective(const ViewSpec& v, const std::array<int, 3>& dims, const std::string& file) {
  std::ostringstream os;
  os << "the eye is too close to the volume: the rays of a perspective view must share one principal axis "
        "(the largest component of each ray's direction), and from distance "
     << v.distance << " at yaw " << v.yaw << ", pitch " << v.pitch << " they do not";
  ViewSpec far = v;
  far.distance = 1e4;
  if (rays_share_one_axis(far, dims)) {
    double lo = v.distance, hi = far.distance;  // fails at lo, holds at hi
    for (int it = 0; it < 100 && hi - lo > 1e-4 * hi; ++it) {
      ViewSpec m = v;
      m.distance = std::sqrt(lo * hi) > lo ? std::sqrt(lo * hi) : (lo + hi) / 2;
      (rays_share_one_axis(m, dims) ? hi : lo) = m.distance;
    }
    const double shown = std::ceil(hi * 100) / 100;  // rounded up: the distance shown works
    os << "; at this yaw and pitch view.distance must be at least " << shown;
    for (double step = 0.5; step <= 45; step += 0.5)
      for (double sgn : {-1.0, 1.0}) {
        ViewSpec y = v;
        y.yaw = v.yaw + sgn * step;
        if (rays_share_one_axis(y, dims)) {
          os << ", or at this distance view.yaw = " << y.yaw;
          throw InputError(file, "view.distance", os.str());
        }
      }
    throw InputError(file, "view.distance", os.str());
  }
  os << "; the view direction is too close to a diagonal between two axes for any distance: change view.yaw or "
        "view.pitch";
  for (double step = 0.5; step <= 45; step += 0.5)
    for (double sgn : {-1.0, 1.0}) {
      ViewSpec y = v;
      y.yaw = v.yaw + sgn * step;
      if (rays_share_one_axis(y, dims)) {
        os << " (at this distance view.yaw = " << y.yaw << " works)";
        throw InputError(file, "view.yaw", os.str());
      }
    }
  throw InputError(file, "view.yaw", os.str());
}

}  // namespace

namespace {

// The projection of the view: rotation, image scale or focal length, the object -> image matrix
// and the viewing direction. A perspective eye inside the bounding sphere is refused unless
// `inside_sphere` (then the focal length fits the bounding box's corners in front of the eye, at
// most a 120-degree field of view).
void set_projection(Factorization& fz, const ViewSpec& v, const std::array<int, 3>& dims, const std::string& file,
                    bool inside_sphere) {
  for (double x : {v.yaw, v.pitch, v.distance})
    if (!std::isfinite(x)) throw InputError(file, "view", "yaw, pitch and distance must be finite numbers");
  if (v.image_w < 1 || v.image_h < 1 || v.image_w > 16384 || v.image_h > 16384)
    throw InputError(file, "view.image", "image size must be in 1..16384");
  fz.perspective = v.perspective;
  fz.dims = dims;
  const double yaw = v.yaw * kPi / 180, pitch = v.pitch * kPi / 180;
  const Mat3 Ry = {{{std::cos(yaw), 0, std::sin(yaw)}, {0, 1, 0}, {-std::sin(yaw), 0, std::cos(yaw)}}};
  const Mat3 Rx = {{{1, 0, 0}, {0, std::cos(pitch), -std::sin(pitch)}, {0, std::sin(pitch), std::cos(pitch)}}};
  fz.R = mul(Rx, Ry);
  fz.eye_frame_origin = {(dims[0] - 1) / 2.0, (dims[1] - 1) / 2.0, (dims[2] - 1) / 2.0};
  const double largest = std::max({dims[0], dims[1], dims[2]});
  const double diag = std::sqrt(double(dims[0]) * dims[0] + double(dims[1]) * dims[1] + double(dims[2]) * dims[2]);
  fz.cx = (v.image_w - 1) / 2.0;
  fz.cy = (v.image_h - 1) / 2.0;
  const double half = std::min(v.image_w, v.image_h) / 2.0;

  // Projection matrix object -> image (homogeneous).
  const Vec3& c = fz.eye_frame_origin;
  const Vec3 Rc = apply(fz.R, c);
  if (!v.perspective) {
    fz.s = half / (diag / 2.0);
    for (int a = 0; a < 3; ++a) {
      fz.view[0][a] = fz.s * fz.R[0][a];
      fz.view[1][a] = fz.s * fz.R[1][a];
      fz.view[2][a] = 0;
    }
    fz.view[0][3] = fz.cx - fz.s * Rc[0];
    fz.view[1][3] = fz.cy - fz.s * Rc[1];
    fz.view[2][3] = 1;
    fz.view_dir = apply_t(fz.R, {0, 0, 1});
  } else {
    if (!(v.distance > 0)) throw InputError(file, "view.distance", "must be positive for a perspective view");
    fz.D = v.distance * largest;
    const double r = diag / 2.0;
    if (fz.D > r * 1.0001) {
      fz.f = half / std::tan(std::asin(r / fz.D));
    } else {
      if (!inside_sphere) throw InputError(file, "view.distance", "the eye is inside the volume's bounding sphere");
      // the corners in front of the eye fit the image, up to a 120-degree field of view
      double t = 0;
      bool behind = false;
      for (int cn = 0; cn < 8; ++cn) {
        Vec3 p{};
        for (int a = 0; a < 3; ++a) p[a] = ((cn >> a) & 1 ? dims[a] - 0.5 : -0.5) - c[a];
        const Vec3 q = apply(fz.R, p);
        if (q[2] + fz.D <= 1e-9) behind = true;
        else t = std::max(t, std::max(std::fabs(q[0]), std::fabs(q[1])) / (q[2] + fz.D));
      }
      const double t_max = std::tan(60 * kPi / 180);
      fz.f = half / (behind ? t_max : std::min(t, t_max));
    }
    // x w = f q_x + cx (q_z + D), w = q_z + D, q = R p - R c
    for (int a = 0; a < 3; ++a) {
      fz.view[0][a] = fz.f * fz.R[0][a] + fz.cx * fz.R[2][a];
      fz.view[1][a] = fz.f * fz.R[1][a] + fz.cy * fz.R[2][a];
      fz.view[2][a] = fz.R[2][a];
    }
    fz.view[0][3] = -fz.f * Rc[0] + fz.cx * (fz.D - Rc[2]);
    fz.view[1][3] = -fz.f * Rc[1] + fz.cy * (fz.D - Rc[2]);
    fz.view[2][3] = fz.D - Rc[2];
    const Vec3 e = fz.eye_object();
    fz.view_dir = {c[0] - e[0], c[1] - e[1], c[2] - e[2]};
  }
}

// The sheared frame of principal axis k (mirrored: slice 0 on its high side).
void set_axis(Factorization& fz, int k, bool mirror) {
  fz.axis_k = k;
  fz.axis_i = (k + 1) % 3;
  fz.axis_j = (k + 2) % 3;
  fz.mirror_k = mirror;
  fz.Ni = fz.dims[fz.axis_i];
  fz.Nj = fz.dims[fz.axis_j];
  fz.Nk = fz.dims[fz.axis_k];
  if (fz.perspective) {
    const Vec3 e = fz.to_sheared(fz.eye_object());
    fz.ei = e[0];
    fz.ej = e[1];
    fz.k0 = e[2];
  }
}

// T: the smallest offset >= -mn with T = -phi - shift (mod 1), shift the anchor slice's.
double anchored(double mn, double phi, double shift) {
  const double f = -phi - shift;
  return f + std::ceil(-mn - f - 1e-9);
}

// The 2D warp: base pixel (u, w) -> sheared point (u - Ti, w - Tj, k_first) -> object -> image.
void set_warp(Factorization& fz) {
  // object = O + u * Eu + w * Ew
  const Vec3 O = fz.to_object({-fz.Ti, -fz.Tj, double(fz.k_first)});
  Vec3 Eu{}, Ew{};
  Eu[fz.axis_i] = 1;
  Ew[fz.axis_j] = 1;
  for (int row = 0; row < 3; ++row) {
    const auto& P = fz.view[row];
    fz.warp[row][0] = P[0] * Eu[0] + P[1] * Eu[1] + P[2] * Eu[2];
    fz.warp[row][1] = P[0] * Ew[0] + P[1] * Ew[1] + P[2] * Ew[2];
    fz.warp[row][2] = P[0] * O[0] + P[1] * O[1] + P[2] * O[2] + P[3];
  }
}

}  // namespace

Vec3 ray_direction(const Factorization& fz, double x, double y) {
  if (!fz.perspective) return apply_t(fz.R, {0, 0, 1});
  return apply_t(fz.R, {(x - fz.cx) / fz.f, (y - fz.cy) / fz.f, 1});
}

bool owns_ray(const Factorization& fz, double x, double y) {
  if (!fz.split) return true;
  const Vec3 d = ray_direction(fz, x, y);
  int k = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(d[a]) > std::fabs(d[k])) k = a;
  return k == fz.axis_k && (d[k] < 0) == fz.mirror_k;
}

int ray_part(const std::vector<Factorization>& parts, double x, double y) {
  for (size_t n = 0; n < parts.size(); ++n)
    if (owns_ray(parts[n], x, y)) return int(n);
  return -1;
}

Factorization factorize(const ViewSpec& v, std::array<int, 3> dims, double phi, const std::string& file,
                        int slots_below, int slots_above) {
  Factorization fz;
  set_projection(fz, v, dims, file, false);
  fz.phi = phi;
  fz.slots_below = slots_below;
  fz.slots_above = slots_above;

  // Principal axis and slice order.
  const Vec3& d = fz.view_dir;
  int k = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(d[a]) > std::fabs(d[k])) k = a;
  set_axis(fz, k, d[k] < 0);

  // Projected cell extremes (the served slots' cells span [phi - below, N + above + phi) along i
  // and j).
  const double c_lo = phi - slots_below, c_add = phi + slots_above;
  double umin = std::numeric_limits<double>::infinity(), umax = -umin, wmin = umin, wmax = -umin;
  auto extend = [&](double u, double w) {
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    wmin = std::min(wmin, w);
    wmax = std::max(wmax, w);
  };
  if (!v.perspective) {
    const Vec3 ds = {d[fz.axis_i], d[fz.axis_j], std::fabs(d[fz.axis_k])};
    fz.si = -ds[0] / ds[2];
    fz.sj = -ds[1] / ds[2];
    for (int kk : {0, fz.Nk - 1})
      for (double i : {c_lo, fz.Ni + c_add})
        for (double j : {c_lo, fz.Nj + c_add}) extend(i + fz.si * kk, j + fz.sj * kk);
  } else {
    // Every ray must share the principal axis: for all corners, the k-component of the
    // direction from the eye is positive and the largest.
    for (int kk : {0, fz.Nk - 1})
      for (int i : {0, fz.Ni - 1})
        for (int j : {0, fz.Nj - 1}) {
          const double dk = kk - fz.k0, di = i - fz.ei, dj = j - fz.ej;
          if (!(dk > 0) || std::fabs(di) > dk || std::fabs(dj) > dk) refuse_perspective(v, dims, file);
        }
    for (int kk : {0, fz.Nk - 1}) {
      const double sg = fz.sigma(kk);
      for (double i : {c_lo, fz.Ni + c_add})
        for (double j : {c_lo, fz.Nj + c_add}) extend(fz.ei + (i - fz.ei) / sg, fz.ej + (j - fz.ej) / sg);
    }
  }
  // The pixel grid on the cell grid of an anchor slice: there every ray lies on a cell anchor
  // (integer + phi). Parallel: the slice whose cells project furthest to the low side (slice 0,
  // or the last one when the shear is negative), as VolPack's intermediate image is placed;
  // perspective: slice 0, the base plane itself. Moving the volume by whole voxels along i or j
  // then moves the base plane by whole pixels. T is the smallest offset >= -min with
  // T = -phi - s k_a (mod 1), s k_a the anchor slice's shift.
  const double ki = fz.perspective || fz.si >= 0 ? 0 : fz.Nk - 1, kj = fz.perspective || fz.sj >= 0 ? 0 : fz.Nk - 1;
  fz.Ti = anchored(umin, phi, fz.perspective ? 0 : fz.si * ki);
  fz.Tj = anchored(wmin, phi, fz.perspective ? 0 : fz.sj * kj);
  fz.base_w = static_cast<int>(std::ceil(umax + fz.Ti - 1e-9));
  fz.base_h = static_cast<int>(std::ceil(wmax + fz.Tj - 1e-9));
  set_warp(fz);
  return fz;
}

std::vector<Factorization> factorize_view(const ViewSpec& v, std::array<int, 3> dims, double phi,
                                          const std::string& file, int slots_below, int slots_above) {
  Factorization base;
  set_projection(base, v, dims, file, true);
  const double r = std::sqrt(double(dims[0]) * dims[0] + double(dims[1]) * dims[1] + double(dims[2]) * dims[2]) / 2;
  if (!v.perspective || (base.D > r * 1.0001 && rays_share_one_axis(v, dims)))
    return {factorize(v, dims, phi, file, slots_below, slots_above)};

  // The eye must be outside the volume's box [-1/2, N - 1/2] along some axis.
  const Vec3 e = base.eye_object();
  bool outside = false;
  for (int a = 0; a < 3; ++a) outside |= e[a] < -0.5 || e[a] > dims[a] - 0.5;
  if (!outside) {
    // the eye is at c - D d (d the unit viewing direction): outside once D d_a > dims_a / 2 for some a
    const Vec3& d = base.view_dir;
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double dmin = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
      if (std::fabs(d[a]) > 1e-12 * len) dmin = std::min(dmin, dims[a] / 2.0 / (std::fabs(d[a]) / len));
    const double largest = std::max({dims[0], dims[1], dims[2]});
    std::ostringstream os;
    os << "the eye is inside or on the volume's bounding box (distance " << v.distance << " at yaw " << v.yaw
       << ", pitch " << v.pitch << "): view.distance must be greater than "
       << std::ceil(dmin / largest * 1000) / 1000 << " here";
    throw InputError(file, "view.distance", os.str());
  }

  // The parts: every principal axis and direction an image pixel's ray has.
  bool used[3][2] = {{false, false}, {false, false}, {false, false}};
  for (int y = 0; y < v.image_h; ++y)
    for (int x = 0; x < v.image_w; ++x) {
      const Vec3 d = ray_direction(base, x, y);
      int k = 0;
      for (int a = 1; a < 3; ++a)
        if (std::fabs(d[a]) > std::fabs(d[k])) k = a;
      used[k][d[k] < 0] = true;
    }
  std::vector<Factorization> parts;
  const double c_lo = phi - slots_below, c_add = phi + slots_above;
  for (int k = 0; k < 3; ++k)
    for (int m = 0; m < 2; ++m) {
      if (!used[k][m]) continue;
      Factorization fz = base;
      fz.phi = phi;
      fz.slots_below = slots_below;
      fz.slots_above = slots_above;
      set_axis(fz, k, m == 1);
      // The first slice past the eye's plane; none: the part's rays leave the volume behind. Its
      // rays (|i - ei|, |j - ej| <= k - k0) cannot meet the served cells before k - k0 reaches
      // the eye's distance g from them along i or j, so the part starts there, one voxel short
      // (the apron's rays, |i - ei| <= (h + 1)/h (k - k0), meet them no earlier when h <= g - 1):
      // its base plane then lies where its rays first meet the volume, not on a slice by the eye
      // with a handful of rays. Nothing is lost: no ray of the part has a sample before it.
      auto gap = [](double x, double lo, double hi) { return x < lo ? lo - x : x > hi ? x - hi : 0.0; };
      const double g = std::max(gap(fz.ei, c_lo, fz.Ni + c_add), gap(fz.ej, c_lo, fz.Nj + c_add));
      fz.k_first = std::max({0, int(std::floor(fz.k0)) + 1, int(std::floor(fz.k0 + g - 1))});
      if (fz.k_first > fz.Nk - 1) continue;
      const double h = fz.k_first - fz.k0;  // > 0
      // its rays on slice k_first: |i - ei| <= h, |j - ej| <= h, and one pixel more (the apron)
      double umin = fz.ei - h - 1, umax = fz.ei + h + 1, wmin = fz.ej - h - 1, wmax = fz.ej + h + 1;
      // ... that the served cells of slices k_first .. N_k - 1 project into
      double vu0 = std::numeric_limits<double>::infinity(), vu1 = -vu0, vw0 = vu0, vw1 = -vu0;
      for (int kk : {fz.k_first, fz.Nk - 1}) {
        const double sg = fz.sigma(kk);
        for (double i : {c_lo, fz.Ni + c_add}) {
          const double u = fz.ei + (i - fz.ei) / sg;
          vu0 = std::min(vu0, u), vu1 = std::max(vu1, u);
        }
        for (double j : {c_lo, fz.Nj + c_add}) {
          const double w = fz.ej + (j - fz.ej) / sg;
          vw0 = std::min(vw0, w), vw1 = std::max(vw1, w);
        }
      }
      umin = std::max(umin, vu0), umax = std::min(umax, vu1);
      wmin = std::max(wmin, vw0), wmax = std::min(wmax, vw1);
      if (!(umin < umax && wmin < wmax)) continue;
      fz.Ti = anchored(umin, phi, 0);
      fz.Tj = anchored(wmin, phi, 0);
      fz.base_w = static_cast<int>(std::ceil(umax + fz.Ti - 1e-9));
      fz.base_h = static_cast<int>(std::ceil(wmax + fz.Tj - 1e-9));
      if (fz.base_w < 1 || fz.base_h < 1) continue;
      set_warp(fz);
      parts.push_back(fz);
    }
  for (Factorization& f : parts) f.split = true;
  if (parts.empty()) throw InputError(file, "view.distance", "no ray of the image meets the volume");
  return parts;
}

}  // namespace ppconv
