#include "modules/system.h"

#include <stdexcept>
#include <string>

namespace ppconv::hw {

System::System(sc_core::sc_module_name name, const CoreParams& params, size_t bank_words, size_t base_words,
               const CoreOptions& opt, const CoreFactory& make_core)
    : sc_module(name),
      core_owner_(make_core ? make_core("core", params) : new Core("core", params, opt)),
      core(*core_owner_),
      baseplane("baseplane", params.Np, base_words) {
  const size_t Np = size_t(params.Np);
  bank.init(Np, [&](const char* n, size_t) { return new MemoryBank(n, bank_words); });
  smp.init(Np);
  bank_req.init(Np);
  bank_rdata.init(Np);
  bp_rreq.init(Np);
  bp_rdata.init(Np);
  bp_wreq.init(Np);
  core.clk_i(clk_i);
  core.rst_ni(rst_n);
  core.reg_we_i(reg_we);
  core.reg_addr_i(reg_addr);
  core.reg_wdata_i(reg_wdata);
  core.frame_start_i(frame_start);
  core.frame_done_o(frame_done);
  baseplane.clk_i(clk_i);
  for (size_t n = 0; n < Np; ++n) {
    core.bank_req_o[n](bank_req[n]);
    core.bank_rdata_i[n](bank_rdata[n]);
    bank[n].clk_i(clk_i);
    bank[n].req_i(bank_req[n]);
    bank[n].rdata_o(bank_rdata[n]);
    core.bp_rreq_o[n](bp_rreq[n]);
    core.bp_rdata_i[n](bp_rdata[n]);
    core.bp_wreq_o[n](bp_wreq[n]);
    baseplane.rreq_i[n](bp_rreq[n]);
    baseplane.rdata_o[n](bp_rdata[n]);
    baseplane.wreq_i[n](bp_wreq[n]);
    core.smp_o[n](smp[n]);
  }
}

Core& System::cycle_core() const {
  auto* c = dynamic_cast<Core*>(core_owner_.get());
  if (!c) throw std::logic_error(std::string("this system's core is the ") + core.level() + " core, not the cycle core");
  return *c;
}

}  // namespace ppconv::hw
