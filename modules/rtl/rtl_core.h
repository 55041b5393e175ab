// ppconv — hw::RtlCore: the verilated Verilog core (rtl/ppconv_core.v) behind the SystemC core's
// ports (modules/core_ports.h), so that the rtl level swaps one core for the other in the same
// netlist. The Verilog core's per-lane ports are packed (lane n at [n W +: W], fields from the
// most significant end, ARCHITECTURE.md "Ports"); this wrapper only moves bits between those
// packed ports and the per-lane SystemC ports. It computes nothing: every value on its outputs
// comes from the Verilog.
//
// The Verilog module is Verilator's SystemC model of one built configuration (VModel, one class
// per configuration, modules/rtl/CMakeLists.txt); the clock, reset, register port and frame
// strobes are bound to it directly. Packed inputs are refreshed whenever a lane input changes and
// packed outputs are spread whenever the model changes them, both within the delta cycles of the
// same clock edge, so the verilated core samples its inputs at the edge exactly as hw::Core does.
#pragma once
#include <systemc>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <verilated.h>
#include <verilated_fst_sc.h>

#include <memory>

#include "modules/core_ports.h"
#include "modules/rtl/rtl_configs.h"

namespace ppconv::hw {

// ---- the packed payloads: Verilator's SystemC port types (bool, uint32_t, uint64_t, sc_bv<W>)
namespace rtl_bits {

constexpr int kMaxWords = 64;  // 2048 bits: the widest packed port of a core of up to 16 lanes

template <class T>
struct Port;
template <>
struct Port<bool> {
  static constexpr int bits = 1;
  static void load(const bool& v, uint32_t* w) { w[0] = v; }
  static void store(bool& v, const uint32_t* w) { v = w[0] & 1u; }
};
template <>
struct Port<uint32_t> {
  static constexpr int bits = 32;
  static void load(const uint32_t& v, uint32_t* w) { w[0] = v; }
  static void store(uint32_t& v, const uint32_t* w) { v = w[0]; }
};
template <>
struct Port<uint64_t> {
  static constexpr int bits = 64;
  static void load(const uint64_t& v, uint32_t* w) { w[0] = uint32_t(v), w[1] = uint32_t(v >> 32); }
  static void store(uint64_t& v, const uint32_t* w) { v = uint64_t(w[0]) | uint64_t(w[1]) << 32; }
};
template <int W>
struct Port<sc_dt::sc_bv<W>> {
  static constexpr int bits = W;
  static void load(const sc_dt::sc_bv<W>& v, uint32_t* w) {
    for (int i = 0; i < (W + 31) / 32; ++i) w[i] = uint32_t(v.get_word(i));
  }
  static void store(sc_dt::sc_bv<W>& v, const uint32_t* w) {
    for (int i = 0; i < (W + 31) / 32; ++i) v.set_word(i, w[i]);
  }
};

// bits [lsb, lsb + width) of a word array, width <= 64
inline uint64_t get(const uint32_t* w, int lsb, int width) {
  uint64_t v = 0;
  for (int b = 0; b < width;) {
    const int i = (lsb + b) >> 5, o = (lsb + b) & 31, n = std::min(32 - o, width - b);
    const uint64_t part = (uint64_t(w[i]) >> o) & ((uint64_t(1) << n) - 1);
    v |= part << b;
    b += n;
  }
  return v;
}
inline void put(uint32_t* w, int lsb, int width, uint64_t v) {
  for (int b = 0; b < width;) {
    const int i = (lsb + b) >> 5, o = (lsb + b) & 31, n = std::min(32 - o, width - b);
    const uint32_t mask = uint32_t(((uint64_t(1) << n) - 1) << o);
    w[i] = (w[i] & ~mask) | (uint32_t((v >> b) << o) & mask);
    b += n;
  }
}
inline int64_t sext(uint64_t v, int width) {
  const uint64_t m = uint64_t(1) << (width - 1);
  return int64_t((v ^ m) - m);
}

template <class P>
using data_of = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<P&>().read())>>;

}  // namespace rtl_bits

template <class VModel>
class RtlCore : public CorePorts, public RtlModel {
  using BankReqT = rtl_bits::data_of<decltype(std::declval<VModel&>().bank_req_o)>;
  using BankDataT = rtl_bits::data_of<decltype(std::declval<VModel&>().bank_rdata_i)>;
  using BpReqT = rtl_bits::data_of<decltype(std::declval<VModel&>().bp_rreq_o)>;
  using BpDataT = rtl_bits::data_of<decltype(std::declval<VModel&>().bp_rdata_i)>;
  using BpWriteT = rtl_bits::data_of<decltype(std::declval<VModel&>().bp_wreq_o)>;
  using SmpT = rtl_bits::data_of<decltype(std::declval<VModel&>().smp_o)>;

