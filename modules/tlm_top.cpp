#include "modules/tlm_top.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <limits>
#include <sstream>
#if defined(__linux__)
#include <pthread.h>
#endif

namespace ppconv::arch {

long tlm_group_latency(const Geometry& g, int axis) { return g.A + long(g.M - 1) * (1 + g.period(axis)) + 1; }

long tlm_drain_cycles(const Geometry& g) {
  return tlm_group_latency(g, kI) + tlm_group_latency(g, kJ) + tlm_group_latency(g, kK) + kTlmDeskewLatency +
         kTlmCompositorLatency;
}

long tlm_latency(const Geometry& g) { return g.preamble_cycles() + TlmBank::kAccessLatency + tlm_drain_cycles(g); }

// ------------------------------------------------------------------ the convolution block

namespace {

// The row kernels of the passes. On x86-64 with GCC they are also compiled for AVX2 and picked
// at load time (the integer results are the same: only the instructions differ). Each comes with
// 64-bit sums (the general case) and 32-bit ones, for a pass whose sums and rounding constant
// provably stay below 2^31 (fits_32 below): the same integers, twice the lanes. The stages' a
// and b are kept in 16 bits when stage_bits() <= 16 (8-bit volumes), else in 32.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define PPCONV_TLM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PPCONV_TLM_CLONES
#endif

// acc[i] += w[i] * v[i] (the i-group: a weight per slot)
PPCONV_TLM_CLONES void mac_u16(int64_t* acc, const int* w, const uint16_t* v, int n) {
  for (int i = 0; i < n; ++i) acc[i] += int64_t(w[i]) * v[i];
}
PPCONV_TLM_CLONES void mac_u16(int32_t* acc, const int* w, const uint16_t* v, int n) {
  for (int i = 0; i < n; ++i) acc[i] += w[i] * int32_t(v[i]);
}

// acc[i] += w * a[i] (the j- and k-groups: one weight per row), for sums A and stage values S
template <class A, class S>
inline void mac_row(A* acc, int64_t w, const S* a, int n) {
  const A wa = A(w);
  for (int i = 0; i < n; ++i) acc[i] += wa * A(a[i]);
}
PPCONV_TLM_CLONES void mac(int64_t* acc, int64_t w, const int32_t* a, int n) { mac_row(acc, w, a, n); }
PPCONV_TLM_CLONES void mac(int32_t* acc, int64_t w, const int32_t* a, int n) { mac_row(acc, w, a, n); }
PPCONV_TLM_CLONES void mac(int64_t* acc, int64_t w, const int16_t* a, int n) { mac_row(acc, w, a, n); }
PPCONV_TLM_CLONES void mac(int32_t* acc, int64_t w, const int16_t* a, int n) { mac_row(acc, w, a, n); }

// out[i] = fit_signed(R(acc[i], shift), bits): a stage's output format (format.h step 4)
template <class S>
inline void stage_row(S* out, const int64_t* acc, int n, int shift, Rounding r, int bits, bool saturate) {
  for (int i = 0; i < n; ++i) out[i] = S(fit_signed(round_shift(acc[i], shift, r), bits, saturate));
}
// The same in 32 bits (shift >= 1, bits <= 31): R is (x + half) >> shift, and fit_signed clamps
// or keeps the low `bits` bits sign-extended.
template <class S>
inline void stage_row(S* out, const int32_t* acc, int n, int shift, Rounding r, int bits, bool saturate) {
  const int32_t half = r == Rounding::nearest ? int32_t(1) << (shift - 1) : 0;
  const int32_t hi = int32_t((uint32_t(1) << (bits - 1)) - 1), lo = -hi - 1;
  if (saturate) {
    for (int i = 0; i < n; ++i) out[i] = S(std::clamp((acc[i] + half) >> shift, lo, hi));
  } else {
    const int up = 32 - bits;
    for (int i = 0; i < n; ++i) out[i] = S(int32_t(uint32_t((acc[i] + half) >> shift) << up) >> up);
  }
}
#define PPCONV_STAGE_OUT(S, A)                                                                      \
  PPCONV_TLM_CLONES void stage_out(S* out, const A* acc, int n, int shift, Rounding r, int bits, \
                                   bool saturate) {                                                 \
    stage_row(out, acc, n, shift, r, bits, saturate);                                               \
  }
PPCONV_STAGE_OUT(int32_t, int64_t)
PPCONV_STAGE_OUT(int32_t, int32_t)
PPCONV_STAGE_OUT(int16_t, int64_t)
PPCONV_STAGE_OUT(int16_t, int32_t)
#undef PPCONV_STAGE_OUT

// out[i] = clamp(R(acc[i], shift), 0, vmax): the k-pass's scalar (format.h step 4)
PPCONV_TLM_CLONES void sample_out(int32_t* out, const int64_t* acc, int n, int shift, Rounding r, int64_t vmax) {
  for (int i = 0; i < n; ++i) out[i] = int32_t(std::clamp<int64_t>(round_shift(acc[i], shift, r), 0, vmax));
}
PPCONV_TLM_CLONES void sample_out(int32_t* out, const int32_t* acc, int n, int shift, Rounding r, int64_t vmax) {
  const int32_t half = r == Rounding::nearest ? int32_t(1) << (shift - 1) : 0, top = int32_t(vmax);
  for (int i = 0; i < n; ++i) out[i] = std::clamp((acc[i] + half) >> shift, 0, top);
}

// Whether a pass's sums fit 32 bits: |sum| <= (sum of |w|) * max |input|, plus R's constant.
bool fits_32(int64_t weight_abs_sum, int64_t max_abs_input, int shift, int bits) {
  if (shift < 1 || bits > 31) return false;
  return weight_abs_sum * max_abs_input + (int64_t(1) << (shift - 1)) < (int64_t(1) << 31);
}

int64_t abs_sum(const int* w, int n) {
  int64_t s = 0;
  for (int l = 0; l < n; ++l) s += std::abs(int64_t(w[l]));
  return s;
}

// A wait for the other thread: a few pauses, then the core to whoever else is runnable (on a busy
// host the thread waited for may be queued behind us).
struct Backoff {
  int n = 0;
  void wait() {
    if (++n < 64) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    } else {
      std::this_thread::yield();
    }
  }
};

// The slices of b the worker may run behind the SystemC thread (beyond the M the k-pass needs).
constexpr int kSlack = 6;
// Base-plane rows per band of the compositing: small enough for the two threads to share the
// work of a slice, large enough that taking a band costs little beside compositing it.
constexpr int kBandRows = 8, kMaxBands = 64;
// The smallest frame (N_i N_j N_k) the convolution block takes a worker thread for by default.
constexpr long kWorkerSlots = 1L << 21;

}  // namespace

