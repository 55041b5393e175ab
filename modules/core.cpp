#include "modules/core.h"

#include <string>

namespace ppconv::hw {

Core::Core(sc_core::sc_module_name name, const CoreParams& params, const CoreOptions& opt)
    : CorePorts(name, params),
      regs_(params_),
      weights_(params_, regs_),
      address_generator("address_generator", params_, regs_),
      deskew("deskew", params_, regs_),
      rendering("rendering", params_, regs_, !opt.table.on) {
  const size_t Np = size_t(params_.Np);
  pipe.init(Np, [&](const char* n, size_t i) {
    return new ConvolutionPipeline(n, int(i), params_, regs_, weights_, opt.table, opt.side_band);
  });
  lateral.init(Np);
  sample.init(Np);
  address_generator.clk_i(clk_i);
  address_generator.rst_ni(rst_ni);
  address_generator.frame_start_i(frame_start_i);
  deskew.clk_i(clk_i);
  deskew.frame_start_i(frame_start_i);
  deskew.last_o(last);
  rendering.clk_i(clk_i);
  rendering.rst_ni(rst_ni);
  rendering.frame_start_i(frame_start_i);
  rendering.last_i(last);
  rendering.frame_done_o(frame_done_o);
  for (size_t n = 0; n < Np; ++n) {
    address_generator.bank_req_o[n](bank_req_o[n]);
    auto& pp = pipe[n];
    pp.clk_i(clk_i);
    pp.rst_ni(rst_ni);
    pp.frame_start_i(frame_start_i);
    pp.voxel_i(bank_rdata_i[n]);
    pp.from_right_i(lateral[(n + 1) % Np]);  // a ring: neighbours only
    pp.from_left_i(lateral[(n + Np - 1) % Np]);
    pp.lateral_o(lateral[n]);
    pp.sample_o(sample[n]);
    deskew.sample_i[n](sample[n]);
    deskew.smp_o[n](smp_o[n]);
    rendering.smp_i[n](smp_o[n]);
    rendering.bp_rreq_o[n](bp_rreq_o[n]);
    rendering.bp_rdata_i[n](bp_rdata_i[n]);
    rendering.bp_wreq_o[n](bp_wreq_o[n]);
  }
  SC_HAS_PROCESS(Core);
  SC_METHOD(register_port);
  sensitive << clk_i.pos();
  dont_initialize();
}

void Core::register_port() {
  // Woken by the port (a write or a frame start announced): act at the next clock edge.
  if (!clk_i.posedge()) {
    next_trigger(clk_i.posedge_event());
    return;
  }
  if (!rst_ni.read()) return;
  if (frame_start_i.read() && !weights_.start_frame(params_.weight_table))
    SC_REPORT_ERROR("ppconv/core", "register WEIGHT_MODE asks for weights this core was not built with");
  if (reg_we_i.read() && !regs_.write(reg_addr_i.read(), reg_wdata_i.read())) {
    ++bad_writes_;
    SC_REPORT_ERROR("ppconv/core", ("register write to an address outside the map: " +
                                    std::to_string(reg_addr_i.read())).c_str());
  }
  // Idle: sleep until the host raises a strobe (the register file does nothing in between).
  if (!reg_we_i.read() && !frame_start_i.read())
    next_trigger(reg_we_i.value_changed_event() | frame_start_i.value_changed_event());
}

}  // namespace ppconv::hw
