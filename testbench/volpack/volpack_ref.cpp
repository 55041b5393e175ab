// ppconv — VolPack reference renderer (see volpack_ref.h).
//
// VolPack's conventions, from its sources (vp_view.c, vp_renderA.c, vp_compA*.c, vp_warpA*.c)
// and checked with phantoms (single-voxel centroids agree with Factorization::project to
// < 0.07 px, zero mean; the residue is VolPack's 64-entry warp weight table):
//  - voxel index n of an axis is sampled at object coordinate n, as in ppconv; but the fixed
//    "prematrix" maps the volume to the unit cube about dims/2, not about the centre voxel
//    (dims-1)/2: half a voxel off. VP_MODEL adds the half voxel back (and undoes the 1/maxdim
//    scale), so that world coordinates are ppconv's p - c.
//  - the eye frame (VP_VIEW output) is ppconv's: x right, y down (image row 0 is the top row,
//    the warp writes scanline y = 0 first), looking along +z (vpWindow's near plane is at the
//    smaller z). So VP_VIEW is ppconv's rotation R = Rx(pitch) Ry(yaw) itself, no flip.
//  - the viewport maps the window [left, right] onto image x in [0, W] with output pixel x
//    sampled at x: the window centre falls at W/2, half a pixel right of (and below) the
//    image centre (W-1)/2. The window is chosen as [-cx/s, (W-cx)/s] x [-cy/s, (H-cy)/s] so
//    that image x = cx + s q_x exactly: the half pixel is absorbed by the window.
//  - no shading: a lookup shader indexed by the density field gives the colour 255 c(s);
//    the classifier table gives alpha(s). Both are ppconv's transfer function at 0..255.
//  - VolPack quantises each voxel's alpha to floor(255 alpha)/255 and corrects it for the
//    slice thickness with 1 - (1 - a)^L, L = sqrt(1 + shear_i^2 + shear_j^2), before
//    interpolating alpha and alpha*colour bilinearly in the slice. Its final image is 8 bits
//    per channel (truncated), premultiplied: we return byte / 255.
#include "volpack/volpack_ref.h"

#include <volpack.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace ppconv {
namespace {

constexpr int kMaxDensity = 255;  // 8-bit volumes: VolPack's density field max

std::string error_text(vpResult code) {
  const char* s = vpGetErrorString(code);
  return s ? std::string(s) : "error code " + std::to_string(code);
}

// Owns a vpContext; every VolPack call goes through check().
class Context {
 public:
  Context() : vpc_(vpCreateContext()) {
    if (!vpc_) throw std::runtime_error("volpack: vpCreateContext failed");
  }
  ~Context() { vpDestroyContext(vpc_); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  vpContext* get() const { return vpc_; }
  void check(vpResult r, const char* call) const {
    if (r != VP_OK) throw std::runtime_error(std::string("volpack: ") + call + ": " + error_text(r));
  }

 private:
  vpContext* vpc_;
};

void set_matrix(const Context& ctx, int which, vpMatrix4 m) {
  ctx.check(vpCurrentMatrix(ctx.get(), which), "vpCurrentMatrix");
  ctx.check(vpSetMatrix(ctx.get(), m), "vpSetMatrix");
}

// Object -> image mapping of ppconv's parallel view, expressed with VolPack's matrices.
void set_view(const Context& ctx, const Factorization& fz, const ViewSpec& view) {
  const auto& d = fz.dims;
  const double maxdim = std::max({d[0], d[1], d[2]});

  // VolPack applies prematrix P(p) = (p - dims/2) / maxdim first. world = maxdim P(p) + 1/2
  // = p - (dims - 1)/2 = p - c.
  vpMatrix4 model = {{maxdim, 0, 0, 0.5}, {0, maxdim, 0, 0.5}, {0, 0, maxdim, 0.5}, {0, 0, 0, 1}};
  set_matrix(ctx, VP_MODEL, model);

  // Eye frame q = R (p - c): ppconv's and VolPack's eye frames coincide.
  vpMatrix4 eye = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 1}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) eye[r][c] = fz.R[r][c];
  set_matrix(ctx, VP_VIEW, eye);

  // Window: image x = W/2 (1 + (2 q_x - (l + r)) / (r - l)) must equal cx + s q_x, hence
  // l = -cx/s, r = (W - cx)/s (same for y with H, cy). Depth only orders the slices (no depth
  // cueing): the bounding sphere, |q| <= |dims|/2, lies between near and far.
  const double radius = 0.5 * std::sqrt(double(d[0]) * d[0] + double(d[1]) * d[1] + double(d[2]) * d[2]) + 1.0;
  ctx.check(vpCurrentMatrix(ctx.get(), VP_PROJECT), "vpCurrentMatrix");
  ctx.check(vpIdentityMatrix(ctx.get()), "vpIdentityMatrix");
  ctx.check(vpWindow(ctx.get(), VP_PARALLEL, -fz.cx / fz.s, (view.image_w - fz.cx) / fz.s, -fz.cy / fz.s,
                     (view.image_h - fz.cy) / fz.s, -radius, radius),
            "vpWindow");
  ctx.check(vpCurrentMatrix(ctx.get(), VP_MODEL), "vpCurrentMatrix");
}

