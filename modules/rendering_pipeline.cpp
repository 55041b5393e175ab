#include "modules/rendering_pipeline.h"

namespace ppconv::hw {

RenderingPipelines::RenderingPipelines(sc_core::sc_module_name name, const CoreParams& params,
                                       const RegisterFile& regs, bool composite)
    : sc_module(name), P_(params), regs_(regs), composite_(composite), s1_(size_t(params.Np)), s2_(size_t(params.Np)) {
  smp_i.init(size_t(params.Np));
  bp_rreq_o.init(size_t(params.Np));
  bp_rdata_i.init(size_t(params.Np));
  bp_wreq_o.init(size_t(params.Np));
  arith_.L = params.fmt.lut_bits;
  arith_.A = params.fmt.alpha_bits;
  arith_.C = params.fmt.color_bits;
  SC_HAS_PROCESS(RenderingPipelines);
  SC_METHOD(tick);
  sensitive << clk_i.pos();
  dont_initialize();
}

void RenderingPipelines::end_of_elaboration() {
  rst_ = link(rst_ni);
  frame_start_ = link(frame_start_i);
  last_ = link(last_i);
  smp_ = links(smp_i);
  bp_rdata_ = links(bp_rdata_i);
  bp_rreq_ = links(bp_rreq_o);
  bp_wreq_ = links(bp_wreq_o);
  frame_done_ = link(frame_done_o);
}

void RenderingPipelines::tick() {
  const int Np = P_.Np;
  if (!rst_->read()) {
    for (int n = 0; n < Np; ++n) {
      s1_[size_t(n)] = s2_[size_t(n)] = Stage{};
      bp_rreq_[size_t(n)]->write(0);
      bp_wreq_[size_t(n)]->write(BaseWrite{});
    }
    last1_ = last2_ = false;
    frame_done_->write(false);
    return;
  }
  if (frame_start_->read()) {
    const bool round = P_.fmt.rounding == Rounding::nearest;
    arith_.nearest = regs_.fault() == FAULT_COMPOSITING_ROUNDING ? !round : round;
    lut_shift_ = P_.voxel_bits - P_.fmt.lut_index();
    base_w_ = int(regs_.get(BASE_W));
    base_h_ = int(regs_.get(BASE_H));
    samples_ = 0;
  }
  for (int n = 0; n < Np; ++n) {
    // the last stage: the accumulator read two edges ago is here; composite and write it back
    const Stage& c = s2_[size_t(n)];
    BaseWrite w;
    if (c.valid) {
      w.we = true;
      w.addr = c.addr;
      w.data = arith_.composite(bp_rdata_[size_t(n)]->read(), c.lut);
      ++samples_;
    }
    bp_wreq_[size_t(n)]->write(w);
    s2_[size_t(n)] = s1_[size_t(n)];
    // the first stage: classify this cycle's sample and ask for its ray's accumulator
    const SampleTrace& s = smp_[size_t(n)]->read();
    Stage& a = s1_[size_t(n)];
    a.valid = false;
    if (s.valid && composite_) {
      if (s.u < 0 || s.w < 0 || s.u >= base_w_ || s.w >= base_h_ || s.s >> P_.voxel_bits) {
        ++range_errors_;
        SC_REPORT_ERROR("ppconv/rendering_pipeline", "a sample outside the voxel range or the base plane");
      } else {
        a.valid = true;
        a.addr = uint32_t(s.w) * uint32_t(base_w_) + uint32_t(s.u);
        a.lut = regs_.lut(int(s.s >> lut_shift_));
      }
    }
    bp_rreq_[size_t(n)]->write(bank_req(a.valid, a.addr));
  }
  frame_done_->write(last2_);
  last2_ = last1_;
  last1_ = last_->read();
}

}  // namespace ppconv::hw
