#include "modules/convolution_group.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

namespace ppconv::arch {

ConvolutionGroup::ConvolutionGroup(const std::string& name, Axis axis, int pipe, const Geometry& g,
                                   const ShearDDA& shear, GroupFormat fmt, TableMode table)
    : name_(name), axis_(axis), p_(pipe), geo_(g), shear_(shear), fmt_(fmt), table_(table) {
  const int M = g.M;
  own_fold_ = DelayLine(name + ".folding_delay", g.mutated("folding", g.A));
  for (int s = 0; s < M; ++s)
    stages_.emplace_back(name + ".stage" + std::to_string(s), s, g.A, g.mutated("left_folding", g.cycles_per_row),
                         pipe, g.Np, g.V);
  const char* dname = axis == kI ? ".no_delay" : axis == kJ ? ".j_delay" : ".k_delay";
  for (int s = 0; s + 1 < M; ++s)
    pdelay_.emplace_back(name + ".stage" + std::to_string(s) + dname,
                         axis == kJ ? g.mutated("j_delay", int(g.period(axis)))
                                    : axis == kK ? g.mutated("k_delay", int(g.period(axis))) : 0);
  P_.assign(size_t(M), Element{});
  for (int s = 0; s < M; ++s) {
    tap_l_.push_back(g.tap_of_stage(s, axis));
    tap_pos_.push_back(g.off + tap_l_.back());
    int64_t w = 1;
    for (int x = 0; x < s; ++x) w *= table.base;
    table_weight_.push_back(w);
  }
  centre_ = -g.off_stream(axis);
  n_axis_ = g.N[axis];
  tap_.assign(size_t(M), &own_d_);
  path_.assign(size_t(M), TapPath::direct);
  if (M < 1 || M > kMaxTaps) throw std::invalid_argument(name + ": M = " + std::to_string(M) + " outside 1 .. 9");
  step_ = step_fn(axis, M);
}

int ConvolutionGroup::latency() const { return geo_.A + (geo_.M - 1) * int(1 + period()) + 1; }

template <int AX>
inline void ConvolutionGroup::start_chain(const Element& own, Element* out) const {
  const Geometry& g = geo_;
  Element& c = *out;
  c = own;
  c.v = 0;
  if constexpr (AX == kI || AX == kJ) {
    // i: the slot wraps within the row (the left folding); j: a chain started in the last
    // rows of a slice serves the first rows of the next one
    int vslot = (AX == kI ? own.vi : own.vr) - g.off_v, kk = own.vk;
    if (vslot >= g.V) vslot -= g.V, kk += AX == kJ;
    const SlotInfo& s = shear_.slot(Axis(AX), g.real_slot(vslot), kk);
    (AX == kI ? c.vi : c.vr) = int16_t(vslot);
    (AX == kI ? c.u : c.w) = int16_t(s.ray);
    (AX == kI ? c.ei : c.ej) = s.enabled && own.live;
    c.vk = int16_t(kk);
    c.ph = uint16_t(s.phase);
  } else {
    const int vslot = own.vk - g.off_vk;
    c.vk = int16_t(vslot);
    c.ek = own.live && vslot >= 0 && vslot < g.N[kK];
    c.ph = uint16_t(shear_.k_phase());
  }
}

template <int AX>
inline int64_t ConvolutionGroup::weight(const Element& c, int s) const {
  if (table_.on) return table_weight_[size_t(s)];
  const Geometry& g = geo_;
  const int slot = AX == kI ? slot_i(g, c) : AX == kJ ? slot_j(g, c) : slot_k(c);
  const unsigned pos = unsigned(slot + tap_pos_[size_t(s)]);
  if (pos >= unsigned(n_axis_)) return 0;  // taps outside the volume read 0
  return shear_.weights(c.ph, c.vk)[tap_l_[size_t(s)]];
}

// Copies the slot tags of the earlier groups from the centre tap (the one always inside the
// slot's own row and slice).
template <int AX>
static inline void take_tags(Element* c, const Element& t) {
  if constexpr (AX == kI) return;
  c->vi = t.vi;
  c->u = t.u;
  c->ei = t.ei;
  if constexpr (AX == kK) {
    c->vr = t.vr;
    c->w = t.w;
    c->ej = t.ej;
  }
}

template <int AX, int M>
void ConvolutionGroup::step_axis(const Element& own, const Element* chain_in, Element* publish) {
  const int sc = centre_;
  // Lateral registers: L_s = what the right neighbour published last cycle (its L_{s-1}).
  last_pos_ = chain_in_prev_last_;  // L_M of the last cycle: the position one hop past stage M-1
  chain_in_prev_last_ = chain_in[M - 1];
  const Element* lat = chain_in - 1;  // L_s = lat[s]: what the right neighbour published
  // Own element through A folding delays: W0-D.
  own_fold_.step(own, &own_d_);  // own(t - A)
  Element* P = P_.data();
  // Stages M-1 .. 1, in place: stage s takes stage s - 1's register of the last cycle through
  // the group's delay (none for i, the j-delay, the k-delay).
  for (int s = M - 1; s >= 1; --s) {
    Element& c = P[s];
    pdelay_[size_t(s - 1)].step(P[s - 1], &c);
    TapPath path;
    const Element& t = stages_[size_t(s)].tap(lat[s], c.m, &path);
    if (s == sc) take_tags<AX>(&c, t);
    c.v += weight<AX>(c, s) * t.v;
    tap_[size_t(s)] = &t;
    path_[size_t(s)] = path;
  }
  // Stage 0 starts the chain of the own element's slot.
  {
    Element& c = P[0];
    start_chain<AX>(own_d_, &c);
    if (sc == 0) take_tags<AX>(&c, own_d_);
    chain0_ = c;
    c.v = weight<AX>(c, 0) * own_d_.v;
    tap_[0] = &own_d_;
    path_[0] = TapPath::direct;
  }
  // The last stage rounds the group's sum (format.h step 4).
  Element& last = P[M - 1];
  if (!table_.on) {
    const int64_t r = round_shift(last.v, fmt_.shift, fmt_.rounding);
    last.v = fmt_.clamp_to_voxels ? std::clamp<int64_t>(r, 0, fmt_.vmax) : fit_signed(r, fmt_.bits, fmt_.saturate);
  }
  // Publish for the left neighbour: own, L_1 .. L_{M-1}.
  publish[0] = own;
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

}  // namespace ppconv::arch