void validate(const Volume& vol, const ViewSpec& view) {
  if (vol.bits != 8)
    throw std::runtime_error("volpack: only 8-bit volumes are supported (volume has " + std::to_string(vol.bits) +
                             " bits)");
  if (view.perspective)
    throw std::runtime_error("volpack: perspective views are not supported (VolPack renders parallel views only)");
  for (int a = 0; a < 3; ++a)
    if (vol.dims[a] < 1 || vol.dims[a] > VP_MAX_VOLUME_DIM)
      throw std::runtime_error("volpack: volume dimensions must be in 1.." + std::to_string(VP_MAX_VOLUME_DIM));
  if (vol.data.size() != static_cast<size_t>(vol.dims[0]) * vol.dims[1] * vol.dims[2])
    throw std::runtime_error("volpack: volume data size does not match its dimensions");
  if (vol.data.size() * sizeof(uint16_t) > static_cast<size_t>(INT_MAX))
    throw std::runtime_error("volpack: volume too large for VolPack (more than 2^31 bytes)");
  // VolPack stores the scanline size in bytes as a short.
  if (view.image_w < 1 || view.image_h < 1 || view.image_w * 4 > SHRT_MAX)
    throw std::runtime_error("volpack: image width must be in 1.." + std::to_string(SHRT_MAX / 4));
  for (uint16_t v : vol.data)
    if (v > kMaxDensity) throw std::runtime_error("volpack: voxel value above 255 in an 8-bit volume");
}

}  // namespace

VolpackResult volpack_render(const Volume& vol, const TransferFunction& tf, const ViewSpec& view,
                             VolpackPath path, int repeats, double max_ray_opacity) {
  validate(vol, view);
  const Factorization fz = factorize(view, vol.dims, -0.5, "volpack");

  // Voxel: one 2-byte field holding the density. VolPack's lookup shader needs a 2-byte
  // colour-index field; the same field is the classifier's parameter.
  std::vector<uint16_t> voxels(vol.data);
  std::vector<float> opacity(kMaxDensity + 1), color(3 * (kMaxDensity + 1));
  for (int s = 0; s <= kMaxDensity; ++s) {
    // VolPack indexes its correction table with int(255 alpha): alpha must stay in [0, 1].
    opacity[s] = static_cast<float>(std::clamp(tf.alpha_at(s), 0.0, 1.0));
    const auto c = tf.color_at(s);
    for (int ch = 0; ch < 3; ++ch) color[3 * s + ch] = static_cast<float>(255.0 * std::clamp(c[ch], 0.0, 1.0));
  }

  const int W = view.image_w, H = view.image_h;
  std::vector<unsigned char> rgba(static_cast<size_t>(W) * H * 4);

  Context ctx;
  vpContext* vpc = ctx.get();
  const int X = vol.dims[0], Y = vol.dims[1], Z = vol.dims[2];
  const int vsize = static_cast<int>(sizeof(uint16_t));
  ctx.check(vpSetVolumeSize(vpc, X, Y, Z), "vpSetVolumeSize");
  ctx.check(vpSetVoxelSize(vpc, vsize, 1, 1, 1), "vpSetVoxelSize");
  ctx.check(vpSetVoxelField(vpc, 0, vsize, 0, kMaxDensity), "vpSetVoxelField");
  ctx.check(vpSetRawVoxels(vpc, voxels.data(), static_cast<int>(voxels.size()) * vsize, vsize,
                           X * vsize, X * Y * vsize),
            "vpSetRawVoxels");
  ctx.check(vpSetClassifierTable(vpc, 0, 0, opacity.data(), static_cast<int>(opacity.size() * sizeof(float))),
            "vpSetClassifierTable");
  ctx.check(vpSetLookupShader(vpc, 3, 1, 0, color.data(), static_cast<int>(color.size() * sizeof(float)), 0, nullptr, 0),
            "vpSetLookupShader");
  // Keep every voxel with nonzero opacity, and by default let rays run to full opacity (VolPack
  // only stops a ray once its float opacity reaches VP_MAX_RAY_OPACITY).
  ctx.check(vpSetd(vpc, VP_MIN_VOXEL_OPACITY, 0.0), "vpSetd(VP_MIN_VOXEL_OPACITY)");
  ctx.check(vpSetd(vpc, VP_MAX_RAY_OPACITY, max_ray_opacity), "vpSetd(VP_MAX_RAY_OPACITY)");
  ctx.check(vpEnable(vpc, VP_DEPTH_CUE, 0), "vpEnable(VP_DEPTH_CUE)");
  ctx.check(vpEnable(vpc, VP_SHADOW, 0), "vpEnable(VP_SHADOW)");
  set_view(ctx, fz, view);
  ctx.check(vpSetImage(vpc, rgba.data(), W, H, W * 4, VP_RGBA), "vpSetImage");

  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };

  VolpackResult res;
  if (path == VolpackPath::classified) {
    const auto t0 = Clock::now();
    ctx.check(vpClassifyVolume(vpc), "vpClassifyVolume");
    res.classify_s = seconds(t0, Clock::now());
  }
  res.render_s = std::numeric_limits<double>::infinity();
  for (int rep = 0; rep < std::max(1, repeats); ++rep) {
    const auto t0 = Clock::now();
    const vpResult r = path == VolpackPath::classified ? vpRenderClassifiedVolume(vpc) : vpRenderRawVolume(vpc);
    const auto t1 = Clock::now();
    ctx.check(r, path == VolpackPath::classified ? "vpRenderClassifiedVolume" : "vpRenderRawVolume");
    res.render_s = std::min(res.render_s, seconds(t0, t1));
  }

  // VP_RGBA: 8-bit premultiplied RGBA, row 0 at the top, as ppconv's Image.
  res.image = Image(W, H);
  for (size_t i = 0; i < res.image.px.size(); ++i)
    for (int ch = 0; ch < 4; ++ch) res.image.px[i][ch] = rgba[4 * i + ch] / 255.0f;
  return res;
}

}  // namespace ppconv
