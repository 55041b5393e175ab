// ppconv — the view and its shear-warp factorisation (ARCHITECTURE.md §1, 2.2).
//
// Conventions (also in the README):
//  - object space: voxel (x, y, z) centred at integer coordinates, centre c = (dims - 1)/2;
//  - eye frame: q = R (p - c), R = Rx(pitch) * Ry(yaw); the eye looks along +z_e, x_e to the
//    right, y_e down (image row 0 at the top); for perspective the eye is at z_e = -D with
//    D = view.distance * (largest side);
//  - image: pixel centres at integers, the volume centre at ((W-1)/2, (H-1)/2). Parallel:
//    x = cx + s q_x with s = min(W, H) / |dims| (the bounding sphere fits). Perspective:
//    x = cx + f q_x / (q_z + D) with f chosen so that the bounding sphere fits.
//  - sheared object space (i, j, k): k is the principal axis, (i, j) the next two in cyclic
//    order (k = z: i = x, j = y; k = x: i = y, j = z; k = y: i = z, j = x); k is mirrored when
//    the eye is on its high side, so that slice 0 is the front slice, the base plane.
//  - each slice k maps base-plane pixel u to slice coordinate i = A(k) u + B_i(k) (and w to j
//    with the same A); A = sigma(k) = 1 - k/k_0 for perspective (k_0 < 0), 1 for parallel; a part
//    of a view (factorize_view) starts at slice k_first, sigma(k) = (k - k_0)/(k_first - k_0).
#pragma once
#include <array>
#include <string>
#include <vector>

namespace ppconv {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<std::array<double, 3>, 3>;
using Mat34 = std::array<std::array<double, 4>, 3>;

struct ViewSpec {
  bool perspective = false;
  double yaw = 0, pitch = 0;  // degrees
  double distance = 2.0;      // eye to centre, in units of the largest side
  int image_w = 256, image_h = 256;
};

struct Factorization {
  bool perspective = false;
  std::array<int, 3> dims{0, 0, 0};  // object X, Y, Z
  int axis_i = 0, axis_j = 1, axis_k = 2;
  bool mirror_k = false;
  int Ni = 0, Nj = 0, Nk = 0;  // sheared dims
  double phi = -0.5;           // cell anchor of the kernel (see Kernel::phi)
  double si = 0, sj = 0;       // parallel shear per slice
  double ei = 0, ej = 0, k0 = 0;  // perspective eye in sheared object space (k0 < 0)
  double Ti = 0, Tj = 0;       // base-plane offsets (on an anchor slice's cell grid)
  // the slots served along i and j: [-slots_below, N - 1 + slots_above] (0, 0: the paper's)
  int slots_below = 0, slots_above = 0;
  int base_w = 0, base_h = 0;  // base-plane size
  Mat34 view{};                // object (x,y,z,1) -> image (x w, y w, w)
  Mat3 warp{};                 // base plane (u, w, 1) -> image (x w, y w, w)
  Vec3 view_dir{};             // object-space viewing direction (eye to centre)

  // A part of a view whose rays span several principal axes (factorize_view): the rays whose
  // principal axis is axis_k, in the direction mirror_k gives (split: owns_ray tests each ray,
  // even when one part remains). Its first slice k_first is past the eye's plane and where its
  // rays can first meet the served cells; the base plane lies on it, and the slices before it
  // carry no samples.
  bool split = false;
  int k_first = 0;

  double sigma(int k) const {
    if (!perspective) return 1.0;
    return k_first == 0 ? 1.0 - k / k0 : (k - k0) / (k_first - k0);
  }
  double sigma_max() const { return sigma(Nk - 1); }
  double A(int k) const { return sigma(k); }
  double Bi(int k) const;
  double Bj(int k) const;
  // Object point -> sheared (i, j, k) and back.
  Vec3 to_sheared(const Vec3& p) const;
  Vec3 to_object(const Vec3& s) const;
  // Projections, returning image (x, y).
  std::array<double, 2> project(const Vec3& object_point) const;
  std::array<double, 2> warp_point(double u, double w) const;
  std::array<double, 2> unwarp_point(double x, double y) const;  // image -> base plane
  // Object-space eye position (perspective only).
  Vec3 eye_object() const;
  Vec3 eye_frame_origin{};  // c
  Mat3 R{};                 // eye-frame rotation
  double D = 0, f = 0, s = 0, cx = 0, cy = 0;
};

// Whether this part renders the ray of image point (x, y): its principal axis (the largest
// component of its object-space direction; a tie goes to the lower axis) and direction are the
// part's. A single-part factorisation owns every ray.
bool owns_ray(const Factorization& fz, double x, double y);
// The object-space direction of the ray through image point (x, y) (perspective: from the eye).
Vec3 ray_direction(const Factorization& fz, double x, double y);

// Factorises the view for a volume. phi is the kernel's cell anchor. The base plane covers the
// cells of the slots served along i and j, [-slots_below, N - 1 + slots_above] (0, 0: the
// paper's slots, those in the volume; the kernel's above and below: the border slots, every
// slot whose taps touch the volume). Its pixel grid lies on the cell grid of an anchor slice
// (view.cpp), so that moving the volume by whole voxels moves the base plane by whole pixels.
// Throws InputError (naming `file` and the view.* field) when the eye is inside or too close to
// the volume, i.e. when the rays do not all share one principal axis.
Factorization factorize(const ViewSpec& v, std::array<int, 3> dims, double phi, const std::string& file,
                        int slots_below = 0, int slots_above = 0);

// The view as one or more parts (ARCHITECTURE.md §1, "A view in parts"). One part, equal to factorize()'s, when
// every ray shares one principal axis; otherwise (a perspective eye near the volume or off its
// axes) one part per principal axis and direction that an image pixel's ray has, each with its
// own factorisation, slice order and base plane: the rectangle of its rays on its first slice
// (those whose principal axis is its own, and a one-pixel apron beyond the seams, so that the
// warp has whole footprints there) that the served cells project into. Throws InputError when
// the eye is inside or on the volume's bounding box.
std::vector<Factorization> factorize_view(const ViewSpec& v, std::array<int, 3> dims, double phi,
                                          const std::string& file, int slots_below = 0, int slots_above = 0);
// The part that renders the ray of image pixel (x, y), or -1 when none does (a ray that meets no
// served cell's part).
int ray_part(const std::vector<Factorization>& parts, double x, double y);

Mat3 invert(const Mat3& m);

}  // namespace ppconv
