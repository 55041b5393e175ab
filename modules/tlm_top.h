// ppconv — the tlm level's top (SPEC section 4): N_p skewed memory banks as TLM-2.0 targets, the
// address generator as the initiator, and the convolution block (the N_p convolution pipelines,
// the deskew and the compositor, Fig. 9) as the target of the row stream; loosely timed.
//
// The convolution block receives each row in stream order (skewed, word m = g N_p + p), deskews
// it by the row's rotation into its slice buffer (virtual -> real coordinates, arch.h), and once
// a slice is complete runs the i- and j-passes of that slice and the k-pass of the slice whose M
// slices are now in, then composites its samples: the arithmetic of golden-fixed (format.h) with
// its own helpers (slice_dda, slot_ray, fixed_weights, round_shift, fit_signed, FixedCompositor),
// so that the base plane is bit-exact. (Three shortcuts that change no bit: the weight
// generator's answers are memoised by phase; a ray whose alpha has saturated at 1.0 is not
// composited again, since format.h step 6 adds exactly 0 to it; and neither is a sample whose
// classified opacity adds nothing even to an empty ray, since it then adds exactly 0 to any ray.
// Their samples are still counted.)
// The arithmetic runs on the host's SystemC thread and, with two cores and a large enough frame,
// one worker thread that composites behind it (a speed-up of the simulation, not part of the
// model: the worker never calls the SystemC kernel, and the image is the same bit for bit on one
// thread or two).
// It consumes the rows at the rate the banks deliver them and annotates, on the frame's last
// row, the drain of the pipeline: the three groups' latencies A + (M - 1)(1 + period) + 1 (as
// ConvolutionGroup::latency) and one cycle each for the deskew and the compositor.
//
// Cycle estimate = preamble + V^3/N_p (the banks' annotations) + the bank's access latency +
// the drain, i.e. V^3/N_p + L with L = preamble + 3 + sum over the i, j, k groups of
// A + (M - 1)(1 + period) + 1: the cycle level's count (test_arch's expect_bit_exact).
#pragma once
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "golden/composite.h"
#include "golden/dda.h"
#include "modules/arch.h"
#include "modules/tlm_bank.h"
#include "modules/tlm_initiator.h"
#include "levels/job.h"

namespace ppconv::arch {

constexpr int kTlmDeskewLatency = 1, kTlmCompositorLatency = 1;

// A + (M - 1)(1 + period) + 1: one group's latency (the cycle level's ConvolutionGroup::latency).
long tlm_group_latency(const Geometry& g, int axis);
// The three groups, the deskew and the compositor: what the convolution block annotates at the end.
long tlm_drain_cycles(const Geometry& g);
// L = preamble + bank access + drain = preamble + 3 + sum of the groups' latencies.
long tlm_latency(const Geometry& g);

class TlmConvolution : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<TlmConvolution> socket;

  // threads: the host threads of the arithmetic, 1 or 2 (0: 2 when the host has two cores and the
  // frame has at least 2^21 slots). The block's buffers come from `arena`, which must outlive it.
  TlmConvolution(sc_core::sc_module_name name, const Geometry& g, const Prepared& p,
                 const sc_core::sc_time& memory_cycle, HostArena& arena, int threads = 0);
  ~TlmConvolution() override;
  TlmConvolution(const TlmConvolution&) = delete;
  TlmConvolution& operator=(const TlmConvolution&) = delete;

  const FixedCompositor& compositor() const { return comp_; }
  uint64_t samples() const { return samples_; }
  uint64_t rows() const { return rows_; }
  uint64_t voxels_in() const { return voxels_in_; }  // real (not padding) voxels deskewed into slices
  bool frame_done() const { return frame_done_; }
  int threads() const { return worker_.joinable() ? 2 : 1; }

