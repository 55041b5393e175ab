#include "levels/wave_probe.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "golden/error.h"
#include "support/atomic_file.h"

namespace ppconv {

using namespace hw;

WaveProbe::WaveProbe(sc_core::sc_module_name name, System& sys, const WaveOptions& opt, double cycle_ns)
    : sc_module(name), sys_(sys), first_(opt.first), w_((std::filesystem::create_directories(
                                          std::filesystem::absolute(opt.path).parent_path()),
                                      std::make_unique<WaveWriter>(opt.path, cycle_ns))) {
  const CoreParams& P = sys.core.params();
  // the cycle counter is dumped whatever the scope (it is what a user reads the time in)
  std::vector<std::string> scopes = opt.scopes;
  const std::string counter = std::string(sys.name()) + ".cycle";
  if (!scopes.empty()) scopes.push_back(counter);
  w_->set_scopes(scopes);
  w_->set_window(opt.first, opt.last);
  const std::string core = std::string(sys.core.name());
  const std::string ag = core + ".address_generator";
  WaveGroup clock{"clock", {}};
  WaveGroup top{"core", {}};
  auto add = [&](WaveGroup& g, const std::string& n, int bits, bool is_signed) {
    const int h = bits == 1 ? w_->add_bool(n) : w_->add_int(n, bits, is_signed);
    if (h >= 0) g.signals.push_back(n);  // the save file names what was dumped
    return h;
  };
  cycle_sig_ = add(clock, counter, 32, true);  // the cycle number from 0, shown in decimal (an integer)
  clk_ = add(clock, core + ".clk_i", 1, false);
  if (!clock.signals.empty()) gtkw_groups_.push_back(clock);
  start_ = add(top, core + ".frame_start_i", 1, false);
  done_ = add(top, core + ".frame_done_o", 1, false);
  ag_cycle_ = add(top, ag + ".cycle_q", 32, true);
  ag_slice_ = add(top, ag + ".slice_q", 16, true);
  ag_row_ = add(top, ag + ".row_q", 16, true);
  ag_g_ = add(top, ag + ".g_q", 16, true);
  if (!top.signals.empty()) gtkw_groups_.push_back(top);
  const int sum_bits = P.stage_bits + P.weight_bits + 4;  // a stage's partial sum before rounding
  const char* gname[3] = {"i_group", "j_group", "k_group"};
  for (int n = 0; n < P.Np; ++n) {
    const std::string idx = "[" + std::to_string(n) + "]";
    const std::string pp = core + ".pipe" + idx;
    std::array<GroupHandles, 3> gh;
    for (int a = 0; a < 3; ++a) {
      const std::string base = pp + "." + gname[a] + ".";
      WaveGroup grp{"pipe" + idx + " " + gname[a], {}};
      GroupHandles& h = gh[size_t(a)];
      h.D = add(grp, base + "W0_D_q", a == kI ? P.voxel_bits + 1 : P.stage_bits, true);
      h.A0 = add(grp, base + "W0_A_q", P.slot_bits, true);
      h.B0 = add(grp, base + "W0_B_q", P.slot_bits, true);
      for (int s = 0; s < P.M; ++s) h.c.push_back(add(grp, base + "W" + std::to_string(s) + "_c_q", sum_bits, true));
      for (int s = 0; s + 1 < P.M; ++s) {
        h.a.push_back(add(grp, base + "W" + std::to_string(s) + "_a_q", P.slot_bits, true));
        h.b.push_back(add(grp, base + "W" + std::to_string(s) + "_b_q", P.slot_bits, true));
        h.sel.push_back(add(grp, base + "W" + std::to_string(s) + "_sel", 2, false));
      }
      if (!grp.signals.empty()) gtkw_groups_.push_back(std::move(grp));
    }
    groups_.push_back(gh);
    WaveGroup io{"lane" + idx + " ports", {}};
    bank_req_.push_back(add(io, core + ".bank_req_o" + idx, 32, false));
    bank_data_.push_back(add(io, core + ".bank_rdata_i" + idx, P.voxel_bits, false));
    smp_valid_.push_back(add(io, core + ".smp_o" + idx + ".valid", 1, false));
    smp_s_.push_back(add(io, core + ".smp_o" + idx + ".s", P.voxel_bits, false));
    bp_we_.push_back(add(io, core + ".bp_wreq_o" + idx + ".we", 1, false));
    bp_addr_.push_back(add(io, core + ".bp_wreq_o" + idx + ".addr", P.bp_addr_bits + 1, false));
    if (!io.signals.empty()) gtkw_groups_.push_back(std::move(io));
  }
  SC_HAS_PROCESS(WaveProbe);
  SC_METHOD(tick);
  sensitive << clk.neg();
  dont_initialize();
}

void WaveProbe::check_scopes() {
  const auto unmatched = w_->unmatched_scopes();
  if (unmatched.empty()) return;
  w_->discard();
  const std::string core = std::string(sys_.core.name());
  const int np = sys_.core.params().Np;
  throw InputError(unmatched.front(), "--waves-scope",
                   "matches no signal of this core (N_p = " + std::to_string(np) + ": " + core + ".pipe[0] .. " + core +
                       ".pipe[" + std::to_string(np - 1) + "], " + core + ".address_generator, " + core +
                       ".clk_i, ...; the names are the README's wave signals)");
}

void WaveProbe::tick() {
  const uint64_t c = cycle_++ + cycle_offset;
  if (!w_->active(c)) return;  // outside the window: O(1)
  const CoreParams& P = sys_.core.params();
  const Core& core = sys_.cycle_core();
  w_->set(cycle_sig_, int64_t(c));
  w_->set(clk_, int64_t(1));
  w_->set(start_, int64_t(sys_.frame_start.read()));
  w_->set(done_, int64_t(sys_.frame_done.read()));
  const auto& ag = core.address_generator;
  w_->set(ag_cycle_, ag.cycle() - 1);
  w_->set(ag_slice_, ag.slice());
  w_->set(ag_row_, ag.row());
  w_->set(ag_g_, ag.g());
  for (int n = 0; n < P.Np; ++n) {
    const size_t i = size_t(n);
    w_->set(bank_req_[i], sys_.bank_req[i].read());
    w_->set(bank_data_[i], sys_.bank_rdata[i].read());
    const SampleTrace& s = sys_.smp[i].read();
    w_->set(smp_valid_[i], int64_t(s.valid));
    w_->set(smp_s_[i], int64_t(s.s));
    const BaseWrite& bw = sys_.bp_wreq[i].read();
    w_->set(bp_we_[i], int64_t(bw.we));
    w_->set(bp_addr_[i], int64_t(bw.addr));
    for (int a = 0; a < 3; ++a) {
      const ConvolutionGroup& grp = core.pipe[i].group(Axis(a));
      const GroupHandles& h = groups_[i][size_t(a)];
      auto slot = [&](const Element& e) { return a == kI ? e.si : a == kJ ? e.sj : e.k; };
      auto where = [&](int32_t id) {
        const ShearedPosition q = sideband.at(id);
        return q.valid ? (a == kI ? q.i : a == kJ ? q.j : q.k) : -1;
      };
      w_->set(h.D, grp.own_delayed().v);
      w_->set(h.A0, slot(grp.chain0()));
      w_->set(h.B0, where(grp.own_delayed().id));
      for (int st = 0; st < P.M; ++st) w_->set(h.c[size_t(st)], grp.partial(st).v);
      for (int st = 0; st + 1 < P.M; ++st) {
        w_->set(h.a[size_t(st)], slot(grp.partial(st)));
        w_->set(h.b[size_t(st)], where(grp.tap(st + 1).id));
        w_->set(h.sel[size_t(st)], int(grp.tap_path(st + 1)));
      }
    }
  }
  w_->sample(c);
}

std::string WaveProbe::finish() {
  w_->close();
  const std::filesystem::path dump(w_->path());
  const std::string gtkw = (dump.parent_path() / (dump.stem().string() + ".gtkw")).string();
  write_gtkw(gtkw, dump.string(), gtkw_groups_);
  // Open at the window's first cycle, zoomed to a few pixels per cycle.
  std::ifstream in(gtkw);
  std::stringstream text;
  text << in.rdbuf();
  in.close();
  std::string body = text.str();
  const auto at = body.find("[dumpfile]");
  const auto eol = at == std::string::npos ? std::string::npos : body.find('\n', at);
  if (eol != std::string::npos) {
    const uint64_t t0 = w_->time_of(first_);
    std::string view = "[timestart] " + std::to_string(t0) + "\n*-5.000000 " + std::to_string(t0);
    for (int x = 0; x < 25; ++x) view += " -1";
    body.insert(eol + 1, view + "\n");
    write_text_atomic(gtkw, body);
  }
  return gtkw;
}

}  // namespace ppconv