 public:
  RtlCore(sc_core::sc_module_name name, const CoreParams& params)
      : CorePorts(name, params), model("rtl") {
    const CoreParams& P = params_;
    Np_ = P.Np;
    data_w_ = P.voxel_bits;
    acc_a_ = P.acc_alpha_bits, acc_c_ = P.acc_color_bits;
    bp_w_ = P.bp_addr_bits;
    slot_w_ = P.slot_bits, ray_w_ = P.ray_bits;
    // the packed widths this configuration was verilated with must be the parameters' (a
    // mismatch means the wrong configuration for these parameters)
    check("bank_rdata_i", rtl_bits::Port<BankDataT>::bits, Np_ * data_w_);
    check("bank_req_o", rtl_bits::Port<BankReqT>::bits, Np_ * 32);
    check("bp_rreq_o", rtl_bits::Port<BpReqT>::bits, Np_ * 32);
    check("bp_rdata_i", rtl_bits::Port<BpDataT>::bits, Np_ * (acc_a_ + 3 * acc_c_));
    check("bp_wreq_o", rtl_bits::Port<BpWriteT>::bits, Np_ * (1 + bp_w_ + acc_a_ + 3 * acc_c_));
    check("smp_o", rtl_bits::Port<SmpT>::bits, Np_ * (1 + 3 * slot_w_ + 2 * ray_w_ + data_w_));
    model.clk_i(clk_i);
    model.rst_ni(rst_ni);
    model.reg_we_i(reg_we_i);
    model.reg_addr_i(reg_addr_i);
    model.reg_wdata_i(reg_wdata_i);
    model.frame_start_i(frame_start_i);
    model.frame_done_o(frame_done_o);
    model.bank_req_o(bank_req_s);
    model.bank_rdata_i(bank_rdata_s);
    model.bp_rreq_o(bp_rreq_s);
    model.bp_rdata_i(bp_rdata_s);
    model.bp_wreq_o(bp_wreq_s);
    model.smp_o(smp_s);
    SC_HAS_PROCESS(RtlCore);
    SC_METHOD(pack_inputs);
    for (size_t n = 0; n < size_t(Np_); ++n) sensitive << bank_rdata_i[n] << bp_rdata_i[n];
    SC_METHOD(unpack_outputs);
    sensitive << bank_req_s << bp_rreq_s << bp_wreq_s << smp_s;
    SC_METHOD(count_writes);  // mid-cycle, when the outputs of the last edge are settled
    sensitive << clk_i.neg();
    dont_initialize();
  }

  const char* level() const override { return "rtl"; }
  uint64_t samples() const override { return samples_; }
  // The Verilog register file ignores writes outside its map; the host's driver writes none.
  uint64_t bad_register_writes() const override { return 0; }

  void trace_open(const std::string& path, const std::string& scope, int levels) override {
    trace_ = std::make_unique<VerilatedFstSc>();
    if (!scope.empty()) trace_->dumpvars(levels ? levels : 99, scope);  // (level 0 would mean everything)
    model.trace(trace_.get(), levels ? levels : 99);
    trace_->open(path.c_str());
  }
  void trace_close() override {
    if (trace_) trace_->close();
  }

  VModel model;

 private:
  std::unique_ptr<VerilatedFstSc> trace_;
  static void check(const char* port, int built, int want) {
    // Verilator's uint32_t and uint64_t ports hold up to 32 and 64 bits, sc_bv<W> exactly W
    const bool ok = built > 64    ? built == want
                    : built == 64 ? want > 32 && want <= 64
                    : built == 32 ? want > 1 && want <= 32
                                  : want == 1;
    if (!ok)
      throw std::invalid_argument(std::string("rtl core: port ") + port + " was verilated " + std::to_string(built) +
                                  " bits wide, these parameters need " + std::to_string(want));
  }

