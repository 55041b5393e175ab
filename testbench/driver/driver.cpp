#include "driver/driver.h"

#include <algorithm>
#include <cmath>

#include "golden/composite.h"
#include "golden/dda.h"

namespace ppconv {
namespace {

long floordiv(long a, long b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
long mod(long a, long b) { return ((a % b) + b) % b; }

}  // namespace

Layout Layout::for_volume(const std::array<int, 3>& dims, int Np, int M, bool border) {
  Layout L;
  L.Np = Np;
  for (int a = 0; a < 3; ++a) {
    const int need = dims[size_t(a)] + (border ? M - 1 : 0);
    L.ext[size_t(a)] = (need + Np - 1) / Np * Np;
  }
  return L;
}

void load_banks(const Volume& vol, const Layout& L, std::vector<uint16_t*>& banks) {
  // Layout::bank and Layout::word row by row: along a row m_s = (x + y + z) mod X_p steps by one
  // and wraps at X_p (a multiple of N_p), so its bank m_s mod N_p and its word offset m_s / N_p
  // step without a division per voxel.
  const long X = L.ext[0], row_words = X / L.Np, slice_words = X * L.ext[1] / L.Np;
  for (int z = 0; z < vol.dims[2]; ++z)
    for (int y = 0; y < vol.dims[1]; ++y) {
      const long ms = (long(y) + z) % X;
      long bank = ms % L.Np, q = ms / L.Np, left = X - ms;  // left: voxels to the wrap
      const long base = long(y) * row_words + long(z) * slice_words;
      const uint16_t* v = &vol.data[(size_t(z) * size_t(vol.dims[1]) + size_t(y)) * size_t(vol.dims[0])];
      for (int x = 0; x < vol.dims[0]; ++x) {
        banks[size_t(bank)][base + q] = v[x];
        if (--left == 0) {
          bank = q = 0;
          left = X;
        } else if (++bank == L.Np) {
          bank = 0;
          ++q;
        }
      }
    }
}

FrameProgram program_frame(const FrameSpec& f) {
  using namespace hw;
  const CoreParams& P = *f.core;
  const Factorization& fz = *f.fz;
  const Layout& L = f.layout;
  FrameProgram out;
  auto& R = out.reg;
  const int Np = P.Np, M = P.M, below = P.below, above = P.above;
  const int axis[3] = {fz.axis_i, fz.axis_j, fz.axis_k};
  const int d = fz.mirror_k ? -1 : 1;
  // (the weight tables hold the core's M weights a phase: a kernel with more taps has no room)
  if (f.kernel.M > M)
    throw DriverError(f.kernel.kind == KernelKind::box ? "kernel.width" : "kernel.name",
                      "M = " + std::to_string(f.kernel.M) + " taps exceed the core's " + std::to_string(M) +
                          " (at most " + std::to_string(kMaxTaps) + " at the hardware levels)");
  const long ext_i = L.ext[size_t(axis[0])], ext_j = L.ext[size_t(axis[1])];
  // A part that starts past the eye streams only the slices from the first its k-taps read
  // (s0): the sub-volume of sheared slices s0 .. N_k - 1, N_k - s0 slices. Mirrored, those are
  // the real slices 0 .. N_k - 1 - s0 (the volume cut short); otherwise real s0 .. N_k - 1.
  //
  // A window of slices first .. last streams the slices its k-taps read, s0 = first + the first
  // tap offset .. s1 = last + the last tap offset (within the volume); the real slices z0 ..
  // (mirrored: z0 = N_k - 1 - s0, down).
  const bool window = f.window_first >= 0;
  const int off_k = f.kernel.first_tap_offset();
  const long s0_full = first_streamed_slice(fz, f.kernel);
  long s0 = s0_full, s1 = fz.Nk - 1;
  if (window) {
    if (f.window_first < fz.k_first || f.window_last < f.window_first || f.window_last >= fz.Nk)
      throw DriverError("--window-slices", "the window " + std::to_string(f.window_first) + ":" +
                                               std::to_string(f.window_last) + " is not within the frame's slices " +
                                               std::to_string(fz.k_first) + ":" + std::to_string(fz.Nk - 1));
    s0 = std::max<long>(s0, f.window_first + off_k);
    s1 = std::min<long>(s1, f.window_last + off_k + f.kernel.M - 1);
    out.window_first = f.window_first;
    out.window_last = f.window_last;
  }
  out.first_slice = int(s0);
  const long Nk = s1 - s0 + 1;
  const long z0 = fz.mirror_k ? fz.Nk - 1 - s0 : s0;
  if (std::max(ext_i, ext_j) > P.V_max || Nk > P.V_max)
    throw DriverError("hardware.V", "the volume's extents exceed the core's largest side " + std::to_string(P.V_max));
  if (fz.base_w > P.base_max || fz.base_h > P.base_max)
    throw DriverError("view.distance", "the base plane " + std::to_string(fz.base_w) + "x" + std::to_string(fz.base_h) +
                                           " exceeds the core's " + std::to_string(P.base_max));
  if (ext_i * ext_j / Np < 4)
    throw DriverError("volume.size", "a slice of " + std::to_string(ext_i * ext_j / Np) +
                                         " cycles is too short for the rendering pipelines' read-modify-write (4 at least)");
  const int blo = f.border ? above : 0, bhi = f.border ? below : 0;
  R[FAULT] = f.fault;
  R[ORDER] = d < 0;
  R[EXT_I] = ext_i;
  R[EXT_J] = ext_j;
  R[EXT_K] = Nk;
  R[N_I] = fz.Ni;
  R[N_J] = fz.Nj;
  R[N_K] = Nk;
  R[SLOT_LO] = -blo;
  R[SLOT_HI_I] = fz.Ni - 1 + bhi;
  R[SLOT_HI_J] = fz.Nj - 1 + bhi;
  R[ROW_CYCLES] = ext_i / Np;
  R[SLICE_CYCLES] = ext_i * ext_j / Np;
  // The rotation: bank (x + y + z) mod N_p of virtual pipeline p must be p (d = +1) or N_p - 1 - p.
  // (bank (i + j + z) mod N_p with z = s0 + the stream's slice: the rotation starts at s0)
  // (mirrored, the stream's slice k' is the real slice z0 - k'; the rotation is then 1 - z0)
  // A window's stream starts with the rotation a full run has at its slice s0: the full run's
  // first rotation (s0_full's, below N_p) plus one for each slice before (every slice moves it by
  // one), so that its pipelines read the same words in the same cycles as a full run's.
  const long z0_full = fz.mirror_k ? fz.Nk - 1 - s0_full : s0_full;
  const long c0 = mod((d > 0 ? mod(z0_full, Np) : mod(1 - z0_full, Np)) + (s0 - s0_full), ext_i);
  // The preamble: the chains of slice 0's first slots start before it (k-chains of slot 0 on
  // slice -below; j-chains of its lowest or highest slot in the rows before, ARCHITECTURE.md).
  long start = -long(below) * ext_j;
  if (d > 0) start -= blo + below;
  else start += std::min<long>(0, ext_j - fz.Nj - bhi - above);
  const long start_k = floordiv(start, ext_j), start_row = start - start_k * ext_j;
  R[START_K] = start_k;
  R[START_ROW] = start_row;
  R[START_ROT] = mod(start_row + start_k + c0, ext_i);
  R[PREAMBLE] = -start * (ext_i / Np);
  // The address generator's constants (equations 10-12 with the volume's extents).
  const long Xp = L.ext[0];
  const long coef[3] = {0, Xp / Np, Xp * L.ext[1] / Np};
  const long CI = coef[axis[0]], CJ = coef[axis[1]], CK = coef[axis[2]];
  const long jump = mod(2 - ext_j, ext_i);
  R[SKEW_MOD] = Xp;
  R[ADDR_CI] = CI;
  R[ADDR_CI_WRAP] = CI * ext_i;
  R[ADDR_MS_WRAP] = ext_i % Xp;
  R[ADDR_ROW_BASE] = d * CJ;
  R[ADDR_SLICE_BASE] = -d * CJ * (ext_j - 1) + d * CK;
  R[ADDR_SLICE_CI] = -d * CI * jump;
  R[ADDR_SLICE_MS] = mod(d * (2 - ext_j - jump), Xp);
  R[ADDR_JUMP] = jump;
  const long vi0 = mod(-c0, ext_i), ri0 = d > 0 ? vi0 : ext_i - 1 - vi0;
  const long rj0 = d > 0 ? 0 : ext_j - 1, zk0 = z0;
  R[ADDR_VI0] = vi0;
  R[ADDR_CI0] = CI * ri0;
  R[ADDR_MS0] = mod(ri0 + rj0 + zk0, Xp);
  R[ADDR_BASE0] = CJ * rj0 + CK * zk0;
  // The weight generator and the k-sample's phase.
  const KernelKind kk = f.kernel.kind;
  R[WEIGHT_MODE] = f.kernel.antialiasing() ? WEIGHT_TABLE : kk == KernelKind::box ? WEIGHT_BOX : WEIGHT_LAGRANGE;
  const int Pb = P.fmt.phase_bits;
  R[K_PHASE] = k_phase(f.kernel, Pb);
  R[BASE_W] = fz.base_w;
  R[BASE_H] = fz.base_h;
  for (uint32_t a = 0; a < kScalarCount; ++a) out.writes.emplace_back(a, uint64_t(R[a]));
  // The per-slice table: golden's host-side DDA constants.
  const int F = P.dda_frac_bits;
  const int64_t lim = int64_t(1) << (P.dda_bits - 1);
  std::vector<SliceDDA> slices;
  for (int k = 0; k < int(Nk); ++k) {  // (the streamed slices, from s0)
    SliceDDA s = slice_dda(fz, f.kernel, F, k + int(s0));
    if (window && (k + s0 < f.window_first || k + s0 > f.window_last) && s.D > 0) {
      // A streamed slice outside the window: convolved (the window's k-taps read it) but not
      // composited. Its slot-0 boundary moves whole base-plane pixels, past the ray of its last
      // slot (SLOT_HI_I): every slot keeps its remainder, so its enable and phase and the weights
      // the i- and j-groups use, but its ray lies left of the base plane (u < 0) and the core's
      // base-plane test disables it.
      const int64_t one = int64_t(1) << F;
      const int64_t top = s.T0i + int64_t(R[SLOT_HI_I]) * s.D;
      const int64_t ray_top = (top + one - 1) >> F;  // ceil(top / 2^F), as the DDA rounds
      if (ray_top >= 0) s.T0i -= (ray_top + 1) * one;
    }
    for (int64_t v : {s.T0i, s.T0j, s.D, s.A})
      if (v >= lim || v < -lim)
        throw DriverError("view.distance", "slice " + std::to_string(k + s0) + "'s DDA constants (sigma " +
                                               std::to_string(fz.sigma(k + int(s0))) + ", T0 " + std::to_string(std::ldexp(double(s.T0i), -F)) +
                                               ", " + std::to_string(std::ldexp(double(s.T0j), -F)) + ") exceed the core's " +
                                               std::to_string(P.dda_bits) + "-bit DDA");
    const uint32_t a = kSliceTable + 4u * uint32_t(k);
    out.writes.emplace_back(a + SLICE_T0I, uint64_t(s.T0i));
    out.writes.emplace_back(a + SLICE_T0J, uint64_t(s.T0j));
    out.writes.emplace_back(a + SLICE_D, uint64_t(s.D));
    out.writes.emplace_back(a + SLICE_A, uint64_t(s.A));
    slices.push_back(s);
  }
  // The transfer-function table.
  const auto lut = fixed_lut(P.fmt, *f.transfer);
  for (size_t e = 0; e < lut.size(); ++e) {
    const auto& x = lut[e];
    out.writes.emplace_back(kLut + 2u * uint32_t(e), uint64_t(x[0]) | (uint64_t(x[1]) << 32));
    out.writes.emplace_back(kLut + 2u * uint32_t(e) + 1, uint64_t(x[2]) | (uint64_t(x[3]) << 32));
  }
  // The aa- kernels' weight tables: every phase of every slice.
  if (f.kernel.antialiasing()) {
    if (!P.weight_table) throw DriverError("kernel.name", "the core was built without weight tables");
    const int phases = 1 << Pb, words = P.weight_words_per_phase();
    std::vector<int> w(size_t(2 * words), 0);
    for (int k = 0; k < int(Nk); ++k)
      for (int ph = 0; ph < phases; ++ph) {
        std::fill(w.begin(), w.end(), 0);
        fixed_weights(f.kernel, ph, Pb, slices[size_t(k)].inv_sigma(), P.fmt.weight_frac_bits, w.data());
        for (int q = 0; q < words; ++q)
          out.writes.emplace_back(kWeightTable + uint32_t((k * phases + ph) * words + q),
                                  uint64_t(uint32_t(w[size_t(2 * q)])) | (uint64_t(uint32_t(w[size_t(2 * q + 1)])) << 32));
      }
  }
  (void)M;
  return out;
}

}  // namespace ppconv
