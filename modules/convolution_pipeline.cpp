#include "modules/convolution_pipeline.h"

#include "modules/address_generator.h"

namespace ppconv::arch {

ConvolutionPipeline::ConvolutionPipeline(sc_core::sc_module_name name, int bank, const Geometry& g,
                                         const ShearDDA& shear, const Formats& fmt, TableMode table)
    : sc_module(name), geo_(g), fmt_(fmt), n_(bank), p_(g.d > 0 ? bank : g.Np - 1 - bank), read_cycles_(long(g.read_cycles())) {
  const int W = fmt.weight_frac_bits, G = fmt.guard_bits;
  GroupFormat gi{W - G, fmt.stage_bits(), fmt.saturate, false, (1 << fmt.voxel_bits) - 1, fmt.rounding};
  GroupFormat gj = gi;
  gj.shift = W;
  GroupFormat gk = gi;
  gk.shift = W + G;
  gk.clamp_to_voxels = true;
  const std::string base = std::string(this->name());
  groups_[kI] = std::make_unique<ConvolutionGroup>(base + ".i_group", kI, p_, g, shear, gi, table);
  groups_[kJ] = std::make_unique<ConvolutionGroup>(base + ".j_group", kJ, p_, g, shear, gj, table);
  groups_[kK] = std::make_unique<ConvolutionGroup>(base + ".k_group", kK, p_, g, shear, gk, table);
  SC_HAS_PROCESS(ConvolutionPipeline);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

int ConvolutionPipeline::latency() const {
  return groups_[kI]->latency() + groups_[kJ]->latency() + groups_[kK]->latency() + 2;
}

void ConvolutionPipeline::tick() {
  const Lateral& in = geo_.d > 0 ? from_right.read() : from_left.read();  // direction selector
  Lateral& out = out_;
  out.n = geo_.M;
  // The group boundaries are registers: k takes j's output of the last cycle, j i's. Stepping
  // k, then j, then i reads each output before its group overwrites it.
  groups_[kK]->step(groups_[kJ]->output(), in.group(kK), out.group(kK));
  groups_[kJ]->step(groups_[kI]->output(), in.group(kJ), out.group(kJ));
  // The own voxel with its sheared position (the coordinates the address generator used).
  Element own;
  if (running_) {
    // the shear block's counters (slice, row, cycle in the row) step like the address generator's
    own.live = true;
    own.m = int16_t(g_ * geo_.Np + p_);
    int vi = own.m - rot_;
    if (vi < 0) vi += geo_.V;
    own.vi = int16_t(vi);
    own.vr = int16_t(row_);
    own.vk = int16_t(k_);
    own.valid = t_ >= 0 && t_ < read_cycles_;
    if (own.valid) {
      own.id = int32_t(t_ * geo_.Np + p_);
      own.last = t_ + 1 == read_cycles_;
      own.v = voxel.read();
    }
    ++t_;
    if (++g_ == geo_.cycles_per_row) {
      g_ = 0;
      if (++row_ == geo_.V) row_ = 0, ++k_;
      rot_ = geo_.rot(row_, k_);
    }
  }
  if (frame_start.read() && !running_) {
    running_ = true;
    t_ = -geo_.preamble_cycles();
    const Element e = address_of(geo_, t_, p_).coords;
    k_ = e.vk;
    row_ = e.vr;
    g_ = e.m / geo_.Np;
    rot_ = geo_.rot(row_, k_);
  }
  groups_[kI]->step(own, in.group(kI), out.group(kI));
  lateral.write(out);
  sample.write(groups_[kK]->output());
}

}  // namespace ppconv::arch