TlmConvolution::TlmConvolution(sc_core::sc_module_name name, const Geometry& g, const Prepared& p,
                               const sc_core::sc_time& memory_cycle, HostArena& arena, int threads)
    : sc_module(name),
      socket("socket"),
      geo_(g),
      fz_(p.fz),
      cfg_(p.cfg),
      tm_(memory_cycle),
      comp_(p.cfg.fmt, p.transfer, p.fz.base_w, p.fz.base_h),
      Ni_(p.fz.Ni),
      Nj_(p.fz.Nj),
      Nk_(p.fz.Nk),
      M_(p.cfg.kernel.M),
      off_(p.cfg.kernel.first_tap_offset()),
      ahead_(M_ - 1 + off_) {
  // A worker pays off from about 128^3 slots: a small frame is over before it has started (the
  // host takes up to milliseconds to run a new thread) and does not cover its set-up.
  const bool two = threads == 2 || (threads == 0 && std::thread::hardware_concurrency() >= 2 &&
                                    double(Ni_) * Nj_ * Nk_ >= double(kWorkerSlots));
  const size_t slot_n = size_t(Ni_) * Nj_;
  pad_ = M_;  // margin of zeros on either side of a row: the i-taps never leave it
  stride_ = size_t(Ni_) + 2 * size_t(pad_);
  wi_.assign(size_t(M_) * size_t(Ni_), 0);
  wj_.assign(size_t(M_) * size_t(Nj_), 0);
  const size_t phases = size_t(1) << p.cfg.fmt.phase_bits;
  table_.w.assign(phases * size_t(M_), 0);
  table_.gen_of.assign(phases, 0);
  band_h_ = std::max(kBandRows, (fz_.base_h + kMaxBands - 1) / kMaxBands);
  bands_ = std::max(1, (fz_.base_h + band_h_ - 1) / band_h_);
  band_.reset(new Band[size_t(bands_)]);
  // One thread composites right behind the passes; a worker gets room to run behind.
  R_ = two ? M_ + kSlack : M_;
  // the zeroed slice buffer (its margins stay 0), a and the ring's b, 64-byte aligned parts
  auto part = [](size_t bytes) { return (bytes + 63) / 64 * 64; };
  narrow_ = p.cfg.fmt.stage_bits() <= 16;
  const size_t slice_bytes = part(stride_ * size_t(Nj_) * 2), plane_bytes = part(slot_n * (narrow_ ? 2 : 4));
  unsigned char* store = arena.take(slice_bytes + plane_bytes * size_t(1 + R_));
  slice_ = reinterpret_cast<uint16_t*>(store);
  a_ = store + slice_bytes;
  ring_.resize(size_t(R_));
  for (int n = 0; n < R_; ++n) {
    Slot& sl = ring_[size_t(n)];
    sl.b = store + slice_bytes + plane_bytes * size_t(1 + n);
    sl.ri.reserve(size_t(Ni_));
    sl.rj.resize(size_t(Nj_));
    sl.wk.resize(size_t(M_));
    sl.band_j.resize(size_t(bands_) + 1);
  }
  for (Scratch& t : scratch_) {
    t.acc.assign(size_t(std::max(Ni_, 1)), 0);
    t.acc32.assign(size_t(std::max(Ni_, 1)), 0);
    t.sv.assign(size_t(std::max(Ni_, 1)), 0);
    t.bk.assign(size_t(M_), nullptr);
    t.wt.assign(size_t(M_), 0);
  }
  // The samples that composite to nothing: those whose t = R((2^A - Acc_a) alpha, L) (format.h
  // step 6) is 0 on an empty ray (Acc_a = 0). t grows with 2^A - Acc_a, which is at most 2^A,
  // so their t is 0 on every ray, and Acc_c gains R(0 c, A + L - C) = 0: found by compositing
  // each classification index into an empty ray of a probe.
  const Formats& fm = p.cfg.fmt;
  lut_shift_ = fm.voxel_bits - fm.lut_index();
  const int lut_n = 1 << fm.lut_index();
  FixedCompositor probe(fm, p.transfer, lut_n, 1);
  no_op_.assign(size_t(lut_n), 0);
  for (int n = 0; n < lut_n; ++n) {
    probe.composite(n, 0, n << lut_shift_);
    const auto& c = probe.color_acc(n, 0);
    no_op_[size_t(n)] = probe.alpha_acc(n, 0) == 0 && c[0] == 0 && c[1] == 0 && c[2] == 0;
  }
  socket.register_b_transport(this, &TlmConvolution::b_transport);
  if (two) {
    worker_ = std::thread([this] {
#if defined(__linux__)
      pthread_setname_np(pthread_self(), "tlm-compositor");  // as perf and top show it
#endif
      worker();
    });
  }
}

