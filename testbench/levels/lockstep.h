// ppconv — the lock-step comparison of the rtl level: a second core, the SystemC cycle core
// (hw::Core), runs beside the verilated one on the same inputs (the clock, reset, register port,
// frame_start, and the words the banks and the base-plane memory return to the verilated core),
// and every clock edge the two cores' outputs are compared, port by port and lane by lane. The
// first difference stops the run: the port, the lane, the cycle, the cycle core's value and the
// rtl core's.
#pragma once
#include <systemc>

#include <memory>
#include <sstream>
#include <string>

#include "modules/core.h"
#include "modules/system.h"

namespace ppconv {

// Stops the simulation once (the checker and the lock-step may both see the first mismatch in
// the same cycle; SystemC warns about a second sc_stop). One elaboration per process.
inline void stop_simulation_once() {
  static bool stopped = false;
  if (!stopped) stopped = true, sc_core::sc_stop();
}

class LockStep : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};

  LockStep(sc_core::sc_module_name n, hw::System& sys, const hw::CoreParams& params, const hw::CoreOptions& opt)
      : sc_module(n), sys_(sys), shadow_("shadow", params, opt) {
    const size_t Np = size_t(params.Np);
    bank_req_.init(Np), bp_rreq_.init(Np), bp_wreq_.init(Np), smp_.init(Np);
    shadow_.clk_i(sys.clk_i);
    shadow_.rst_ni(sys.rst_n);
    shadow_.reg_we_i(sys.reg_we);
    shadow_.reg_addr_i(sys.reg_addr);
    shadow_.reg_wdata_i(sys.reg_wdata);
    shadow_.frame_start_i(sys.frame_start);
    shadow_.frame_done_o(done_);
    for (size_t i = 0; i < Np; ++i) {
      shadow_.bank_req_o[i](bank_req_[i]);
      shadow_.bank_rdata_i[i](sys.bank_rdata[i]);
      shadow_.bp_rreq_o[i](bp_rreq_[i]);
      shadow_.bp_rdata_i[i](sys.bp_rdata[i]);
      shadow_.bp_wreq_o[i](bp_wreq_[i]);
      shadow_.smp_o[i](smp_[i]);
    }
    SC_HAS_PROCESS(LockStep);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }
  long frame_start_edge = 0;
  bool mismatch = false;
  std::string first_mismatch;
  uint64_t compared_cycles = 0;

 private:
  template <class T>
  bool same(const char* port, size_t lane, const T& cyc, const T& rtl, long cycle) {
    if (cyc == rtl) return true;
    std::ostringstream os;
    os << "lock-step: port " << port << " lane " << lane << " cycle " << cycle << ": cycle core " << cyc << ", rtl core "
       << rtl;
    first_mismatch = os.str();
    mismatch = true;
    return false;
  }
  void tick() {
    const long cycle = edge_++ - frame_start_edge;
    if (mismatch) return;
    ++compared_cycles;
    bool ok = same("frame_done_o", 0, done_.read(), sys_.frame_done.read(), cycle);
    for (size_t n = 0; ok && n < bank_req_.size(); ++n)
      ok = same("bank_req_o", n, bank_req_[n].read(), sys_.bank_req[n].read(), cycle) &&
           same("bp_rreq_o", n, bp_rreq_[n].read(), sys_.bp_rreq[n].read(), cycle) &&
           same("bp_wreq_o", n, bp_wreq_[n].read(), sys_.bp_wreq[n].read(), cycle) &&
           same("smp_o", n, smp_[n].read(), sys_.smp[n].read(), cycle);
    if (!ok) stop_simulation_once();
  }
  hw::System& sys_;
  hw::Core shadow_;
  hw::Signal<bool> done_{"shadow_frame_done_s"};
  sc_core::sc_vector<hw::Signal<uint32_t>> bank_req_{"shadow_bank_req_s"}, bp_rreq_{"shadow_bp_rreq_s"};
  sc_core::sc_vector<hw::Signal<hw::BaseWrite>> bp_wreq_{"shadow_bp_wreq_s"};
  sc_core::sc_vector<hw::Signal<hw::SampleTrace>> smp_{"shadow_smp_s"};
  long edge_ = 0;
};

}  // namespace ppconv
