#include "modules/tlm_convolution.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <limits>
#if defined(__linux__)
#include <pthread.h>
#endif

#include "modules/core_timing.h"
#include "modules/tlm_kernels.h"

namespace ppconv::hw {
namespace {

using namespace tlm_kernels;

int64_t abs_sum(const int* w, int n) {
  int64_t s = 0;
  for (int l = 0; l < n; ++l) s += std::abs(int64_t(w[l]));
  return s;
}

// A wait for the other thread: a few pauses, then the core to whoever else is runnable.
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

constexpr int kSlack = 6;  // the slices of b the worker may run behind the SystemC thread
constexpr int kBandRows = 8, kMaxBands = 64;
constexpr long kWorkerSlots = 1L << 21;  // the smallest frame a worker thread is taken for by default

}  // namespace

TlmConvolution::TlmConvolution(sc_core::sc_module_name name, const CoreParams& params, const RegisterFile& regs,
                               const sc_core::sc_time& memory_cycle, HostArena& arena, int threads)
    : sc_module(name), socket("socket"), P_(params), regs_(regs), gen_(params, regs), tm_(memory_cycle), arena_(arena),
      threads_opt_(threads) {
  socket.register_b_transport(this, &TlmConvolution::b_transport);
}

TlmConvolution::~TlmConvolution() { stop_worker(); }

void TlmConvolution::stop_worker() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard<std::mutex> lk(m_);
    stop_.store(true);
  }
  cv_.notify_one();
  worker_.join();
  stop_.store(false);
}

void TlmConvolution::start_frame() {
  stop_worker();
  const Fault f = regs_.fault();
  frame_ok_ = gen_.start_frame(P_.weight_table);
  ext_i_ = int(regs_.get(EXT_I));
  ext_j_ = int(regs_.get(EXT_J));
  ext_k_ = int(regs_.get(EXT_K));
  rows_ = voxels_in_ = samples_ = 0;
  frame_done_ = false;
  if (timing_only_) return;
  {
    tlm::tlm_generic_payload t;
    t.set_command(tlm::TLM_READ_COMMAND);
    t.set_address(0);
    tlm::tlm_dmi dmi;
    base_ = baseplane->get_direct_mem_ptr(t, dmi) && dmi.is_read_write_allowed()
                ? reinterpret_cast<Accum*>(dmi.get_dmi_ptr())
                : nullptr;
    if (!base_) frame_ok_ = false;
  }
  base_w_ = int(regs_.get(BASE_W));
  base_h_ = int(regs_.get(BASE_H));
  d_ = regs_.d();
  ext_i_ = int(regs_.get(EXT_I));
  ext_j_ = int(regs_.get(EXT_J));
  ext_k_ = int(regs_.get(EXT_K));
  c0_ = int((ext_i_ - regs_.get(ADDR_VI0)) % ext_i_);  // the rotation of slice 0's row 0
  Ni_ = int(regs_.get(N_I));
  Nj_ = int(regs_.get(N_J));
  Nk_ = int(regs_.get(N_K));
  M_ = P_.M;
  below_ = P_.below;
  ahead_ = P_.above;  // slices of b the k-pass of slice k needs past k
  lo_ = int(regs_.get(SLOT_LO));
  ni_ = int(regs_.get(SLOT_HI_I)) - lo_ + 1;
  nj_ = int(regs_.get(SLOT_HI_J)) - lo_ + 1;
  F_ = P_.dda_frac_bits;
  Pb_ = P_.fmt.phase_bits;
  k_phase_ = int(regs_.get(K_PHASE));
  round_phase_ = f == FAULT_PHASE_ROUNDED;
  invert_ei_ = f == FAULT_ENABLE_INVERTED;
  dda_fault_ = f == FAULT_DDA_INCREMENT;
  fi_ = stage_format(kI, P_, f);
  fj_ = stage_format(kJ, P_, f);
  fk_ = stage_format(kK, P_, f);
  comp_.L = P_.fmt.lut_bits;
  comp_.A = P_.fmt.alpha_bits;
  comp_.C = P_.fmt.color_bits;
  const bool round = P_.fmt.rounding == Rounding::nearest;
  comp_.nearest = f == FAULT_COMPOSITING_ROUNDING ? !round : round;

  two_ = threads_opt_ == 2 || (threads_opt_ == 0 && std::thread::hardware_concurrency() >= 2 &&
                               double(Ni_) * Nj_ * Nk_ >= double(kWorkerSlots));
  pad_ = M_;  // margin of zeros on either side of a row: the i-taps never leave it
  stride_ = size_t(Ni_) + 2 * size_t(pad_);
  wi_.assign(size_t(M_) * size_t(ni_), 0);
  wj_.assign(size_t(M_) * size_t(nj_), 0);
  band_h_ = std::max(kBandRows, (base_h_ + kMaxBands - 1) / kMaxBands);
  bands_ = std::max(1, (base_h_ + band_h_ - 1) / band_h_);
  band_.reset(new Band[size_t(bands_)]);
  R_ = two_ ? M_ + kSlack : M_;
  auto part = [](size_t bytes) { return (bytes + 63) / 64 * 64; };
  narrow_ = P_.stage_bits <= 16;
  const size_t vb = narrow_ ? 2 : 4;
  const size_t slice_bytes = part(stride_ * size_t(std::max(Nj_, 1)) * 2);
  const size_t a_bytes = part(size_t(std::max(Nj_, 1)) * size_t(ni_) * vb);
  const size_t plane_bytes = part(size_t(nj_) * size_t(ni_) * vb);
  unsigned char* store = arena_.take(slice_bytes + a_bytes + plane_bytes * size_t(R_));
  std::memset(store, 0, slice_bytes);
  slice_ = reinterpret_cast<uint16_t*>(store);
  a_ = store + slice_bytes;
  ring_.assign(size_t(R_), Slot{});
  for (int n = 0; n < R_; ++n) {
    Slot& sl = ring_[size_t(n)];
    sl.b = store + slice_bytes + a_bytes + plane_bytes * size_t(n);
    sl.ri.reserve(size_t(ni_));
    sl.rj.assign(size_t(nj_), -1);
    sl.wk.assign(size_t(M_), 0);
    sl.band_j.assign(size_t(bands_) + 1, 0);
  }
  for (Scratch& t : scratch_) {
    t.acc.assign(size_t(std::max(ni_, 1)), 0);
    t.acc32.assign(size_t(std::max(ni_, 1)), 0);
    t.sv.assign(size_t(std::max(ni_, 1)), 0);
    t.bk.assign(size_t(M_), nullptr);
    t.wt.assign(size_t(M_), 0);
    t.samples = 0;
  }
  // The samples that composite to nothing: those whose t is 0 on an empty ray. t grows with
  // 2^A - acc_a, at most 2^A, so their t is 0 on every ray, and the colours gain R(0) = 0: found
  // by compositing each classification index into an empty accumulator.
  lut_shift_ = P_.voxel_bits - P_.fmt.lut_index();
  no_op_.assign(size_t(P_.lut_entries), 0);
  for (int n = 0; n < P_.lut_entries; ++n) no_op_[size_t(n)] = comp_.composite(Accum{}, regs_.lut(n)) == Accum{};
  samples_ = rows_ = voxels_in_ = 0;
  frame_done_ = false;
  ready_k_.store(-1);
  if (two_) {
    worker_ = std::thread([this] {
#if defined(__linux__)
      pthread_setname_np(pthread_self(), "tlm-compositor");  // as perf and top show it
#endif
      worker();
    });
  }
}

