// ppconv — a 1D convolution group of one pipeline (the i, j or k group of Fig. 6(a) and Fig. 9):
// M multiply-add stages, the lateral chain that brings the neighbours' elements one pipeline per
// cycle, and the delay lines between stages (none for i, the j-delay ROW_CYCLES for j, the k-delay
// SLICE_CYCLES for k). The group's own element starts a chain whose resampling position stays in
// the pipeline while the taps (sheared positions) arrive from the right (Table 2).
#pragma once
#include <string>
#include <vector>

#include "modules/convolution_stage.h"
#include "modules/core_params.h"
#include "modules/delay_line.h"
#include "modules/element.h"
#include "modules/register_file.h"
#include "modules/stage_arith.h"
#include "modules/weight_generator.h"

namespace ppconv::hw {

// Table mode (Tables 1 and 2): stage s weighs its tap by base^s, no masks, no rounding, so that a
// register's value decodes to the voxels it holds.
struct TableMode {
  bool on = false;
  int64_t base = 128;
  // Keep the registers only the tables and the waves read (the chain entering stage 0, the taps'
  // references and paths, the position past the last stage); they change no output bit.
  bool observe = false;
};

class ConvolutionGroup {
 public:
  ConvolutionGroup(const std::string& name, Axis axis, int pipe, const CoreParams& params, const RegisterFile& regs,
                   const WeightGenerator& weights, TableMode table = {});
  // Programs the frame from the registers; false when a delay line cannot take its length.
  bool start_frame();
  // One clock. own: this cycle's element entering the group in this pipeline (from the bank or
  // the previous group); chain_in[s-1] = L_s, the neighbour's chain from the last cycle;
  // publish[0 .. M-1] receives what this pipeline passes to its left neighbour for the next
  // cycle (own, L_1 .. L_{M-1}). Returns the group's output register. `own` must not be this
  // group's own register.
  const Element& step(const Element& own, const Tap* chain_in, Tap* publish) {
    (this->*step_)(own, chain_in, publish);
    return P_[M_ - 1];
  }
  using StepFn = void (ConvolutionGroup::*)(const Element&, const Tap*, Tap*);
  template <int AX, int M>
  void step_axis(const Element& own, const Tap* chain_in, Tap* publish);

  // Registers by the paper's names, for Tables 1 and 2 and the waves.
  const Element& own_delayed() const { return own_d_; }           // W0-D
  const Element& partial(int s) const { return P_[s]; }          // W{s}-c (the last one rounded)
  const Tap& tap(int s) const { return *tap_[s]; }               // the operand of stage s (W{s-1}-a,b)
  // The chain entering stage 0 this cycle (its resampling position: W0-A) and the sheared
  // position after the last stage (W{M-1}-b: the position chain runs one hop past the taps).
  const Element& chain0() const { return chain0_; }
  const Tap& last_position() const { return last_pos_; }
  TapPath tap_path(int s) const { return path_[s]; }
  const Element& output() const { return P_[M_ - 1]; }
  const DelayLine& folding_delay() const { return own_fold_; }        // on the own element
  const DelayLine& stage_delay(int s) const { return pdelay_[size_t(s)]; }  // after stage s
  const ConvolutionStage& stage(int s) const { return stages_[size_t(s)]; }
  int latency() const;  // own element in -> output register (this frame)
  Axis axis() const { return axis_; }
  int taps() const { return M_; }

 private:
  static StepFn step_fn(Axis axis, int M);
  template <int AX>
  void start_chain(const Element& own, Element* out) const;
  template <int AX>
  int64_t weight(const Element& chain, int s) const;

  std::string name_;
  Axis axis_;
  int p_, M_;
  const CoreParams& params_;
  const RegisterFile& regs_;
  const WeightGenerator& gen_;
  TableMode table_;
  // elaborated
  DelayLine own_fold_;                     // A folding delays on the own element
  std::vector<ConvolutionStage> stages_;   // index s = 1 .. M-1 used
  std::vector<DelayLine> pdelay_;          // j-/k-delay after stage s (s = 0 .. M-2)
  ConvolutionStage* st_ = nullptr;         // stages_.data()
  DelayLine* pd_ = nullptr;                // pdelay_.data()
  Element P_[kMaxTaps];                    // the stage registers W{s}-c
  std::vector<int32_t> table_rom_;         // table mode: base^s at every phase
  StepFn step_ = nullptr;
  // the frame's
  int tap_l_[kMaxTaps] = {};               // real tap index of stage s
  int n_axis_ = 0, k_phase_ = 0, d_ = 1, below_ = 0;
  bool masks_ = true;                      // taps outside the volume read 0 (not in table mode)
  const int32_t* rom_ = nullptr;           // the weight generator's ROM, or null for its table
  StageFormat out_;
  bool round_ = true;                      // (not in table mode)
  // this cycle's
  Element own_d_;                          // W0-D
  Tap own_tap_;                            // W0-D as a tap (stage 0's operand)
  const Tap* tap_[kMaxTaps] = {};          // the operands (valid until the next step)
  TapPath path_[kMaxTaps] = {};
  Element chain0_;
  Tap last_pos_, chain_in_prev_last_;
};

}  // namespace ppconv::hw
