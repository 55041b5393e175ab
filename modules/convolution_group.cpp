#include "modules/convolution_group.h"

#include <array>
#include <stdexcept>
#include <utility>

namespace ppconv::hw {

ConvolutionGroup::ConvolutionGroup(const std::string& name, Axis axis, int pipe, const CoreParams& params,
                                   const RegisterFile& regs, const WeightGenerator& weights, TableMode table)
    : name_(name), axis_(axis), p_(pipe), M_(params.M), params_(params), regs_(regs), gen_(weights), table_(table) {
  const int M = M_;
  if (M < 1 || M > kMaxTaps) throw std::invalid_argument(name + ": M = " + std::to_string(M) + " outside 1 .. 9");
  // A folding delays of one register each, plus the spare for the folding+1 fault (A = 0: a wire)
  own_fold_ = DelayLine(name + ".folding_delay", 2L * params.folds);
  for (int s = 0; s < M; ++s)
    stages_.emplace_back(name + ".stage" + std::to_string(s), s, params.folds, params.left_folding_capacity);
  const char* dname = axis == kI ? ".no_delay" : axis == kJ ? ".j_delay" : ".k_delay";
  const long cap = axis == kI ? 0 : axis == kJ ? params.j_delay_capacity : params.k_delay_capacity;
  for (int s = 0; s + 1 < M; ++s) pdelay_.emplace_back(name + ".stage" + std::to_string(s) + dname, cap);
  st_ = stages_.data();
  pd_ = pdelay_.data();
  if (table.on) {
    // Tables 1 and 2: stage s weighs its tap by base^s, at every phase
    const size_t phases = size_t(1) << params.fmt.phase_bits;
    table_rom_.assign(phases * size_t(M), 0);
    for (size_t ph = 0; ph < phases; ++ph)
      for (int s = 0; s < M; ++s) {
        int64_t w = 1;
        for (int x = 0; x < s; ++x) w *= table.base;
        table_rom_[ph * size_t(M) + size_t(s)] = int32_t(w);
      }
  }
  for (int s = 0; s < M; ++s) tap_[s] = &own_tap_;
  step_ = step_fn(axis, M);
}

bool ConvolutionGroup::start_frame() {
  const Fault f = regs_.fault();
  d_ = regs_.d();
  for (int s = 0; s < M_; ++s) tap_l_[size_t(s)] = d_ > 0 || axis_ == kK ? s : M_ - 1 - s;
  n_axis_ = int(regs_.get(axis_ == kI ? N_I : axis_ == kJ ? N_J : N_K));
  k_phase_ = int(regs_.get(K_PHASE));
  below_ = params_.below;
  out_ = stage_format(axis_, params_, f);
  // the weights: the weight generator's ROM or table; in table mode base^s, no masks, no rounding
  rom_ = table_.on ? table_rom_.data() : gen_.rom();
  masks_ = !table_.on;
  round_ = !table_.on;
  // the folding delay: A registers of 1 cycle (2 or 0 with the folding faults)
  const long per = f == FAULT_FOLDING_LONG ? 2 : f == FAULT_FOLDING_SHORT ? 0 : 1;
  bool ok = own_fold_.set_length(per * params_.folds);
  const long row = regs_.get(ROW_CYCLES), slice = regs_.get(SLICE_CYCLES);
  const long left = row + (f == FAULT_LEFT_FOLDING_LONG ? 1 : f == FAULT_LEFT_FOLDING_SHORT ? -1 : 0);
  const int p = d_ > 0 ? p_ : params_.Np - 1 - p_;  // the pipeline's position in the stream's row
  for (auto& st : stages_) ok &= st.start_frame(p, params_.Np, int(regs_.get(EXT_I)), left, f == FAULT_SELECTORS_SWAPPED);
  long period = axis_ == kI ? 0 : axis_ == kJ ? row : slice;
  if (axis_ == kJ) period += f == FAULT_J_DELAY_LONG ? 1 : f == FAULT_J_DELAY_SHORT ? -1 : 0;
  if (axis_ == kK) period += f == FAULT_K_DELAY_LONG ? 1 : f == FAULT_K_DELAY_SHORT ? -1 : 0;
  for (auto& dl : pdelay_) ok &= dl.set_length(period);
  for (auto& e : P_) e = Element{};
  for (auto& t : tap_) t = &own_tap_;
  own_d_ = chain0_ = Element{};
  own_tap_ = last_pos_ = chain_in_prev_last_ = Tap{};
  return ok;
}

int ConvolutionGroup::latency() const {
  const long period = pdelay_.empty() ? 0 : pdelay_[0].length();
  return int(own_fold_.length() + long(M_ - 1) * (1 + period) + 1);
}

template <int AX>
inline void ConvolutionGroup::start_chain(const Element& own, Element* out) const {
  Element& c = *out;
  c = own;
  c.v = 0;
  if constexpr (AX == kJ) {
    // the j-slot (and its slice) the shear block gave the own element's row; the chain's i-slot
    // comes from the tap in the slot's own slice, real row max(sj, 0): stage ts
    c.k = int16_t(own.k + (own.has(kJnext) ? 1 : 0));
    c.set(kJnext, false);
    c.set(kEj, own.has(kEj) && own.live());
    const int l = (own.sj > 0 ? own.sj : 0) - own.sj + params_.below;
    c.ts = uint8_t(d_ > 0 ? l : M_ - 1 - l);
  } else if constexpr (AX == kK) {
    // the k-slot: the chain started on slice kk serves slice kk + below
    const int sk = own.k + params_.below;
    c.k = int16_t(sk);
    c.set(kEk, own.live() && sk >= 0 && sk < n_axis_);
  } else {
    c.set(kEi, own.has(kEi) && own.live());
  }
}

template <int AX>
inline int64_t ConvolutionGroup::weight(const Element& c, int s) const {
  const int slot = AX == kI ? c.si : AX == kJ ? c.sj : c.k;
  const int l = tap_l_[s];
  if (unsigned(slot + l - below_) >= unsigned(n_axis_) && masks_) return 0;  // taps outside the volume read 0
  const int phase = AX == kI ? c.pi : AX == kJ ? c.pj : k_phase_;
  return (rom_ ? rom_ + size_t(phase) * size_t(M_) : gen_.weights(phase, c.k))[l];
}

// The slot tags of the earlier groups: from the tap in the slot's own slice.
template <int AX>
static inline void take_tags(Element* c, const Tap& t) {
  if constexpr (AX == kI) return;
  c->si = t.si;
  c->u = t.u;
  uint8_t from = kEi;
  if constexpr (AX == kK) {
    c->sj = t.sj;
    c->w = t.w;
    from |= kEj;
  }
  c->flags = uint8_t((c->flags & ~from) | (t.flags & from));
}

template <int AX, int M>
void ConvolutionGroup::step_axis(const Element& own, const Tap* chain_in, Tap* publish) {
  const int tag_stage = params_.below;  // the k-group's: the centre tap (slice sk)
  // Lateral registers: L_s = what the right neighbour published last cycle (its L_{s-1}).
  const bool observe = table_.observe;  // the registers kept only for the tables and the waves
  if (observe) {
    last_pos_ = chain_in_prev_last_;  // L_M of the last cycle: the position one hop past stage M-1
    chain_in_prev_last_ = chain_in[M - 1];
  }
  const Tap* lat = chain_in - 1;      // L_s = lat[s]
  own_fold_.step(own, &own_d_);       // own(t - A): W0-D
  Element* P = P_;
  // Stages M-1 .. 1, in place: stage s takes stage s - 1's register of the last cycle through the
  // group's delay (none for i, the j-delay, the k-delay).
  for (int s = M - 1; s >= 1; --s) {
    Element& c = P[s];
    if constexpr (AX == kI) c = P[s - 1];  // the i-group has no delay between stages
    else pd_[s - 1].step(P[s - 1], &c);
    TapPath path;
    const Tap& t = st_[s].tap(lat[s], c.m, &path);
    if (AX == kJ ? s == c.ts : AX == kK && s == tag_stage) take_tags<AX>(&c, t);
    c.v += weight<AX>(c, s) * t.v;
    if (observe) {
      tap_[s] = &t;
      path_[s] = path;
    }
  }
  // Stage 0 starts the chain of the own element's slot.
  {
    Element& c = P[0];
    start_chain<AX>(own_d_, &c);
    c.v = weight<AX>(c, 0) * own_d_.v;
    if (observe) {
      chain0_ = c;
      chain0_.v = 0;
      own_tap_ = Tap(own_d_);
      tap_[0] = &own_tap_;
      path_[0] = TapPath::direct;
    }
  }
  // The last stage rounds the group's sum and fits it to the stage register (or the voxel range).
  Element& last = P[M - 1];
  if (round_) last.v = out_.out(last.v);
  // Publish for the left neighbour: own, L_1 .. L_{M-1}.
  publish[0] = Tap(own);
  for (int s = 1; s < M; ++s) publish[s] = lat[s];
}

// The step of each axis and M (compile-time, so that the stage loops unroll), picked once.
namespace {
template <int AX, int... Ms>
constexpr std::array<ConvolutionGroup::StepFn, sizeof...(Ms)> step_table(std::integer_sequence<int, Ms...>) {
  return {&ConvolutionGroup::step_axis<AX, Ms + 1>...};
}
}  // namespace

ConvolutionGroup::StepFn ConvolutionGroup::step_fn(Axis axis, int M) {
  static const auto ti = step_table<kI>(std::make_integer_sequence<int, kMaxTaps>{});
  static const auto tj = step_table<kJ>(std::make_integer_sequence<int, kMaxTaps>{});
  static const auto tk = step_table<kK>(std::make_integer_sequence<int, kMaxTaps>{});
  const auto& t = axis == kI ? ti : axis == kJ ? tj : tk;
  return t.at(size_t(M - 1));
}

}  // namespace ppconv::hw
