#include "levels/tables.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "levels/child.h"
#include "levels/cycle_level.h"
#include "levels/host.h"
#include "levels/sideband.h"
#include "levels/table_support.h"
#include "levels/tlm_level.h"
#include "modules/rtl/rtl_configs.h"
#include "modules/system.h"

namespace ppconv {

using namespace hw;
using nlohmann::json;

namespace {

std::string coords(const ShearedPosition& q, const char* mark) {
  std::ostringstream os;
  os << q.i << mark << q.j << mark << q.k << mark;
  return os.str();
}

std::string voxel_name(int id) {  // id = 1 + i + 4j + 16k
  const int x = id - 1;
  return "v" + std::to_string(x % 4) + std::to_string((x / 4) % 4) + std::to_string(x / 16);
}

struct Snapshot {
  std::vector<Element> D;                    // W0-D per pipe
  std::vector<std::array<Element, 3>> P;     // W{s}-c per pipe
  std::vector<Element> A0;                   // chain entering stage 0 (W0-A)
  std::vector<std::array<Tap, 4>> tap;       // operand of stage s (1..3; 3 = position only)
};

struct TableRun {
  std::vector<Snapshot> snaps;
  SideBandDecoder sideband;
};

TableRun record_table_run(int cycles, bool rtl) {
  Prepared p = arch_scene(4, 4, KernelKind::lagrange3);
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) p.volume.at(x, y, z) = uint16_t(1 + x + 4 * y + 16 * z);
  TableRun run;
  std::unique_ptr<Recorder> rec;
  CycleOptions o;
  o.cross_check = false;
  o.table = TableMode{true, 128};
  if (rtl) {
    // the Verilog core's table configuration: its registers read by name (Verilator's scope API)
    o.core = "rtl";
    o.on_elaborate = [&](System& sys, Host& host) {
      run.sideband = SideBandDecoder(host.frames()[0].program, 4);
      rec = std::make_unique<Recorder>("recorder");
      rec->clk(sys.clk_i);
      const std::string top = std::string(sys.core.name()) + ".rtl.ppconv_core";
      // W0-D as the stage takes it at an edge is the register's content in the cycle before
      // (sampled at the previous negedge); the stage registers W<s>-c after the edge (this one)
      auto prev_d = std::make_shared<std::vector<Element>>(4);
      rec->on_cycle = [&run, top, prev_d](long) {
        auto reg = [&](const std::string& scope, const std::string& var) {
          uint64_t v = 0;
          if (!hw::rtl_peek(top + "." + scope, var, &v))
            throw std::runtime_error("table: no register " + top + "." + scope + "." + var +
                                     " in the rtl core (hw::rtl_scopes() lists its scopes)");
          return v;
        };
        // an element from its value and flags words (the id, the side band, in the flags' top half)
        auto element = [](uint64_t v, uint64_t f) {
          Element e;
          e.v = int64_t(v);
          e.id = int32_t(uint32_t(f >> 32));
          return e;
        };
        Snapshot s;
        for (int n = 0; n < 4; ++n) {
          const std::string g = "pipe[" + std::to_string(n) + "].i_group";
          s.D.push_back((*prev_d)[size_t(n)]);
          (*prev_d)[size_t(n)] = element(reg(g, "own_d_v"), reg(g, "own_d_f"));
          std::array<Element, 3> P;
          P[0] = element(reg(g, "W0_c_v_q"), reg(g, "W0_c_f_q"));
          for (int st = 1; st < 3; ++st) {
            const std::string sg = g + ".stage[" + std::to_string(st) + "]";
            P[size_t(st)] = element(reg(sg, "W_c_v_q"), reg(sg, "W_c_f_q"));
          }
          s.P.push_back(P);
        }
        run.snaps.push_back(std::move(s));
      };
    };
  } else
  o.on_elaborate = [&](System& sys, Host& host) {
    run.sideband = SideBandDecoder(host.frames()[0].program, 4);
    rec = std::make_unique<Recorder>("recorder");
    rec->clk(sys.clk_i);
    rec->on_cycle = [&run, &sys](long) {
      Snapshot s;
      for (int n = 0; n < 4; ++n) {
        const ConvolutionGroup& g = sys.cycle_core().pipe[size_t(n)].group(kI);
        s.D.push_back(g.own_delayed());
        s.P.push_back({g.partial(0), g.partial(1), g.partial(2)});
        s.A0.push_back(g.chain0());
        s.tap.push_back({Tap{}, g.tap(1), g.tap(2), g.last_position()});
      }
      run.snaps.push_back(std::move(s));
    };
  };
  o.max_cycles = cycles;
  run_cycle_level(p, o);
  return run;
}

// The cycle at which W0-D of pipe 0 first holds a read voxel: time 1.
size_t time_one(const std::vector<Snapshot>& snaps) {
  for (size_t c = 0; c < snaps.size(); ++c)
    if (snaps[c].D[0].valid()) return c;
  throw std::runtime_error("no voxel reached W0-D");
}

}  // namespace

