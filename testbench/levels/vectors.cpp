#include "levels/vectors.h"

#include <systemc>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "golden/error.h"
#include "levels/cycle_level.h"
#include "levels/host.h"
#include "levels/rtl_select.h"
#include "levels/vector_folder.h"
#include "modules/rtl/rtl_configs.h"
#include "modules/system.h"
#include "support/atomic_file.h"

namespace ppconv {
namespace {

using namespace hw;

// A packed value as the Verilog sees it, built from the least significant end.
struct Bits {
  std::vector<uint32_t> w;
  int n = 0;
  void push(uint64_t v, int width) {
    for (int b = 0; b < width; ++b, ++n) {
      if (size_t(n / 32) >= w.size()) w.push_back(0);
      if ((v >> b) & 1) w[size_t(n / 32)] |= 1u << (n % 32);
    }
  }
  std::string hex() const {
    const int digits = (n + 3) / 4;
    std::string s(size_t(digits), '0');
    for (int d = 0; d < digits; ++d) {
      const int bit = d * 4;
      const uint32_t nib = (w[size_t(bit / 32)] >> (bit % 32)) & 15u;
      s[size_t(digits - 1 - d)] = "0123456789abcdef"[nib];
    }
    return s;
  }
};

// {frame_done_o, bank_req_o, bp_rreq_o, bp_wreq_o, smp_o}: the core's outputs, as one packed word
std::string pack_outputs(const System& sys, const CoreParams& P) {
  Bits b;
  const size_t Np = size_t(P.Np);
  for (size_t n = 0; n < Np; ++n) {
    const SampleTrace& s = sys.smp[n].read();
    b.push(s.s, P.voxel_bits);
    b.push(uint64_t(uint16_t(s.w)), P.ray_bits);
    b.push(uint64_t(uint16_t(s.u)), P.ray_bits);
    b.push(uint64_t(int64_t(s.k)), P.slot_bits);
    b.push(uint64_t(int64_t(s.j)), P.slot_bits);
    b.push(uint64_t(int64_t(s.i)), P.slot_bits);
    b.push(s.valid, 1);
  }
  for (size_t n = 0; n < Np; ++n) {
    const BaseWrite& w = sys.bp_wreq[n].read();
    b.push(w.data.b, P.acc_color_bits);
    b.push(w.data.g, P.acc_color_bits);
    b.push(w.data.r, P.acc_color_bits);
    b.push(w.data.a, P.acc_alpha_bits);
    b.push(w.addr, P.bp_addr_bits);
    b.push(w.we, 1);
  }
  for (size_t n = 0; n < Np; ++n) b.push(sys.bp_rreq[n].read(), 32);
  for (size_t n = 0; n < Np; ++n) b.push(sys.bank_req[n].read(), 32);
  b.push(sys.frame_done.read(), 1);
  return b.hex();
}

// {rst_ni, reg_we_i, frame_start_i, 0, reg_addr_i, reg_wdata_i}: 25 hex digits
std::string pack_inputs(bool rst_n, bool we, bool start, uint32_t addr, uint64_t data) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%x%08x%016llx", unsigned(rst_n) << 3 | unsigned(we) << 2 | unsigned(start) << 1,
                addr, static_cast<unsigned long long>(data));
  return buf;
}

class Recorder : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  Recorder(sc_core::sc_module_name n, System& sys, const CoreParams& P) : sc_module(n), sys_(sys), P_(P) {
    SC_HAS_PROCESS(Recorder);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }
  std::vector<std::string> stimulus, expected;

 private:
  void tick() {
    // the inputs the core samples at this edge, and its outputs after the last one
    stimulus.push_back(pack_inputs(sys_.rst_n.read(), sys_.reg_we.read(), sys_.frame_start.read(),
                                   sys_.reg_addr.read(), sys_.reg_wdata.read()));
    if (stimulus.size() > 1) expected.push_back(pack_outputs(sys_, P_));
  }
  System& sys_;
  const CoreParams& P_;
};

