#include "modules/convolution_pipeline.h"

namespace ppconv::hw {

ConvolutionPipeline::ConvolutionPipeline(sc_core::sc_module_name name, int bank, const CoreParams& params,
                                         const RegisterFile& regs, const WeightGenerator& weights, TableMode table,
                                         bool side_band)
    : sc_module(name), params_(params), regs_(regs), n_(bank), shear_(params, regs, bank), side_band_(side_band) {
  const std::string base = std::string(this->name());
  groups_[kI] = std::make_unique<ConvolutionGroup>(base + ".i_group", kI, bank, params, regs, weights, table);
  groups_[kJ] = std::make_unique<ConvolutionGroup>(base + ".j_group", kJ, bank, params, regs, weights, table);
  groups_[kK] = std::make_unique<ConvolutionGroup>(base + ".k_group", kK, bank, params, regs, weights, table);
  out_.n = params.M;
  SC_HAS_PROCESS(ConvolutionPipeline);
  SC_METHOD(tick);
  sensitive << clk_i.pos();
  dont_initialize();
}

int ConvolutionPipeline::latency() const {
  return groups_[kI]->latency() + groups_[kJ]->latency() + groups_[kK]->latency() + 2;
}

void ConvolutionPipeline::end_of_elaboration() {
  rst_ = link(rst_ni);
  frame_start_ = link(frame_start_i);
  voxel_ = link(voxel_i);
  from_right_ = link(from_right_i);
  from_left_ = link(from_left_i);
  lateral_ = link(lateral_o);
  sample_ = link(sample_o);
}

void ConvolutionPipeline::tick() {
  if (!rst_->read()) {
    running_ = false;
    countdown_ = 0;
    return;
  }
  if (countdown_ && --countdown_ == 0) running_ = true;
  const Lateral& in = reverse_ ? from_left_->read() : from_right_->read();  // direction selector
  Lateral& out = out_;
  // The group boundaries are registers: k takes j's output of the last cycle, j i's. Stepping
  // k, then j, then i reads each output before its group overwrites it.
  groups_[kK]->step(groups_[kJ]->output(), in.group(kK), out.group(kK));
  groups_[kJ]->step(groups_[kI]->output(), in.group(kJ), out.group(kJ));
  // The own voxel with its resampling position (the shear block) and sheared position.
  Element own;
  if (running_) {
    if (shear_.element(&own)) own.v = voxel_->read();
    if (!side_band_) own.id = -1;
  }
  groups_[kI]->step(own, in.group(kI), out.group(kI));
  lateral_->write(out);
  sample_->write(groups_[kK]->output());
  if (frame_start_->read()) {
    // a new frame: the registers are written; its first voxel arrives two edges from now (the
    // address generator asks at this edge, the bank answers at the next)
    shear_.start_frame();
    reverse_ = regs_.mirrored();
    frame_ok_ = true;
    for (auto& g : groups_) frame_ok_ &= g->start_frame();
    if (!frame_ok_) SC_REPORT_ERROR("ppconv/convolution_pipeline", "a delay line's programmed length exceeds its capacity");
    running_ = false;
    countdown_ = 2;
  }
}

}  // namespace ppconv::hw