 private:
  void b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay);
  void row(int r, int k, const uint16_t* w);
  // golden-fixed's loop body for kp: the i- and j-passes of slice kp, after which the k-pass of
  // slice kp - ahead has its M slices of b
  void slice_step(int kp);
  void set_up_slice(int kp, int slot);  // the DDA, the weights and the slots' rays of slice kp
  void i_pass();
  void j_pass(int slot);
  // The k-pass and compositing of slice k in base-plane band `band`, on host thread t.
  void k_band(int k, int band, int t);
  // Composites the next slice of a free band whose next slice is <= last (and ready), on host
  // thread t; false when there is none.
  bool composite_band(int t, int last);
  // Until every band has composited slices < k (the SystemC thread lends a hand meanwhile).
  void composited_before(int k);
  void worker();

  const Geometry& geo_;
  const Factorization& fz_;
  const Config& cfg_;
  sc_core::sc_time tm_;
  FixedCompositor comp_;
  int Ni_, Nj_, Nk_, M_, off_, ahead_;
  uint16_t* slice_ = nullptr;  // the slice being read, real (i, j), j-major, rows of stride_
  int pad_ = 0;
  size_t stride_ = 0;
  unsigned char* a_ = nullptr;  // the i-pass's a of the slice (int16_t or int32_t: narrow_)
  bool narrow_ = false;         // a and b in 16 bits (stage_bits() <= 16), else 32
  // Calls f(acc, tag) with this thread's row of 32-bit sums (sums_32) or 64-bit ones, and a null
  // pointer of the stages' type (int16_t or int32_t) for stage_ptr.
  template <class F>
  void with_stage_types(bool sums_32, int t, F&& f) {
    Scratch& sc = scratch_[t];
    if (narrow_) {
      if (sums_32)
        f(sc.acc32.data(), static_cast<int16_t*>(nullptr));
      else
        f(sc.acc.data(), static_cast<int16_t*>(nullptr));
    } else {
      if (sums_32)
        f(sc.acc32.data(), static_cast<int32_t*>(nullptr));
      else
        f(sc.acc.data(), static_cast<int32_t*>(nullptr));
    }
  }
  template <class S>
  static S* stage_ptr(unsigned char* p, S*) {
    return reinterpret_cast<S*>(p);
  }
  template <class S>
  static const S* stage_ptr(const unsigned char* p, S*) {
    return reinterpret_cast<const S*>(p);
  }
  std::vector<int> wi_;  // [l][i]: tap l of slot i, 0 for a tap outside the volume
  std::vector<int> wj_;  // [j][m]
  bool i_32_ = false, j_32_ = false;  // the slice's i- and j-pass sums fit 32 bits
  // The weight generator's answers for the current inv_sigma, by phase (fixed_weights is a
  // function of the phase and inv_sigma only: a memo, exact).
  struct WeightTable {
    std::vector<int> w;
    std::vector<uint32_t> gen_of;
    uint32_t gen = 0;
    double inv_sigma = -1;
    const int* get(const Kernel& kr, int phase, int phase_bits, double inv_sigma, int weight_frac_bits);
  } table_;

  // The ring of the last R >= M slices: their b (stage_bits() <= 30: 16 or 32 bits, as a) and
  // what their k-pass and compositing need. Slice k is in slot k mod R.
  struct Sample {  // an enabled i-slot whose ray u lies on the base plane
    int i, u;
  };
  struct Slot {
    unsigned char* b = nullptr;  // N_i N_j values (int16_t or int32_t: narrow_)
    std::vector<Sample> ri;   // the samples of each of the slice's rows
    std::vector<SlotRay> rj;  // by j
    std::vector<int> wk;      // the k-group's weights of the slice (M)
    std::vector<int> band_j;  // band n holds rows j in [band_j[n], band_j[n + 1])
    bool k_32 = false;        // the k-pass's sums fit 32 bits
  };
  int R_ = 1;
  std::vector<Slot> ring_;
  // By classification index (s >> lut_shift_): compositing the sample leaves every ray as it is.
  std::vector<uint8_t> no_op_;
  int lut_shift_ = 0;

  // The k-pass and compositing run by bands of base-plane rows (w), each band slice after slice,
  // on whichever host thread is free: the SystemC thread (t = 0) and, with two threads, a worker
  // (t = 1) that runs behind it while the ring has room. A band is composited by one thread at
  // a time and in slice order, so every ray sees its samples front to back and the image does
  // not depend on which thread did what. The bands of a slice are disjoint sets of rows j, since
  // enabled slots serve distinct rays (checked in set_up_slice).
  int bands_ = 1, band_h_ = 1;
  // What the threads share sits on cache lines of its own, away from what one thread writes often.
  struct alignas(64) Band {
    std::atomic<int> next_k{0};      // the next slice to composite
    std::atomic<bool> busy{false};   // a thread is compositing it
  };
  std::unique_ptr<Band[]> band_;
  alignas(64) std::atomic<int> ready_k_{-1};  // the last slice whose k-pass has its M slices of b
  // The worker spins a while after its last band, then sleeps until the next slice or the end.
  std::atomic<bool> stop_{false}, sleeping_{false};
  // Each host thread's rows of sums and samples, its k-taps and its sample count.
  struct alignas(64) Scratch {
    std::vector<int64_t> acc;
    std::vector<int32_t> acc32, sv;
    std::vector<const unsigned char*> bk;  // the k-group's taps: b of the slices in range, weights
    std::vector<int64_t> wt;
    uint64_t samples = 0;
  };
  Scratch scratch_[2];
  std::mutex m_;
  std::condition_variable cv_;
  std::thread worker_;

  alignas(64) uint64_t samples_ = 0;
  uint64_t rows_ = 0, voxels_in_ = 0;
  bool frame_done_ = false;
};

struct TlmTopOptions {
  double quantum_cycles = 0;  // global quantum in T_m; 0: one slice (V^2/N_p)
  int threads = 0;            // host threads of the convolution block's arithmetic: 1, 2, 0 = TlmConvolution's choice
};

class TlmTop : public sc_core::sc_module {
 public:
  TlmTop(sc_core::sc_module_name name, const Prepared& p, const TlmTopOptions& opt = {});

  Geometry geo;
  sc_core::sc_time memory_cycle, quantum;
  int word_bytes = 2;  // the banks' word: 1 byte for 8-bit volumes, 2 for 16-bit ones
  HostArena arena;  // the banks' words and the convolution block's buffers
  sc_core::sc_vector<TlmBank> bank{"bank"};
  std::unique_ptr<TlmAddressGenerator> address_generator;
  std::unique_ptr<TlmConvolution> convolution;

  // The host's load over the banks' debug ports, what MemoryBank::load stores: voxel (x, y, z) of
  // the V^3 cube in bank bank_of(x, y, z) at index index_of(x, y, z), padding 0. Row (y, z) of
  // the cube fills V/N_p consecutive words y V/N_p + z V^2/N_p + q of every bank n, word q being
  // the voxel of skew index m = q N_p + n, x = (m - y - z) mod V; slice z of a bank is its V^2/N_p
  // consecutive words from z V^2/N_p: one debug WRITE per slice and bank.
  void load(const Volume& vol);
  // The host's backdoor to a bank (debug transport, untimed): read or overwrite one word (a value
  // wider than the bank's word is truncated to it).
  uint16_t peek(int bank_n, long index);
  void poke(int bank_n, long index, uint16_t value);
  uint64_t loaded_bytes() const { return loaded_bytes_; }

 private:
  void debug_word(int bank_n, long index, tlm::tlm_command cmd, unsigned char* b, const char* what);
  uint64_t loaded_bytes_ = 0;
};

}  // namespace ppconv::arch