void write_lines(const std::filesystem::path& f, const std::vector<std::string>& lines, size_t count) {
  std::ostringstream os;
  for (size_t i = 0; i < count; ++i) os << lines[i] << '\n';
  write_text_atomic(f.string(), os.str());
}

const char* kReadme = R"(# A vector folder of ppconv_core

Written by `ppconv vectors SCENE --out DIR`: one frame of SCENE at the rtl level, with the
SystemC cycle core in lock-step beside the Verilog core (their ports agreed at every edge) and
the cross-check against golden-fixed, recorded at every clock edge from the first one.

- `params.txt`: the core's parameters, one line of Verilator `-G` options.
- `meta.txt`: `key value` lines: `scene`, `configuration`, `cycles C`, `banks N`, `bank_words W`,
  `base_w`, `base_h`, `base_words` (the base-plane memory: base_w base_h words, zero at start).
- `stimulus.hex`: C lines; line k holds the inputs the core samples at edge k, 25 hex digits:
  `{rst_ni, reg_we_i, frame_start_i, 1'b0, reg_addr_i[31:0], reg_wdata_i[63:0]}`.
- `bank<n>.hex`: W lines, the words of voxel bank n (one hex word per line, `$readmemh`).
- `expected.hex`: C lines; line k holds the core's outputs right after edge k, the hex of
  `{frame_done_o, bank_req_o, bp_rreq_o, bp_wreq_o, smp_o}` (whole packed ports).

The memories outside the core: bank n returns `bank[n][req]` at the edge after a request with
bit 31 set (else 0); the base-plane memory applies each lane's write request at an edge, then
answers each lane's read request (`{valid, address}`) at the same edge with the word, for the next.
`scripts/icarus-vectors.sh DIR` runs the core under Icarus Verilog from this folder
(testbench/icarus/tb_core.v); `ppconv vectors --check DIR` replays it on the verilated core.
)";

}  // namespace

nlohmann::json write_vectors(const Prepared& p, const std::string& dir) {
  if (p.multi_part())
    throw InputError(p.source, "view", "a vector folder holds one frame, and this view is rendered in " +
                                           std::to_string(p.parts.size()) +
                                           " parts (its rays span several principal axes): choose a view whose rays share one");
  std::unique_ptr<Recorder> rec;
  std::vector<std::vector<uint16_t>> banks;
  CoreParams params;
  CycleOptions o;
  o.core = "rtl";
  o.lockstep = true;
  o.on_elaborate = [&](System& sys, Host&) {
    params = sys.core.params();
    rec = std::make_unique<Recorder>("vector_recorder", sys, sys.core.params());
    rec->clk(sys.clk_i);
    for (const auto& b : sys.bank) {
      std::vector<uint16_t> w(b.size());
      for (size_t i = 0; i < w.size(); ++i) w[i] = b.word(i);
      banks.push_back(std::move(w));
    }
  };
  const CycleResult r = run_cycle_level(p, o);
  if (r.mismatch) throw InputError(p.source, "vectors", "the run failed its checks: " + r.first_mismatch);
  const size_t C = std::min(rec->stimulus.size(), rec->expected.size());
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const fs::path d(dir);
  write_text_atomic((d / "README.md").string(), kReadme);
  write_text_atomic((d / "params.txt").string(), verilog_parameters(params) + "\n");
  std::ostringstream meta;
  meta << "scene " << p.source << "\nconfiguration " << r.rtl_config << "\ncycles " << C << "\nbanks " << params.Np
       << "\nbank_words " << banks.front().size() << "\nbase_w " << p.fz.base_w << "\nbase_h " << p.fz.base_h
       << "\nbase_words " << size_t(p.fz.base_w) * size_t(p.fz.base_h) << "\n";
  write_text_atomic((d / "meta.txt").string(), meta.str());
  write_lines(d / "stimulus.hex", rec->stimulus, C);
  write_lines(d / "expected.hex", rec->expected, C);
  const int digits = (params.voxel_bits + 3) / 4;
  for (size_t n = 0; n < banks.size(); ++n) {
    std::ostringstream os;
    char buf[8];
    for (uint16_t w : banks[n]) std::snprintf(buf, sizeof buf, "%0*x\n", digits, unsigned(w)), os << buf;
    write_text_atomic((d / ("bank" + std::to_string(n) + ".hex")).string(), os.str());
  }
  return {{"configuration", r.rtl_config}, {"cycles", C}, {"dir", dir}, {"frame_cycles", r.frame().cycles}};
}

