#include "levels/wave_probe.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/atomic_file.h"

namespace ppconv {

using namespace arch;

WaveProbe::WaveProbe(sc_core::sc_module_name name, Top& top, const WaveOptions& opt, double cycle_ns)
    : sc_module(name), top_(top), first_(opt.first), w_((std::filesystem::create_directories(
                                          std::filesystem::absolute(opt.path).parent_path()),
                                      std::make_unique<WaveWriter>(opt.path, cycle_ns))) {
  const Geometry& g = top.geo;
  w_->set_scopes(opt.scopes);
  w_->set_window(opt.first, opt.last);
  const int vb = 40;  // value registers: wide enough for every group's partial sums
  ag_cycle_ = w_->add_int("top.address_generator.cycle", 32, true);
  ag_slice_ = w_->add_int("top.address_generator.slice", 16, true);
  ag_row_ = w_->add_int("top.address_generator.row", 16, true);
  ag_g_ = w_->add_int("top.address_generator.g", 16, true);
  if (ag_cycle_ >= 0)
    gtkw_groups_.push_back({"address generator", {"top.address_generator.cycle", "top.address_generator.slice",
                                                  "top.address_generator.row", "top.address_generator.g"}});
  const char* gname[3] = {"i_group", "j_group", "k_group"};
  for (int n = 0; n < g.Np; ++n) {
    const std::string pb = "top.bank[" + std::to_string(n) + "]";
    bank_index_.push_back(w_->add_int(pb + ".index", 32, true));
    bank_data_.push_back(w_->add_int(pb + ".data", 17, false));
    const std::string pp = "top.pipe[" + std::to_string(n) + "]";
    sample_.push_back(w_->add_int(pp + ".sample", 17, false));
    sample_en_.push_back(w_->add_bool(pp + ".sample_en"));
    lane_.push_back(w_->add_int("top.deskew.lane[" + std::to_string(n) + "]", 18, true));
    std::array<GroupHandles, 3> gh;
    for (int a = 0; a < 3; ++a) {
      const std::string base = pp + "." + gname[a] + ".";
      WaveGroup grp{"pipe[" + std::to_string(n) + "] " + gname[a], {}};
      auto add = [&](const std::string& leaf, int bits) {
        const int h = w_->add_int(base + leaf, bits, true);
        if (h >= 0) grp.signals.push_back(base + leaf);  // the save file names what was dumped
        return h;
      };
      GroupHandles& h = gh[size_t(a)];
      h.D = add("W0_D", vb);
      h.A0 = add("W0_A", 16);
      h.B0 = add("W0_B", 16);
      for (int s = 0; s < g.M; ++s) h.c.push_back(add("W" + std::to_string(s) + "_c", vb));
      for (int s = 0; s + 1 < g.M; ++s) {
        h.a.push_back(add("W" + std::to_string(s) + "_a", 16));
        h.b.push_back(add("W" + std::to_string(s) + "_b", 16));
        h.sel.push_back(add("W" + std::to_string(s) + "_sel", 3));
      }
      if (!grp.signals.empty()) gtkw_groups_.push_back(std::move(grp));
    }
    groups_.push_back(gh);
    WaveGroup io{"pipe[" + std::to_string(n) + "] bank and output", {}};
    const int hs[4] = {bank_index_.back(), bank_data_.back(), sample_.back(), sample_en_.back()};
    const std::string names[4] = {pb + ".index", pb + ".data", pp + ".sample", pp + ".sample_en"};
    for (int x = 0; x < 4; ++x)
      if (hs[x] >= 0) io.signals.push_back(names[x]);
    if (!io.signals.empty()) gtkw_groups_.push_back(std::move(io));
  }
  comp_samples_ = w_->add_int("top.compositor.samples", 40, false);
  WaveGroup out{"deskew and compositor", {}};
  if (comp_samples_ >= 0) out.signals.push_back("top.compositor.samples");
  for (int n = 0; n < g.Np; ++n)
    if (lane_[size_t(n)] >= 0) out.signals.push_back("top.deskew.lane[" + std::to_string(n) + "]");
  if (!out.signals.empty()) gtkw_groups_.push_back(out);
  SC_HAS_PROCESS(WaveProbe);
  SC_METHOD(tick);
  sensitive << clk.neg();
  dont_initialize();
}

void WaveProbe::tick() {
  const uint64_t c = cycle_++;
  if (!w_->active(c)) return;  // outside the window: O(1)
  const Geometry& g = top_.geo;
  const long t = top_.address_generator->cycle() - 1;  // the request of this cycle
  const int k = floordiv(t, g.cycles_per_slice);
  const long in_slice = t - long(k) * g.cycles_per_slice;
  w_->set(ag_cycle_, t);
  w_->set(ag_slice_, k);
  w_->set(ag_row_, in_slice / g.cycles_per_row);
  w_->set(ag_g_, in_slice % g.cycles_per_row);
  for (int n = 0; n < g.Np; ++n) {
    w_->set(bank_index_[size_t(n)], top_.req[size_t(n)].read());
    w_->set(bank_data_[size_t(n)], top_.voxel[size_t(n)].read());
    const Element& out = top_.core->sample[size_t(n)].read();
    w_->set(sample_[size_t(n)], out.v);
    w_->set(sample_en_[size_t(n)], sample_enabled(g, out));
    const Lane lane = Lane::unpack(top_.lane_slot[size_t(n)].read(), top_.lane_sample[size_t(n)].read());
    w_->set(lane_[size_t(n)], lane.en ? int64_t(lane.s) : -1);
    for (int a = 0; a < 3; ++a) {
      const ConvolutionGroup& grp = top_.pipe[size_t(n)].group(Axis(a));
      const GroupHandles& h = groups_[size_t(n)][size_t(a)];
      auto slot = [&](const Element& e) { return a == kI ? slot_i(g, e) : a == kJ ? slot_j(g, e) : slot_k(e); };
      auto where = [&](const Element& e) { return a == kI ? g.real(e.vi) : a == kJ ? g.real(e.vr) : e.vk; };
      w_->set(h.D, grp.own_delayed().v);
      w_->set(h.A0, slot(grp.chain0()));
      w_->set(h.B0, where(grp.own_delayed()));
      for (int s = 0; s < g.M; ++s) w_->set(h.c[size_t(s)], grp.partial(s).v);
      for (int s = 0; s + 1 < g.M; ++s) {
        w_->set(h.a[size_t(s)], slot(grp.partial(s)));
        w_->set(h.b[size_t(s)], where(grp.tap(s + 1)));
        w_->set(h.sel[size_t(s)], int(grp.tap_path(s + 1)));
      }
    }
  }
  w_->set(comp_samples_, int64_t(top_.compositor->samples()));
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