TlmConvolution::~TlmConvolution() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard<std::mutex> lk(m_);
    stop_.store(true);
  }
  cv_.notify_one();
  worker_.join();
}

const int* TlmConvolution::WeightTable::get(const Kernel& kr, int phase, int phase_bits, double inv_s,
                                            int weight_frac_bits) {
  if (inv_s != inv_sigma || gen == 0) {
    inv_sigma = inv_s;
    ++gen;
  }
  int* out = &w[size_t(phase) * size_t(kr.M)];
  if (gen_of[size_t(phase)] != gen) {
    fixed_weights(kr, phase, phase_bits, inv_s, weight_frac_bits, out);
    gen_of[size_t(phase)] = gen;
  }
  return out;
}

void TlmConvolution::b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay) {
  const int V = geo_.V;
  const uint64_t row_bytes = uint64_t(V) * 2, addr = t.get_address();
  if (t.get_command() != tlm::TLM_WRITE_COMMAND) {
    t.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  if (t.get_byte_enable_ptr() || t.get_data_length() != row_bytes || t.get_streaming_width() < row_bytes) {
    t.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  if (addr % row_bytes != 0 || addr / row_bytes >= uint64_t(V) * V) {
    t.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  const long s = long(addr / row_bytes);
  const int k = int(s / V), r = int(s % V);
  row(r, k, reinterpret_cast<const uint16_t*>(t.get_data_ptr()));
  ++rows_;
  // The pipelines keep up with the banks: a row costs no time of its own. The frame's last row
  // leaves through the three groups, the deskew and the compositor.
  if (k == V - 1 && r == V - 1) delay += tm_ * double(tlm_drain_cycles(geo_));
  t.set_response_status(tlm::TLM_OK_RESPONSE);
}

void TlmConvolution::row(int r, int k, const uint16_t* w) {
  const Geometry& g = geo_;
  const int V = g.V;
  if (k < Nk_) {
    const int j = g.real(r);
    if (j < Nj_) {
      // deskew: real slot i holds virtual vi = i (or V - 1 - i), i.e. skew index (vi + rot) mod V
      uint16_t* dst = &slice_[size_t(j) * stride_ + size_t(pad_)];
      const int rot = g.rot(r, k);
      if (g.d > 0) {
        // i = 0 .. from m = rot up, wrapping at V
        const int first = std::min(Ni_, V - rot);
        std::copy(w + rot, w + rot + first, dst);
        std::copy(w, w + (Ni_ - first), dst + first);
      } else {
        // i = 0 .. from m = rot - 1 (mod V) down, wrapping at 0
        const int m0 = rot == 0 ? V - 1 : rot - 1;
        const int first = std::min(Ni_, m0 + 1);
        std::reverse_copy(w + (m0 + 1 - first), w + m0 + 1, dst);
        std::reverse_copy(w + (V - (Ni_ - first)), w + V, dst + first);
      }
      voxels_in_ += uint64_t(Ni_);
    }
  }
  if (r != V - 1) return;
  // Slice k is in: the i- and j-passes of slice k, the k-pass of slice k - ahead.
  if (k < Nk_ + ahead_) slice_step(k);
  if (k == V - 1) {
    for (int kp = V; kp < Nk_ + ahead_; ++kp) slice_step(kp);  // V = N_k and ahead > 0: the drain's slices
    composited_before(Nk_);
    for (Scratch& t : scratch_) samples_ += t.samples;
    frame_done_ = true;
  }
}

// golden-fixed's loop body (shearwarp_fixed.cpp) for slice kp, in the same integer arithmetic:
// the sums run tap by tap over a row (a tap outside the volume has weight 0 against a zero
// margin, i.e. it is skipped, as golden-fixed skips it), then R() and the stage format. The
// k-pass of slice kp - ahead, now ready, is composited band by band (composite_band) by the
// worker, or by this thread when the ring has no room for the next slice.
void TlmConvolution::slice_step(int kp) {
  if (kp < Nk_) {
    // Slot kp mod R held slice kp - R, last used by the k-pass of kp - R - off.
    composited_before(kp - R_ - off_ + 1);
    const int slot = kp % R_;
    set_up_slice(kp, slot);
    i_pass();
    j_pass(slot);
  }
  ready_k_.store(std::min(kp - ahead_, Nk_ - 1), std::memory_order_release);
  if (sleeping_.load()) {
    std::lock_guard<std::mutex> lk(m_);
    cv_.notify_one();
  }
}

void TlmConvolution::set_up_slice(int kp, int slot) {
  const Kernel& kr = cfg_.kernel;
  const int M = M_, off = off_, Ni = Ni_, Nj = Nj_;
  const int W = cfg_.fmt.weight_frac_bits, P = cfg_.fmt.phase_bits, F = cfg_.fmt.dda_frac_bits;
  Slot& sl = ring_[size_t(slot)];
  const SliceDDA s = slice_dda(fz_, kr, F, kp);
  const double inv_sigma = s.inv_sigma();
  const Formats& fm = cfg_.fmt;
  const int SB = fm.stage_bits();
  const int64_t b_max = int64_t(1) << (SB - 1);  // |a|, |b| <= 2^(SB - 1)
  int64_t wi_max = 0, wj_max = 0;                // the largest sums of |w| of a slot
  sl.ri.clear();
  for (int i = 0; i < Ni; ++i) {
    const SlotRay rx = slot_ray(s, s.T0i, i, P);
    // (a ray off the base plane cannot happen)
    if (rx.enabled && rx.ray >= 0 && rx.ray < fz_.base_w) sl.ri.push_back({i, int(rx.ray)});
    const int* w = table_.get(kr, rx.phase, P, inv_sigma, W);
    int64_t sum = 0;
    for (int l = 0; l < M; ++l) {
      const int ii = i + off + l;
      wi_[size_t(l) * Ni + i] = ii >= 0 && ii < Ni ? w[l] : 0;
      sum += std::abs(int64_t(wi_[size_t(l) * Ni + i]));
    }
    wi_max = std::max(wi_max, sum);
  }
  i_32_ = fits_32(wi_max, (int64_t(1) << fm.voxel_bits) - 1, W - fm.guard_bits, SB);
  // The rows' rays, and the rows of each band: band n composites the enabled rows whose ray w is
  // in [n band_h, (n + 1) band_h). Enabled slots serve distinct rays, increasing with j (two
  // enabled slots j < j' on ray w would have remainders r_j = r_j' + (j' - j) D >= D, so j would
  // not be enabled: Fig. 7), so the bands' rows are disjoint runs of j; checked all the same.
  int band = 0;
  int64_t last_ray = std::numeric_limits<int64_t>::min();
  sl.band_j[0] = 0;
  for (int j = 0; j < Nj; ++j) {
    const SlotRay ry = slot_ray(s, s.T0j, j, P);
    sl.rj[size_t(j)] = ry;
    const int* w = table_.get(kr, ry.phase, P, inv_sigma, W);
    std::copy(w, w + M, &wj_[size_t(j) * M]);
    wj_max = std::max(wj_max, abs_sum(w, M));
    if (!ry.enabled || ry.ray < 0 || ry.ray >= fz_.base_h) continue;  // (out of the base plane: cannot happen)
    if (ry.ray <= last_ray)
      SC_REPORT_ERROR("ppconv/tlm/convolution", "two enabled j-slots of a slice serve the same ray");
    last_ray = ry.ray;
    for (const int n = int(ry.ray) / band_h_; band < n;) sl.band_j[size_t(++band)] = j;
  }
  while (band < bands_) sl.band_j[size_t(++band)] = Nj;
  j_32_ = fits_32(wj_max, b_max, W, SB);
  const int* wk = table_.get(kr, k_phase(kr, P), P, inv_sigma, W);
  std::copy(wk, wk + M, sl.wk.begin());
  sl.k_32 = fits_32(abs_sum(wk, M), b_max, W + fm.guard_bits, 31);
}

// i-group: a = R(sum_l w_l v_(i+off+l), W - G)
void TlmConvolution::i_pass() {
  const Formats& fm = cfg_.fmt;
  const int M = M_, Ni = Ni_;
  auto rows = [&](auto* acc, auto* a) {
    for (int j = 0; j < Nj_; ++j) {
      const uint16_t* v = &slice_[size_t(j) * stride_ + size_t(pad_ + off_)];
      std::fill(acc, acc + Ni, 0);
      for (int l = 0; l < M; ++l) mac_u16(acc, &wi_[size_t(l) * Ni], v + l, Ni);
      stage_out(a + size_t(j) * Ni, acc, Ni, fm.weight_frac_bits - fm.guard_bits, fm.rounding, fm.stage_bits(),
                fm.saturate);
    }
  };
  with_stage_types(i_32_, 0, [&](auto* acc, auto* tag) { rows(acc, stage_ptr(a_, tag)); });
}

// j-group: b = R(sum_m w_m a_(j+off+m), W), into the slice's slot
void TlmConvolution::j_pass(int slot) {
  const Formats& fm = cfg_.fmt;
  const int M = M_, off = off_, Ni = Ni_, Nj = Nj_;
  auto rows = [&](auto* acc, const auto* a, auto* b) {
    for (int j = 0; j < Nj; ++j) {
      const int* w = &wj_[size_t(j) * M];
      std::fill(acc, acc + Ni, 0);
      for (int m = std::max(0, -(j + off)); m < std::min(M, Nj - (j + off)); ++m)
        mac(acc, w[m], a + size_t(j + off + m) * Ni, Ni);
      stage_out(b + size_t(j) * Ni, acc, Ni, fm.weight_frac_bits, fm.rounding, fm.stage_bits(), fm.saturate);
    }
  };
  with_stage_types(j_32_, 0, [&](auto* acc, auto* tag) {
    rows(acc, stage_ptr(a_, tag), stage_ptr(ring_[size_t(slot)].b, tag));
  });
}

// k-group over slice k's M slices, s = clamp(R(sum_n w_n b_n, W + G), 0, 2^voxel_bits - 1), then
// the rendering pipelines (classification, compositing), for the rows of one band.
void TlmConvolution::k_band(int k, int band, int t) {
  const Formats& fm = cfg_.fmt;
  const int M = M_, off = off_, Ni = Ni_;
  const int64_t vmax = (int64_t(1) << fm.voxel_bits) - 1;
  const int64_t one_alpha = int64_t(1) << fm.alpha_bits;
  const Slot& sl = ring_[size_t(k % R_)];
  Scratch& sc = scratch_[t];
  // the taps inside the volume: b of slices k + off + n
  const unsigned char** bk = sc.bk.data();
  int64_t* wt = sc.wt.data();
  int taps = 0;
  for (int n = std::max(0, -(k + off)); n < std::min(M, Nk_ - (k + off)); ++n) {
    bk[taps] = ring_[size_t((k + off + n) % R_)].b;
    wt[taps++] = sl.wk[size_t(n)];
  }
  int32_t* sv = sc.sv.data();
  // sv = the samples of row j
  auto samples = [&](size_t row0) {
    with_stage_types(sl.k_32, t, [&](auto* acc, auto* tag) {
      std::fill(acc, acc + Ni, 0);
      for (int n = 0; n < taps; ++n) mac(acc, wt[n], stage_ptr(bk[n], tag) + row0, Ni);
      sample_out(sv, acc, Ni, fm.weight_frac_bits + fm.guard_bits, fm.rounding, vmax);
    });
  };
  for (int j = sl.band_j[size_t(band)]; j < sl.band_j[size_t(band) + 1]; ++j) {
    const SlotRay& ry = sl.rj[size_t(j)];
    if (!ry.enabled || ry.ray < 0 || ry.ray >= fz_.base_h) continue;  // (out of the base plane: cannot happen)
    samples(size_t(j) * Ni);
    const int w = int(ry.ray);
    sc.samples += sl.ri.size();
    const uint8_t* no_op = no_op_.data();
    const int lut_shift = lut_shift_;
    for (const Sample& x : sl.ri) {
      const int32_t sample = sv[x.i];
      if (no_op[sample >> lut_shift]) continue;
      // A ray whose alpha has saturated at 1.0 takes t = R(0 * alpha, L) = 0: compositing would
      // leave it exactly as it is (format.h step 6), whatever the sample.
      if (comp_.alpha_acc(x.u, w) >= one_alpha) continue;
      comp_.composite(x.u, w, sample);
    }
  }
}

bool TlmConvolution::composite_band(int t, int last) {
  last = std::min(last, ready_k_.load(std::memory_order_acquire));
  // the band furthest behind first: it holds the oldest slot of the ring
  int pick = -1, pick_k = last + 1;
  for (int n = 0; n < bands_; ++n) {
    const int k = band_[size_t(n)].next_k.load(std::memory_order_relaxed);
    if (k < pick_k && !band_[size_t(n)].busy.load(std::memory_order_relaxed)) {
      pick = n;
      pick_k = k;
    }
  }
  if (pick < 0) return false;
  if (band_[size_t(pick)].busy.exchange(true, std::memory_order_acquire)) return true;  // taken meanwhile: look again
  const int k = band_[size_t(pick)].next_k.load(std::memory_order_relaxed);
  if (k <= last) {
    k_band(k, pick, t);
    band_[size_t(pick)].next_k.store(k + 1, std::memory_order_release);
  }
  band_[size_t(pick)].busy.store(false, std::memory_order_release);
  return true;
}

void TlmConvolution::composited_before(int k) {
  for (Backoff backoff;;) {
    bool done = true;
    for (int n = 0; n < bands_ && done; ++n) done = band_[size_t(n)].next_k.load(std::memory_order_acquire) >= k;
    if (done) return;
    // Composite a band that is behind; when the worker has every such band, wait for it.
    if (!composite_band(0, k - 1)) backoff.wait();
  }
}

void TlmConvolution::worker() {
  const auto spin_for = std::chrono::microseconds(500);
  bool active = false;  // spin first only after work: at the start, sleep until the first slice
  auto since = std::chrono::steady_clock::now();
  for (;;) {
    if (stop_.load()) return;
    if (composite_band(1, Nk_)) {
      active = true;
      since = std::chrono::steady_clock::now();
      continue;
    }
    // Nothing to do: wait for the SystemC thread's next slice.
    const int seen = ready_k_.load(std::memory_order_acquire);
    for (Backoff backoff; active && ready_k_.load(std::memory_order_acquire) == seen && !stop_.load();) {
      backoff.wait();
      if (backoff.n % 64 == 0 && std::chrono::steady_clock::now() - since > spin_for) active = false;
    }
    if (!active) {
      std::unique_lock<std::mutex> lk(m_);
      sleeping_.store(true);
      cv_.wait(lk, [&] { return stop_.load() || ready_k_.load() != seen; });
      sleeping_.store(false);
      active = true;
      since = std::chrono::steady_clock::now();
    }
  }
}

// ------------------------------------------------------------------------------- the top

TlmTop::TlmTop(sc_core::sc_module_name name, const Prepared& p, const TlmTopOptions& opt)
    : sc_module(name), geo(make_geometry(p.cfg, p.fz)), memory_cycle(p.cfg.memory_cycle_ns, sc_core::SC_NS) {
  const int Np = geo.Np;
  quantum = memory_cycle * (opt.quantum_cycles > 0 ? opt.quantum_cycles : double(geo.cycles_per_slice));
  word_bytes = TlmBank::word_bytes_for(p.volume.bits);
  unsigned char* words = arena.take(TlmBank::size_bytes(geo, word_bytes) * size_t(Np));  // one piece for all
  bank.init(size_t(Np), [&](const char* n, size_t i) {
    return new TlmBank(n, int(i), geo, memory_cycle, word_bytes, words + i * TlmBank::size_bytes(geo, word_bytes));
  });
  address_generator =
      std::make_unique<TlmAddressGenerator>("address_generator", geo, memory_cycle, quantum, word_bytes);
  convolution = std::make_unique<TlmConvolution>("convolution", geo, p, memory_cycle, arena, opt.threads);
  for (int n = 0; n < Np; ++n) address_generator->bank[size_t(n)]->bind(bank[size_t(n)].socket);
  address_generator->rows.bind(convolution->socket);
  load(p.volume);
}

void TlmTop::load(const Volume& vol) {
  const int V = geo.V, Np = geo.Np, Q = geo.cycles_per_row;
  const unsigned wb = unsigned(word_bytes);
  const size_t slice_words = size_t(geo.cycles_per_slice);  // of a bank: V rows of Q words
  const int X = vol.dims[0], Y = vol.dims[1], Z = vol.dims[2];
  // Slice z of every bank, filled row by row: row (y, z) of the cube in skew order (word m holds
  // x = (m - y - z) mod V, 0 past the volume), then word q of bank n is skew index q N_p + n.
  std::vector<unsigned char> block(size_t(Np) * slice_words * wb);
  std::vector<uint16_t> skewed(static_cast<size_t>(V));
  tlm::tlm_generic_payload t;
  t.set_command(tlm::TLM_WRITE_COMMAND);
  t.set_data_length(unsigned(slice_words * wb));
  t.set_streaming_width(unsigned(slice_words * wb));
  for (int z = 0; z < V; ++z) {
    for (int y = 0; y < V; ++y) {
      const int c = mod(long(y) + z, V);
      if (y < Y && z < Z) {
        // skewed[(x + c) mod V] = voxel x, for x < X; the rest of the row is padding
        const uint16_t* src = &vol.data[vol.index(0, y, z)];
        std::fill(skewed.begin(), skewed.end(), 0);
        const int first = std::min(X, V - c);
        std::copy(src, src + first, skewed.begin() + c);
        std::copy(src + first, src + X, skewed.begin());
      } else {
        std::fill(skewed.begin(), skewed.end(), 0);
      }
      for (int n = 0; n < Np; ++n) {
        const uint16_t* from = skewed.data() + n;
        const size_t at = size_t(n) * slice_words + size_t(y) * Q;
        if (wb == 1) {
          unsigned char* to = block.data() + at;
          for (int q = 0; q < Q; ++q) to[q] = static_cast<unsigned char>(from[size_t(q) * Np]);
        } else {
          unsigned char* to = block.data() + 2 * at;
          for (int q = 0; q < Q; ++q) std::memcpy(to + 2 * q, &from[size_t(q) * Np], 2);
        }
      }
    }
    // one debug WRITE per bank and slice: its rows y are consecutive, y V/N_p + z V^2/N_p + q
    for (int n = 0; n < Np; ++n) {
      t.set_data_ptr(block.data() + size_t(n) * slice_words * wb);
      t.set_address(uint64_t(z) * slice_words * wb);
      const unsigned done = bank[size_t(n)].socket.get_base_export()->transport_dbg(t);
      if (done != t.get_data_length()) SC_REPORT_ERROR("ppconv/tlm/top", "the host's load of a bank was short");
      loaded_bytes_ += done;
    }
  }
}

// One word over bank n's debug port: a READ into b or a WRITE from it.
void TlmTop::debug_word(int bank_n, long index, tlm::tlm_command cmd, unsigned char* b, const char* what) {
  tlm::tlm_generic_payload t;
  t.set_command(cmd);
  t.set_address(uint64_t(index) * unsigned(word_bytes));
  t.set_data_ptr(b);
  t.set_data_length(unsigned(word_bytes));
  t.set_streaming_width(unsigned(word_bytes));
  if (bank.at(size_t(bank_n)).socket.get_base_export()->transport_dbg(t) != unsigned(word_bytes))
    SC_REPORT_ERROR("ppconv/tlm/top", what);
}

uint16_t TlmTop::peek(int bank_n, long index) {
  unsigned char b[2] = {0, 0};
  debug_word(bank_n, index, tlm::TLM_READ_COMMAND, b, "peek out of range");
  uint16_t v = b[0];
  if (word_bytes != 1) std::memcpy(&v, b, 2);
  return v;
}

void TlmTop::poke(int bank_n, long index, uint16_t value) {
  unsigned char b[2];
  if (word_bytes == 1)
    b[0] = static_cast<unsigned char>(value);
  else
    std::memcpy(b, &value, 2);
  debug_word(bank_n, index, tlm::TLM_WRITE_COMMAND, b, "poke out of range");
}

}  // namespace ppconv::arch
