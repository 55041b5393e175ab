#include "modules/convolution_group.h"

#include <algorithm>

namespace ppconv::arch {

ConvolutionGroup::ConvolutionGroup(const std::string& name, Axis axis, int pipe, const Geometry& g,
                                   const ShearDDA& shear, GroupFormat fmt, TableMode table)
    : name_(name), axis_(axis), p_(pipe), geo_(g), shear_(shear), fmt_(fmt), table_(table) {
  const int M = g.M;
  own_fold_ = DelayLine(name + ".folding_delay", g.mutated("folding", g.A));
  for (int s = 0; s < M; ++s)
    stages_.emplace_back(name + ".stage" + std::to_string(s), s, g.A, g.mutated("left_folding", g.cycles_per_row));
  const char* dname = axis == kI ? ".no_delay" : axis == kJ ? ".j_delay" : ".k_delay";
  for (int s = 0; s + 1 < M; ++s)
    pdelay_.emplace_back(name + ".stage" + std::to_string(s) + dname,
                         axis == kJ ? g.mutated("j_delay", int(g.period(axis)))
                                    : axis == kK ? g.mutated("k_delay", int(g.period(axis))) : 0);
  P_.assign(size_t(M), Element{});
  scratch_.assign(size_t(M), Element{});
  tap_.assign(size_t(M), &own_d_);
  path_.assign(size_t(M), TapPath::direct);
  chain_out_.assign(size_t(M), Element{});
}

int ConvolutionGroup::latency() const { return geo_.A + (geo_.M - 1) * int(1 + period()) + 1; }

Element ConvolutionGroup::start_chain(const Element& own) const {
  const Geometry& g = geo_;
  Element c = own;
  c.v = 0;
  switch (axis_) {
    case kI:
    case kJ: {
      // i: the slot wraps within the row (the left folding); j: a chain started in the last
      // rows of a slice serves the first rows of the next one
      int vslot = (axis_ == kI ? own.vi : own.vr) - g.off_v, kk = own.vk;
      if (vslot >= g.V) vslot -= g.V, kk += axis_ == kJ;
      const SlotInfo s = shear_.slot(axis_, g.real_slot(vslot), kk);
      (axis_ == kI ? c.vi : c.vr) = int16_t(vslot);
      (axis_ == kI ? c.u : c.w) = int16_t(s.ray);
      (axis_ == kI ? c.ei : c.ej) = s.enabled && own.live;
      c.vk = int16_t(kk);
      c.ph = uint16_t(s.phase);
      break;
    }
    case kK: {
      const int vslot = own.vk - g.off_vk;
      c.vk = int16_t(vslot);
      c.ek = own.live && vslot >= 0 && vslot < g.N[kK];
      c.ph = uint16_t(shear_.k_phase());
      break;
    }
  }
  return c;
}

int64_t ConvolutionGroup::weight(const Element& c, int s) const {
  if (table_.on) {
    int64_t w = 1;
    for (int x = 0; x < s; ++x) w *= table_.base;
    return w;
  }
  const Geometry& g = geo_;
  const int l = g.tap_of_stage(s, axis_);
  const int slot = axis_ == kI ? slot_i(g, c) : axis_ == kJ ? slot_j(g, c) : slot_k(c);
  const int pos = slot + g.off + l;
  if (pos < 0 || pos >= g.N[axis_]) return 0;  // taps outside the volume read 0
  const int slice = c.vk;
  return shear_.weights(c.ph, slice)[l];
}

// Copies the slot tags of the earlier groups from the centre tap (the one always inside the
// slot's own row and slice).
static void take_tags(Element* c, const Element& t, Axis axis) {
  if (axis == kI) return;
  c->vi = t.vi;
  c->u = t.u;
  c->ei = t.ei;
  if (axis == kK) {
    c->vr = t.vr;
    c->w = t.w;
    c->ej = t.ej;
  }
}

const Element& ConvolutionGroup::step(const Element& own, const Element* chain_in) {
  const Geometry& g = geo_;
  const int M = g.M, sc = -g.off_stream(axis_);
  // Lateral registers: L_s = what the right neighbour published last cycle (its L_{s-1}).
  last_pos_ = chain_in_prev_last_;  // L_M of the last cycle: the position one hop past stage M-1
  chain_in_prev_last_ = chain_in[M - 1];
  const Element* lat = chain_in - 1;  // L_s = lat[s]: what the right neighbour published
  // Own element through A folding delays: W0-D.
  own_d_ = own_fold_.step(own);  // own(t - A)
  const Element& own_d = own_d_;
  std::vector<Element>& newP = scratch_;
  // stage 0
  {
    Element c = start_chain(own_d);
    if (sc == 0) take_tags(&c, own_d, axis_);
    chain0_ = c;
    c.v = weight(c, 0) * own_d.v;
    newP[0] = c;  // NOLINT
    tap_[0] = &own_d_;
    path_[0] = TapPath::direct;
  }
  for (int s = 1; s < M; ++s) {
    Element& c = newP[size_t(s)];
    c = pdelay_.empty() ? P_[size_t(s - 1)] : pdelay_[size_t(s - 1)].step(P_[size_t(s - 1)]);
    TapPath path;
    const Element& t = stages_[size_t(s)].tap(lat[s], p_, c.m, g.Np, g.V, &path);
    if (s == sc) take_tags(&c, t, axis_);
    c.v += weight(c, s) * t.v;
    tap_[size_t(s)] = &t;
    path_[size_t(s)] = path;
  }
  // The last stage rounds the group's sum (format.h step 4).
  Element& last = newP[M - 1];
  if (!table_.on) {
    const int64_t r = round_shift(last.v, fmt_.shift, fmt_.rounding);
    last.v = fmt_.clamp_to_voxels ? std::clamp<int64_t>(r, 0, fmt_.vmax) : fit_signed(r, fmt_.bits, fmt_.saturate);
  }
  P_.swap(newP);
  // Publish for the left neighbour: own, L_1 .. L_{M-1}.
  chain_out_[0] = own;
  for (int s = 1; s < M; ++s) chain_out_[size_t(s)] = lat[s];
  return P_[size_t(M - 1)];
}

}  // namespace ppconv::arch
