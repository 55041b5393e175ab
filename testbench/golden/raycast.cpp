// The sample-order ray caster (ARCHITECTURE.md §1), the image reference.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "golden/shearwarp.h"
#include "golden/threads.h"
#include "support/work_meter.h"

namespace ppconv {
namespace {

float trilinear(const Volume& v, double x, double y, double z) {
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y)), z0 = int(std::floor(z));
  const double fx = x - x0, fy = y - y0, fz = z - z0;
  double acc = 0;
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const int X = x0 + dx, Y = y0 + dy, Z = z0 + dz;
        if (X < 0 || Y < 0 || Z < 0 || X >= v.dims[0] || Y >= v.dims[1] || Z >= v.dims[2]) continue;
        const double w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
        acc += w * v.at(X, Y, Z);
      }
  return float(acc);
}

}  // namespace

Image raycast(const Volume& vol, const Factorization& fz, const TransferFunction& tf, const RenderOptions& opts,
              int width, int height, uint64_t* samples_out, int threads) {
  Image out(width, height);
  const ClassTable ctab = ClassTable::build(tf, vol.max_value());
  const int levels = opts.raycast_mipmap ? 1 + int(std::floor(std::log2(std::max({vol.dims[0], vol.dims[1], vol.dims[2]})))) : 1;
  const std::vector<Volume> mips = opts.raycast_mipmap ? build_mipmaps(vol, levels) : std::vector<Volume>{};
  const int ss = std::max(1, opts.raycast_supersample);
  // the planes of the principal axis; of each ray's own when the view's rays span several
  // (factorize_view's parts)
  const bool per_ray_axis = fz.perspective && fz.split;
  const Mat3& R = fz.R;
  auto to_obj = [&](const Vec3& q) {  // R^T q
    return Vec3{R[0][0] * q[0] + R[1][0] * q[1] + R[2][0] * q[2], R[0][1] * q[0] + R[1][1] * q[1] + R[2][1] * q[2],
                R[0][2] * q[0] + R[1][2] * q[1] + R[2][2] * q[2]};
  };
  const Vec3 c = fz.eye_frame_origin;
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  // at most one thread per image row (a thread with no row has nothing to do)
  threads = std::max(1, std::min(threads, height));
  std::vector<uint64_t> counts(threads, 0);
  std::atomic<int> next_row{0};  // the rows are handed out one at a time: each pixel's value does not
                                 // depend on which thread computes it

  auto sample_at = [&](const Vec3& p, double footprint) -> float {
    if (mips.empty() || footprint <= 1.0) return trilinear(vol, p[0], p[1], p[2]);
    const double lod = std::min(std::log2(footprint), double(levels - 1));
    const int l0 = int(std::floor(lod));
    const int l1 = std::min(l0 + 1, levels - 1);
    const double t = lod - l0;
    auto at_level = [&](int l) {
      const double sc = std::ldexp(1.0, -l);
      return trilinear(mips[l], (p[0] + 0.5) * sc - 0.5, (p[1] + 0.5) * sc - 0.5, (p[2] + 0.5) * sc - 0.5);
    };
    const float a = at_level(l0);
    return l1 == l0 ? a : float(a * (1 - t) + at_level(l1) * t);
  };

  auto worker = [&](int t) {
    for (int y = next_row++; y < height; work_done(), y = next_row++)  // (work_done: the progress line)
      for (int x = 0; x < width; ++x) {
        std::array<double, 4> sum{0, 0, 0, 0};
        for (int sy = 0; sy < ss; ++sy)
          for (int sx = 0; sx < ss; ++sx) {
            const double px = x + (sx + 0.5) / ss - 0.5, py = y + (sy + 0.5) / ss - 0.5;
            Vec3 O, dir;
            double fp_per_depth = 0, fp_const = 0;
            if (!fz.perspective) {
              const Vec3 q = to_obj({(px - fz.cx) / fz.s, (py - fz.cy) / fz.s, 0});
              O = {c[0] + q[0], c[1] + q[1], c[2] + q[2]};
              dir = to_obj({0, 0, 1});
              fp_const = 1.0 / fz.s;
            } else {
              const Vec3 e = fz.eye_object();
              O = e;
              dir = to_obj({(px - fz.cx) / fz.f, (py - fz.cy) / fz.f, 1});
              fp_per_depth = 1.0 / fz.f;  // voxels per pixel at unit eye depth (dir has z_e = 1)
            }
            int ka = fz.axis_k;
            bool mirror = fz.mirror_k;
            if (per_ray_axis) {
              ka = 0;
              for (int a = 1; a < 3; ++a)
                if (std::fabs(dir[a]) > std::fabs(dir[ka])) ka = a;
              mirror = dir[ka] < 0;
            }
            const int nplanes = vol.dims[ka];
            double C[3] = {0, 0, 0}, A = 0;
            const double dlen = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
            const double aexp = opts.opacity_correction ? dlen / std::fabs(dir[ka]) / (fz.perspective ? 1.0 : 1.0) : 1.0;
            for (int n = 0; n < nplanes && A < 1.0; ++n) {
              const int plane = mirror ? nplanes - 1 - n : n;
              const double tt = (plane - O[ka]) / dir[ka];
              if (!(tt > 0) && fz.perspective) continue;
              const Vec3 p = {O[0] + tt * dir[0], O[1] + tt * dir[1], O[2] + tt * dir[2]};
              bool inside = true;
              for (int a = 0; a < 3; ++a)
                if (a != ka && !(p[a] >= -0.5 && p[a] < vol.dims[a] - 0.5)) inside = false;
              if (!inside) continue;
              ++counts[t];
              const double footprint = fz.perspective ? tt * fp_per_depth : fp_const;
              const auto rgba = ctab.lookup(sample_at(p, footprint));
              double al = rgba[3];
              if (al <= 0) continue;
              if (aexp != 1.0) al = 1.0 - std::pow(1.0 - std::min(al, 1.0), aexp);
              const double w = (1 - A) * al;
              for (int ch = 0; ch < 3; ++ch) C[ch] += w * rgba[ch];
              A += w;
            }
            for (int ch = 0; ch < 3; ++ch) sum[ch] += C[ch];
            sum[3] += A;
          }
        auto& o = out.at(x, y);
        for (int ch = 0; ch < 4; ++ch) o[ch] = float(sum[ch] / (ss * ss));
      }
  };
  WorkPhase phase("raycast", "rows", uint64_t(height));
  run_threads(threads, worker);  // (a thread the system refuses: the others render its rows)
  if (samples_out) {
    *samples_out = 0;
    for (auto n : counts) *samples_out += n;
  }
  return out;
}

}  // namespace ppconv