// Runs the Table 1/2 simulation and calls row(time, now, before) for times 1 .. last: `now` is
// the cycle of that time, `before` the cycle before it (the registers written in the last cycle).
json table_rows(int last,
               const std::function<void(json&, const SideBandDecoder&, int, const Snapshot&, const Snapshot&)>& row,
               bool rtl = false) {
  return in_child([&] {
    const TableRun run = record_table_run(2000, rtl);
    const size_t t1 = time_one(run.snaps);
    json rows = json::array();
    for (int time = 1; time <= last; ++time)
      row(rows, run.sideband, time, run.snaps[t1 + size_t(time) - 1], run.snaps[t1 + size_t(time) - 2]);
    return rows;
  });
}

json table1(bool rtl) {
  return table_rows(5, [](json& rows, const SideBandDecoder&, int time, const Snapshot& now, const Snapshot& before) {
      for (int pipe = 0; pipe < 4; ++pipe) {
        const Element& d = now.D[size_t(pipe)];
        rows.push_back({{"time", time}, {"location", "W0-D"}, {"pipe", pipe},
                        {"value", d.valid() ? json{voxel_name(int(d.v))} : json{"-"}}});
      }
      for (int s = 0; s < 3; ++s)
        for (int pipe = 0; pipe < 4; ++pipe) {
          const Element& e = before.P[size_t(pipe)][size_t(s)];
          json v = json::array();
          for (int l = 0; l < 3; ++l) {
            if (!e.valid()) v.push_back("-");
            else if (l > s) v.push_back("0");
            else v.push_back(voxel_name(int((e.v >> (7 * l)) & 127)));
          }
          rows.push_back({{"time", time}, {"location", "W" + std::to_string(s) + "-c"}, {"pipe", pipe}, {"value", v}});
        }
  }, rtl);
}

json table2() {
  return table_rows(4, [](json& rows, const SideBandDecoder& sb, int time, const Snapshot& now, const Snapshot& before) {
    // resampling position: the chain's i-slot, on its own voxel's row and slice; sheared position:
    // where the operand's voxel lies
    auto pos = [&](const Element& chain, int32_t at) -> json {
      const ShearedPosition c = sb.at(chain.id), a = sb.at(at);
      if (!c.valid || !a.valid) return json{"-", "-"};
      return json{std::to_string(chain.si) + std::to_string(c.j) + std::to_string(c.k), coords(a, "\u2020")};
    };
    // The rows the paper prints: W0-A,B and W0-a,b from time 1, W1-a,b from 2, W2-a,b at 4.
    for (int pipe = 0; pipe < 4; ++pipe)
      rows.push_back({{"time", time}, {"location", "W0-A,B"}, {"pipe", pipe},
                      {"value", pos(now.A0[size_t(pipe)], now.D[size_t(pipe)].id)}});
    const int last = time == 1 ? 0 : time < 4 ? 1 : 2;
    for (int s = 0; s <= last; ++s)
      for (int pipe = 0; pipe < 4; ++pipe)
        rows.push_back({{"time", time}, {"location", "W" + std::to_string(s) + "-a,b"}, {"pipe", pipe},
                        {"value", pos(before.P[size_t(pipe)][size_t(s)], now.tap[size_t(pipe)][size_t(s) + 1].id)}});
  });
}

}  // namespace ppconv
