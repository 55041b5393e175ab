// ppconv — a 1D convolution group of one pipeline (the i, j or k group of Fig. 6(a) and Fig. 9):
// M multiply-add stages, the lateral chain that brings the neighbours' elements one pipeline per
// cycle, and the delay lines between stages (none for i, the j-delay V/N_p for j, the k-delay
// V^2/N_p for k). The group's own element starts a chain whose slot (the resampling position)
// stays in the pipeline while the taps (sheared positions) arrive from the right.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "modules/arch.h"
#include "modules/convolution_stage.h"
#include "modules/delay_line.h"
#include "modules/shear_dda.h"

namespace ppconv::arch {

struct GroupFormat {
  int shift = 0;       // rounding shift of the group's sum (format.h step 4)
  int bits = 32;       // stage register width
  bool saturate = true;
  bool clamp_to_voxels = false;  // the k-group's sample: clamp to [0, vmax]
  int vmax = 255;
  Rounding rounding = Rounding::nearest;
};

// Table mode (Tables 1 and 2): stage s weighs its tap by base^s, no masks, no rounding, so that
// a register's value decodes to the voxels it holds.
struct TableMode {
  bool on = false;
  int64_t base = 128;
};

class ConvolutionGroup {
 public:
  ConvolutionGroup(const std::string& name, Axis axis, int pipe, const Geometry& g, const ShearDDA& shear,
                   GroupFormat fmt, TableMode table = {});
  // One clock. own: this cycle's element entering the group in this pipeline (from the bank or
  // the previous group); chain_in[s-1] = L_s, the neighbour's chain from the last cycle;
  // publish[0 .. M-1] receives what this pipeline passes to its left neighbour for the next
  // cycle (own, L_1 .. L_{M-1}). Returns the group's output register (valid one full group
  // latency after its own element). `own` must not be this group's own register.
  const Element& step(const Element& own, const Element* chain_in, Element* publish) {
    (this->*step_)(own, chain_in, publish);
    return P_[P_.size() - 1];
  }
  static constexpr int kMaxTaps = 9;  // M at the cycle level
  using StepFn = void (ConvolutionGroup::*)(const Element&, const Element*, Element*);
  template <int AX, int M>
  void step_axis(const Element& own, const Element* chain_in, Element* publish);
  int chain_width() const { return geo_.M; }
  // Registers by the paper's names, for Tables 1 and 2 and the waves.
  const Element& own_delayed() const { return own_d_; }       // W0-D
  const Element& partial(int s) const { return P_[size_t(s)]; }  // W{s}-c (before rounding)
  const Element& tap(int s) const { return *tap_[size_t(s)]; }   // the operand of stage s (W{s-1}-a,b)
  // The chain entering stage 0 this cycle (its resampling position: W0-A) and the sheared
  // position after the last stage (W{M-1}-b: the position chain runs one hop past the taps).
  const Element& chain0() const { return chain0_; }
  const Element& last_position() const { return last_pos_; }
  TapPath tap_path(int s) const { return path_[size_t(s)]; }
  const Element& output() const { return P_[P_.size() - 1]; }
  const DelayLine& stage_delay(int s) const { return pdelay_[size_t(s)]; }  // after stage s
  const ConvolutionStage& stage(int s) const { return stages_[size_t(s)]; }
  int latency() const;  // own element in -> output register
  long period() const { return geo_.period(axis_); }
  Axis axis() const { return axis_; }

 private:
  static StepFn step_fn(Axis axis, int M);
  template <int AX>
  void start_chain(const Element& own, Element* out) const;
  template <int AX>
  int64_t weight(const Element& chain, int s) const;

  std::string name_;
  Axis axis_;
  int p_;
  const Geometry& geo_;
  const ShearDDA& shear_;
  GroupFormat fmt_;
  TableMode table_;
  DelayLine own_fold_;                     // A folding delays on the own element
  Element own_d_;                          // W0-D
  std::vector<ConvolutionStage> stages_;   // index s = 1 .. M-1 used
  std::vector<DelayLine> pdelay_;          // j-/k-delay after stage s (s = 0 .. M-2)
  std::vector<Element> P_;                 // the stage registers W{s}-c
  std::vector<int> tap_l_;                 // real tap index of stage s
  std::vector<int> tap_pos_;               // its offset from the slot: off + l
  int n_axis_ = 0;                         // N along the axis: taps outside read 0
  std::vector<int64_t> table_weight_;      // table mode: base^s
  int centre_ = 0;
  StepFn step_ = nullptr;                         // the stage whose tap is the centre (tags)
  std::vector<const Element*> tap_;        // this cycle's operands (valid until the next step)
  std::vector<TapPath> path_;
  Element chain0_, last_pos_, chain_in_prev_last_;
};

}  // namespace ppconv::arch