namespace {

class Player : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  Player(sc_core::sc_module_name n, System& sys, std::vector<std::string> stim, std::vector<std::string> expect)
      : sc_module(n), sys_(sys), stim_(std::move(stim)), expect_(std::move(expect)) {
    SC_HAS_PROCESS(Player);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
    drive(0);
  }
  std::string mismatch;
  size_t checked = 0;

 private:
  void drive(size_t k) {
    const std::string& s = stim_[k];
    const unsigned top = unsigned(std::stoul(s.substr(0, 1), nullptr, 16));
    sys_.rst_n.write(top & 8);
    sys_.reg_we.write(top & 4);
    sys_.frame_start.write(top & 2);
    sys_.reg_addr.write(uint32_t(std::stoul(s.substr(1, 8), nullptr, 16)));
    sys_.reg_wdata.write(std::stoull(s.substr(9, 16), nullptr, 16));
  }
  void tick() {
    // at edge e the outputs of edge e - 1 are settled; the inputs for edge e + 1 go out now
    if (edge_ > 0 && mismatch.empty()) {
      const std::string got = pack_outputs(sys_, sys_.core.params());
      if (got != expect_[edge_ - 1])
        mismatch = "cycle " + std::to_string(edge_ - 1) + ": expected 0x" + expect_[edge_ - 1] + ", got 0x" + got;
      ++checked;
    }
    ++edge_;
    if (!mismatch.empty() || edge_ > stim_.size()) {
      sc_core::sc_stop();
      return;
    }
    if (edge_ < stim_.size()) drive(edge_);
  }
  System& sys_;
  std::vector<std::string> stim_, expect_;
  size_t edge_ = 0;
};

}  // namespace

std::string check_vectors(const std::string& dir) {
  // every file and field checked before anything is elaborated (levels/vector_folder.h)
  VectorFolder v = read_vector_folder(dir);
  const std::filesystem::path d(dir);
  const RtlConfig* cfg = nullptr;
  CoreParams params;
  for (const auto& c : rtl_configs()) {
    if (c.gparams != v.params) continue;
    cfg = &c;
    params = derive_core_params(rtl_request(c));
  }
  if (!cfg)
    throw InputError((d / "params.txt").string(), "params",
                     "no verilated configuration has these parameters (ppconv rtl-configs lists the built ones)");
  if (v.banks != params.Np)
    throw InputError((d / "meta.txt").string(), "banks",
                     std::to_string(v.banks) + " banks; configuration " + cfg->name + " has N_p = " + std::to_string(params.Np));
  const size_t words = v.bank_words;
  for (int n = 0; n < v.banks; ++n)
    for (size_t i = 0; i < words; ++i)
      if (v.bank_data[size_t(n)][i] >> params.voxel_bits)
        throw InputError((d / ("bank" + std::to_string(n) + ".hex")).string(), "line " + std::to_string(i + 1),
                         "exceeds the configuration's " + std::to_string(params.voxel_bits) + "-bit voxels");
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  sc_core::sc_clock clk("clk", sc_core::sc_time(8, sc_core::SC_NS));
  System sys("top", params, words, v.base_words, CoreOptions{}, cfg->make);
  sys.clk_i(clk);
  for (size_t n = 0; n < sys.bank.size(); ++n)
    for (size_t i = 0; i < words; ++i) sys.bank[n].word(i) = v.bank_data[n][i];
  sys.baseplane.clear(v.base_w, v.base_h);
  Player player("player", sys, std::move(v.stimulus), std::move(v.expected));
  player.clk(clk);
  sc_core::sc_start();
  return player.mismatch;
}

}  // namespace ppconv
