#include "modules/address_generator.h"

#include "modules/sc_types.h"

namespace ppconv::hw {

AddressGenerator::AddressGenerator(sc_core::sc_module_name name, const CoreParams& params, const RegisterFile& regs)
    : sc_module(name), P_(params), regs_(regs), unit_(params), bank_of_pipe_(size_t(params.Np)) {
  bank_req_o.init(size_t(params.Np));
  SC_HAS_PROCESS(AddressGenerator);
  SC_METHOD(tick);
  sensitive << clk_i.pos();
  dont_initialize();
}

void AddressGenerator::start_frame() {
  ext_j_ = int(regs_.get(EXT_J));
  row_cycles_ = int(regs_.get(ROW_CYCLES));
  reads_ = long(regs_.get(EXT_K)) * long(regs_.get(SLICE_CYCLES));
  t_ = -long(regs_.get(PREAMBLE));
  reads_done_ = 0;
  k_ = r_ = g_ = 0;
  unit_.start_frame(regs_);
  for (int p = 0; p < P_.Np; ++p) bank_of_pipe_[size_t(p)] = unit_.bank_of_pipe(p);
  running_ = true;
}

void AddressGenerator::end_of_elaboration() {
  rst_ = link(rst_ni);
  frame_start_ = link(frame_start_i);
  bank_req_ = links(bank_req_o);
}

void AddressGenerator::tick() {
  if (!rst_->read()) {
    running_ = false;
    for (auto* o : bank_req_) o->write(0);
    return;
  }
  if (frame_start_->read()) start_frame();
  if (!running_ || t_ < 0 || t_ >= reads_) {
    for (auto* o : bank_req_) o->write(0);  // the preamble and the drain: no reads
    if (running_) ++t_;
    return;
  }
  if (g_ == 0) unit_.row_start();
  for (int p = 0; p < P_.Np; ++p)
    bank_req_[size_t(bank_of_pipe_[size_t(p)])]->write(bank_req(true, uint32_t(unit_.word(p))));
  unit_.step();
  ++reads_done_;
  ++t_;
  if (++g_ == row_cycles_) {
    g_ = 0;
    const bool new_slice = ++r_ == ext_j_;
    if (new_slice) r_ = 0, ++k_;
    unit_.end_row(new_slice);
  }
}

}  // namespace ppconv::hw