  void pack_inputs() {
    uint32_t w[rtl_bits::kMaxWords] = {};
    for (int n = 0; n < Np_; ++n) rtl_bits::put(w, n * data_w_, data_w_, bank_rdata_i[size_t(n)].read());
    BankDataT d;
    rtl_bits::Port<BankDataT>::store(d, w);
    bank_rdata_s.write(d);
    uint32_t a[rtl_bits::kMaxWords] = {};
    const int lane = acc_a_ + 3 * acc_c_;
    for (int n = 0; n < Np_; ++n) {
      const Accum& x = bp_rdata_i[size_t(n)].read();
      const int base = n * lane;
      rtl_bits::put(a, base, acc_c_, x.b);
      rtl_bits::put(a, base + acc_c_, acc_c_, x.g);
      rtl_bits::put(a, base + 2 * acc_c_, acc_c_, x.r);
      rtl_bits::put(a, base + 3 * acc_c_, acc_a_, x.a);
    }
    BpDataT b;
    rtl_bits::Port<BpDataT>::store(b, a);
    bp_rdata_s.write(b);
  }

  void unpack_outputs() {
    uint32_t w[rtl_bits::kMaxWords] = {};
    rtl_bits::Port<BankReqT>::load(bank_req_s.read(), w);
    for (int n = 0; n < Np_; ++n) bank_req_o[size_t(n)].write(uint32_t(rtl_bits::get(w, n * 32, 32)));
    rtl_bits::Port<BpReqT>::load(bp_rreq_s.read(), w);
    for (int n = 0; n < Np_; ++n) bp_rreq_o[size_t(n)].write(uint32_t(rtl_bits::get(w, n * 32, 32)));
    const int wl = 1 + bp_w_ + acc_a_ + 3 * acc_c_;
    rtl_bits::Port<BpWriteT>::load(bp_wreq_s.read(), w);
    for (int n = 0; n < Np_; ++n) {
      const int base = n * wl;
      BaseWrite x;
      x.data.b = uint32_t(rtl_bits::get(w, base, acc_c_));
      x.data.g = uint32_t(rtl_bits::get(w, base + acc_c_, acc_c_));
      x.data.r = uint32_t(rtl_bits::get(w, base + 2 * acc_c_, acc_c_));
      x.data.a = uint32_t(rtl_bits::get(w, base + 3 * acc_c_, acc_a_));
      x.addr = uint32_t(rtl_bits::get(w, base + 3 * acc_c_ + acc_a_, bp_w_));
      x.we = rtl_bits::get(w, base + wl - 1, 1) != 0;
      bp_wreq_o[size_t(n)].write(x);
    }
    const int sl = 1 + 3 * slot_w_ + 2 * ray_w_ + data_w_;
    rtl_bits::Port<SmpT>::load(smp_s.read(), w);
    for (int n = 0; n < Np_; ++n) {
      int at = n * sl;
      SampleTrace s;
      s.s = uint32_t(rtl_bits::get(w, at, data_w_)), at += data_w_;
      s.w = int16_t(rtl_bits::get(w, at, ray_w_)), at += ray_w_;
      s.u = int16_t(rtl_bits::get(w, at, ray_w_)), at += ray_w_;
      s.k = int16_t(rtl_bits::sext(rtl_bits::get(w, at, slot_w_), slot_w_)), at += slot_w_;
      s.j = int16_t(rtl_bits::sext(rtl_bits::get(w, at, slot_w_), slot_w_)), at += slot_w_;
      s.i = int16_t(rtl_bits::sext(rtl_bits::get(w, at, slot_w_), slot_w_)), at += slot_w_;
      s.valid = rtl_bits::get(w, at, 1) != 0;
      smp_o[size_t(n)].write(s);
    }
  }

  void count_writes() {
    if (frame_start_i.read()) samples_ = 0;
    for (int n = 0; n < Np_; ++n) samples_ += bp_wreq_o[size_t(n)].read().we;
  }

  sc_core::sc_signal<BankReqT> bank_req_s{"bank_req_s"};
  sc_core::sc_signal<BankDataT> bank_rdata_s{"bank_rdata_s"};
  sc_core::sc_signal<BpReqT> bp_rreq_s{"bp_rreq_s"};
  sc_core::sc_signal<BpDataT> bp_rdata_s{"bp_rdata_s"};
  sc_core::sc_signal<BpWriteT> bp_wreq_s{"bp_wreq_s"};
  sc_core::sc_signal<SmpT> smp_s{"smp_s"};
  int Np_ = 1, data_w_ = 8, acc_a_ = 17, acc_c_ = 17, bp_w_ = 16, slot_w_ = 10, ray_w_ = 8;
  uint64_t samples_ = 0;
};

}  // namespace ppconv::hw
