// ppconv — the tlm level's convolution block (the N_p convolution pipelines, the deskew and the
// rendering pipelines of Fig. 9), the target of the row stream; loosely timed.
//
// It receives each row in stream order (skewed, word m = g N_p + p), deskews it by the row's
// rotation into its slice buffer (real coordinates), and once a slice is in runs the i- and
// j-passes of that slice and the k-pass of the slice whose M slices are now in, then composites its
// samples into the base-plane memory (through its DMI pointer). The arithmetic is the core's own:
// the shear block's slot logic (shear_dda.h resolve_slot) on the DDA value T0 + slot D of the
// frame's per-slice registers, the weight generator, the stage formats (stage_arith.h) and the
// compositing (compositing.h), so that the base plane is the cycle level's bit for bit. (Two
// shortcuts that change no bit: a ray whose alpha has saturated at 1.0 is not composited again,
// since compositing adds exactly 0 to it; and neither is a sample whose classified opacity adds
// nothing even to an empty ray, since it then adds exactly 0 to any ray. Their samples are still
// counted.)
// The arithmetic runs on the host's SystemC thread and, with two cores and a large enough frame,
// one worker thread that composites behind it (a speed-up of the simulation, not part of the
// model: the worker never calls the SystemC kernel, and the image is the same bit for bit on one
// thread or two). On the frame's last row it annotates the drain (core_timing.h).
#pragma once
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "modules/compositing.h"
#include "modules/core_params.h"
#include "modules/register_file.h"
#include "modules/shear_dda.h"
#include "modules/stage_arith.h"
#include "modules/tlm_bank.h"
#include "modules/weight_generator.h"

namespace ppconv::hw {

class TlmConvolution : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<TlmConvolution> socket;                  // the row stream
  tlm_utils::simple_initiator_socket<TlmConvolution> baseplane{"baseplane"};  // to the base-plane memory

  // threads: the host threads of the arithmetic, 1 or 2 (0: 2 when the host has two cores and the
  // frame has at least 2^21 slots). The block's buffers come from `arena`, which must outlive it.
  TlmConvolution(sc_core::sc_module_name name, const CoreParams& params, const RegisterFile& regs,
                 const sc_core::sc_time& memory_cycle, HostArena& arena, int threads = 0);
  ~TlmConvolution() override;
  TlmConvolution(const TlmConvolution&) = delete;
  TlmConvolution& operator=(const TlmConvolution&) = delete;

  // At frame start: the frame's registers, and the base-plane memory's DMI pointer to composite
  // into (its accumulators, w x h).
  void start_frame();
  // Timing only: the rows are taken and timed, nothing is computed (no samples).
  void set_timing_only(bool on) { timing_only_ = on; }
  bool timing_only() const { return timing_only_; }
  uint64_t samples() const { return samples_; }
  uint64_t rows() const { return rows_; }
  uint64_t voxels_in() const { return voxels_in_; }  // real (not padding) voxels deskewed into slices
  bool frame_done() const { return frame_done_; }
  int threads() const { return two_ ? 2 : 1; }
  bool frame_ok() const { return frame_ok_; }

 private:
  void b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay);
  void row(int r, int k, const uint16_t* w);
  void slice_step(int kp);  // the i- and j-passes of slice kp, then the k-pass of slice kp - ahead is ready
  void set_up_slice(int kp, int slot);  // the slots' rays, enables and weights of slice kp
  void i_pass();
  void j_pass(int slot);
  // The k-pass and compositing of slice k in base-plane band `band`, on host thread t.
  void k_band(int k, int band, int t);
  bool composite_band(int t, int last);
  void composited_before(int k);
  void worker();
  void stop_worker();

  const CoreParams& P_;
  const RegisterFile& regs_;
  WeightGenerator gen_;
  sc_core::sc_time tm_;
  HostArena& arena_;
  int threads_opt_;
  bool two_ = false, frame_ok_ = true, timing_only_ = false;
  // the frame
  Accum* base_ = nullptr;
  int base_w_ = 0, base_h_ = 0;
  int d_ = 1, ext_i_ = 1, ext_j_ = 1, ext_k_ = 1, c0_ = 0;
  int Ni_ = 0, Nj_ = 0, Nk_ = 0, M_ = 1, below_ = 0, ahead_ = 0, lo_ = 0, ni_ = 0, nj_ = 0;
  int F_ = 16, Pb_ = 8, k_phase_ = 0;
  bool round_phase_ = false, invert_ei_ = false, dda_fault_ = false;
  StageFormat fi_, fj_, fk_;
  Compositing comp_;
  uint16_t* slice_ = nullptr;  // the slice being read, real (i, j), j-major, rows of stride_
  int pad_ = 0;
  size_t stride_ = 0;
  unsigned char* a_ = nullptr;  // the i-pass's a: rows j of the volume x i-slots (int16_t or int32_t: narrow_)
  bool narrow_ = false;         // a and b in 16 bits (stage_bits <= 16), else 32
  template <class F>
  void with_stage_types(bool sums_32, int t, F&& f) {
    Scratch& sc = scratch_[t];
    if (narrow_) {
      if (sums_32) f(sc.acc32.data(), static_cast<int16_t*>(nullptr));
      else f(sc.acc.data(), static_cast<int16_t*>(nullptr));
    } else {
      if (sums_32) f(sc.acc32.data(), static_cast<int32_t*>(nullptr));
      else f(sc.acc.data(), static_cast<int32_t*>(nullptr));
    }
  }
  template <class S>
  static S* stage_ptr(unsigned char* p, S*) { return reinterpret_cast<S*>(p); }
  template <class S>
  static const S* stage_ptr(const unsigned char* p, S*) { return reinterpret_cast<const S*>(p); }
  std::vector<int> wi_;  // [l][x]: tap l of i-slot x, 0 for a tap outside the volume
  std::vector<int> wj_;  // [y][m]
  bool i_32_ = false, j_32_ = false;

  // The ring of the last R >= M slices: their b and what their k-pass and compositing need.
  struct Sample {  // an enabled i-slot whose ray u lies on the base plane
    int x, u;
  };
  struct Slot {
    unsigned char* b = nullptr;  // nj x ni values (int16_t or int32_t)
    std::vector<Sample> ri;
    std::vector<int> rj;      // by j-slot: its ray w, -1 when disabled
    std::vector<int> wk;      // the k-group's weights of the slice (M)
    std::vector<int> band_j;  // band n holds j-slots y in [band_j[n], band_j[n + 1])
    bool k_32 = false;
  };
  int R_ = 1;
  std::vector<Slot> ring_;
  std::vector<uint8_t> no_op_;  // by classification index: compositing the sample leaves every ray as it is
  int lut_shift_ = 0;

  // The k-pass and compositing run by bands of base-plane rows (w), each band slice after slice,
  // on whichever host thread is free: the SystemC thread (t = 0) and, with two threads, a worker
  // (t = 1). A band is composited by one thread at a time and in slice order, so every ray sees its
  // samples front to back. The bands of a slice are disjoint sets of j-slots, since enabled slots
  // serve distinct rays (checked in set_up_slice).
  int bands_ = 1, band_h_ = 1;
  struct alignas(64) Band {
    std::atomic<int> next_k{0};
    std::atomic<bool> busy{false};
  };
  std::unique_ptr<Band[]> band_;
  alignas(64) std::atomic<int> ready_k_{-1};
  std::atomic<bool> stop_{false}, sleeping_{false};
  struct alignas(64) Scratch {
    std::vector<int64_t> acc;
    std::vector<int32_t> acc32, sv;
    std::vector<const unsigned char*> bk;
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

}  // namespace ppconv::hw