void TlmConvolution::b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay) {
  const uint64_t row_bytes = uint64_t(ext_i_) * 2, addr = t.get_address();
  if (t.get_command() != tlm::TLM_WRITE_COMMAND) {
    t.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  if (t.get_byte_enable_ptr() || t.get_data_length() != row_bytes || t.get_streaming_width() < row_bytes) {
    t.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  if (addr % row_bytes != 0 || addr / row_bytes >= uint64_t(ext_j_) * uint64_t(ext_k_)) {
    t.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  const long s = long(addr / row_bytes);
  const int k = int(s / ext_j_), r = int(s % ext_j_);
  if (!timing_only_) row(r, k, reinterpret_cast<const uint16_t*>(t.get_data_ptr()));
  else if (k == ext_k_ - 1 && r == ext_j_ - 1) frame_done_ = true;
  ++rows_;
  // The pipelines keep up with the banks: a row costs no time of its own. The frame's last row
  // leaves through the bank access, the three groups, the deskew and the rendering pipelines.
  if (k == ext_k_ - 1 && r == ext_j_ - 1) delay += tm_ * double(stream_drain(P_, regs_));
  t.set_response_status(tlm::TLM_OK_RESPONSE);
}

void TlmConvolution::row(int r, int k, const uint16_t* w) {
  const int V = ext_i_;
  if (k < Nk_) {
    const int j = d_ > 0 ? r : ext_j_ - 1 - r;
    if (j < Nj_) {
      // deskew: real i holds virtual vi = i (or EXT_I - 1 - i), i.e. skew index (vi + rot) mod EXT_I
      uint16_t* dst = &slice_[size_t(j) * stride_ + size_t(pad_)];
      const int rot = int((long(r) + k + c0_) % V);
      if (d_ > 0) {
        const int first = std::min(Ni_, V - rot);
        std::copy(w + rot, w + rot + first, dst);
        std::copy(w, w + (Ni_ - first), dst + first);
      } else {
        // real i = 0 .. from m = rot - 1 (mod EXT_I) down, wrapping at 0
        const int m0 = rot == 0 ? V - 1 : rot - 1;
        const int first = std::min(Ni_, m0 + 1);
        std::reverse_copy(w + (m0 + 1 - first), w + m0 + 1, dst);
        std::reverse_copy(w + (V - (Ni_ - first)), w + V, dst + first);
      }
      voxels_in_ += uint64_t(Ni_);
    }
  }
  if (r != ext_j_ - 1) return;
  // Slice k is in: the i- and j-passes of slice k, the k-pass of slice k - ahead.
  if (k < Nk_ + ahead_) slice_step(k);
  if (k == ext_k_ - 1) {
    for (int kp = ext_k_; kp < Nk_ + ahead_; ++kp) slice_step(kp);  // the drain's slices
    composited_before(Nk_);
    for (Scratch& t : scratch_) samples_ += t.samples;
    frame_done_ = true;
    stop_worker();
  }
}

void TlmConvolution::slice_step(int kp) {
  if (kp < Nk_) {
    // Slot kp mod R held slice kp - R, last used by the k-pass of kp - R + below.
    composited_before(kp - R_ + below_ + 1);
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
  const int M = M_;
  Slot& sl = ring_[size_t(slot)];
  const SliceEntry& S = regs_.slice(kp);
  const int64_t Dstep = S.D + (dda_fault_ ? 1 : 0);
  const int64_t b_max = int64_t(1) << (P_.stage_bits - 1);  // |a|, |b| <= 2^(SB - 1)
  int64_t wi_max = 0, wj_max = 0;                           // the largest sums of |w| of a slot
  sl.ri.clear();
  for (int x = 0; x < ni_; ++x) {
    const int si = lo_ + x;
    const SlotState st = resolve_slot(S.T0i + int64_t(si) * Dstep, S.D, S.A, F_, Pb_, round_phase_);
    if ((st.enabled != invert_ei_) && st.ray >= 0 && st.ray < base_w_) sl.ri.push_back({x, int(st.ray)});
    const int32_t* w = gen_.weights(st.phase, kp);
    int64_t sum = 0;
    for (int l = 0; l < M; ++l) {
      const int ii = si - below_ + l;
      const int wl = ii >= 0 && ii < Ni_ ? w[l] : 0;  // taps outside the volume read 0
      wi_[size_t(l) * size_t(ni_) + size_t(x)] = wl;
      sum += std::abs(int64_t(wl));
    }
    wi_max = std::max(wi_max, sum);
  }
  i_32_ = fits_32(wi_max, (int64_t(1) << P_.voxel_bits) - 1, fi_.shift, P_.stage_bits);
  // The j-slots' rays, and the slots of each band: band n composites the enabled j-slots whose ray
  // w is in [n band_h, (n + 1) band_h). Enabled slots serve distinct rays, increasing with the
  // slot (two enabled slots y < y' on ray w would have remainders r_y = r_y' + (y' - y) D >= D, so
  // y would not be enabled: Fig. 7), so the bands are disjoint runs of slots; checked all the same.
  int band = 0;
  int64_t last_ray = std::numeric_limits<int64_t>::min();
  sl.band_j[0] = 0;
  for (int y = 0; y < nj_; ++y) {
    const int sj = lo_ + y;
    const SlotState st = resolve_slot(S.T0j + int64_t(sj) * Dstep, S.D, S.A, F_, Pb_, round_phase_);
    const int32_t* w = gen_.weights(st.phase, kp);
    int64_t sum = 0;
    for (int m = 0; m < M; ++m) {
      wj_[size_t(y) * size_t(M) + size_t(m)] = w[m];
      sum += std::abs(int64_t(w[m]));
    }
    wj_max = std::max(wj_max, sum);
    const bool on = st.enabled && st.ray >= 0 && st.ray < base_h_;
    sl.rj[size_t(y)] = on ? int(st.ray) : -1;
    if (!on) continue;
    if (st.ray <= last_ray) SC_REPORT_ERROR("ppconv/tlm/convolution", "two enabled j-slots of a slice serve the same ray");
    last_ray = st.ray;
    for (const int n = int(st.ray) / band_h_; band < n;) sl.band_j[size_t(++band)] = y;
  }
  while (band < bands_) sl.band_j[size_t(++band)] = nj_;
  j_32_ = fits_32(wj_max, b_max, fj_.shift, P_.stage_bits);
  const int32_t* wk = gen_.weights(k_phase_, kp);
  for (int n = 0; n < M; ++n) sl.wk[size_t(n)] = wk[n];
  sl.k_32 = fits_32(abs_sum(sl.wk.data(), M), b_max, fk_.shift, 31);
}

// i-group: a of every i-slot on every row of the volume
void TlmConvolution::i_pass() {
  const int M = M_, ni = ni_;
  auto rows = [&](auto* acc, auto* a) {
    for (int j = 0; j < Nj_; ++j) {
      const uint16_t* v = &slice_[size_t(j) * stride_ + size_t(pad_ + lo_ - below_)];
      std::fill(acc, acc + ni, 0);
      for (int l = 0; l < M; ++l) mac_u16(acc, &wi_[size_t(l) * size_t(ni)], v + l, ni);
      stage_out(a + size_t(j) * size_t(ni), acc, ni, fi_);
    }
  };
  with_stage_types(i_32_, 0, [&](auto* acc, auto* tag) { rows(acc, stage_ptr(a_, tag)); });
}

// j-group: b of every j-slot, from the rows of the volume its taps touch, into the slice's slot
void TlmConvolution::j_pass(int slot) {
  const int M = M_, ni = ni_;
  auto rows = [&](auto* acc, const auto* a, auto* b) {
    for (int y = 0; y < nj_; ++y) {
      const int j0 = lo_ + y - below_;
      const int* w = &wj_[size_t(y) * size_t(M)];
      std::fill(acc, acc + ni, 0);
      for (int m = std::max(0, -j0); m < std::min(M, Nj_ - j0); ++m) mac(acc, w[m], a + size_t(j0 + m) * size_t(ni), ni);
      stage_out(b + size_t(y) * size_t(ni), acc, ni, fj_);
    }
  };
  with_stage_types(j_32_, 0, [&](auto* acc, auto* tag) {
    rows(acc, stage_ptr(a_, tag), stage_ptr(ring_[size_t(slot)].b, tag));
  });
}

// k-group over slice k's M slices, then the rendering pipelines (classification, compositing), for
// the j-slots of one band.
void TlmConvolution::k_band(int k, int band, int t) {
  const int M = M_, ni = ni_;
  const int64_t one_alpha = int64_t(1) << P_.fmt.alpha_bits;
  const Slot& sl = ring_[size_t(k % R_)];
  Scratch& sc = scratch_[t];
  const unsigned char** bk = sc.bk.data();
  int64_t* wt = sc.wt.data();
  int taps = 0;
  for (int n = std::max(0, below_ - k); n < std::min(M, Nk_ - k + below_); ++n) {
    bk[taps] = ring_[size_t((k - below_ + n) % R_)].b;
    wt[taps++] = sl.wk[size_t(n)];
  }
  int32_t* sv = sc.sv.data();
  auto samples = [&](size_t row0) {
    with_stage_types(sl.k_32, t, [&](auto* acc, auto* tag) {
      std::fill(acc, acc + ni, 0);
      for (int n = 0; n < taps; ++n) mac(acc, wt[n], stage_ptr(bk[n], tag) + row0, ni);
      sample_out(sv, acc, ni, fk_);
    });
  };
  const uint8_t* no_op = no_op_.data();
  for (int y = sl.band_j[size_t(band)]; y < sl.band_j[size_t(band) + 1]; ++y) {
    const int w = sl.rj[size_t(y)];
    if (w < 0) continue;
    samples(size_t(y) * size_t(ni));
    sc.samples += sl.ri.size();
    Accum* row = base_ + size_t(w) * size_t(base_w_);
    for (const Sample& x : sl.ri) {
      const int32_t sample = sv[x.x];
      if (no_op[sample >> lut_shift_]) continue;
      Accum& acc = row[x.u];
      // A ray whose alpha has saturated at 1.0 takes t = R(0 alpha, L) = 0: compositing would
      // leave it as it is, whatever the sample.
      if (int64_t(acc.a) >= one_alpha) continue;
      acc = comp_.composite(acc, regs_.lut(sample >> lut_shift_));
    }
  }
}

bool TlmConvolution::composite_band(int t, int last) {
  last = std::min(last, ready_k_.load(std::memory_order_acquire));
  int pick = -1, pick_k = last + 1;  // the band furthest behind first: it holds the oldest slot
  for (int n = 0; n < bands_; ++n) {
    const int k = band_[size_t(n)].next_k.load(std::memory_order_relaxed);
    if (k < pick_k && !band_[size_t(n)].busy.load(std::memory_order_relaxed)) {
      pick = n;
      pick_k = k;
    }
  }
  if (pick < 0) return false;
  if (band_[size_t(pick)].busy.exchange(true, std::memory_order_acquire)) return true;  // taken meanwhile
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
    if (!composite_band(0, k - 1)) backoff.wait();  // lend a hand, or wait for the worker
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

}  // namespace ppconv::hw
