#include "levels/tables.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "levels/cycle_level.h"
#include "levels/host.h"
#include "levels/sideband.h"
#include "levels/tlm_level.h"
#include "modules/system.h"

namespace ppconv {
namespace {

using namespace hw;
using nlohmann::json;

// A frame for the architecture alone: a V^3 volume, parallel view along +z (i = x, j = y, k = z,
// no mirror), the given kernel and N_p, as the paper draws the stream (no border slots).
Prepared arch_scene(int V, int Np, KernelKind kind, double tm_ns = 8.0, bool with_volume = true) {
  Prepared p;
  p.source = "table";
  p.volume.dims = {V, V, V};
  p.volume.bits = 8;
  if (with_volume) p.volume.data.assign(size_t(V) * V * V, 0);
  p.transfer = TransferFunction{};
  p.view.perspective = false;
  p.view.yaw = p.view.pitch = 0;
  p.view.image_w = p.view.image_h = 16;
  Kernel k;
  k.kind = kind;
  k.M = kernel_taps(kind, 3, 1.0);
  p.fz = factorize(p.view, p.volume.dims, k.phi(), p.source);
  p.cfg = elaborate(p.volume.dims, 8, k, Formats{}, Np, tm_ns, p.source, 0, std::max(p.fz.base_w, p.fz.base_h));
  return p;
}

// Samples every register the tables read, once a cycle on the falling edge (after the
// pipelines' rising-edge update).
class Recorder : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  std::function<void(long)> on_cycle;
  explicit Recorder(sc_core::sc_module_name n) : sc_module(n) {
    SC_HAS_PROCESS(Recorder);
    SC_METHOD(tick);
    sensitive << clk.neg();
    dont_initialize();
  }

 private:
  void tick() {
    if (on_cycle) on_cycle(cycle_);
    ++cycle_;
  }
  long cycle_ = 0;
};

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

TableRun record_table_run(int cycles) {
  Prepared p = arch_scene(4, 4, KernelKind::lagrange3);
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) p.volume.at(x, y, z) = uint16_t(1 + x + 4 * y + 16 * z);
  TableRun run;
  std::unique_ptr<Recorder> rec;
  CycleOptions o;
  o.cross_check = false;
  o.table = TableMode{true, 128};
  o.on_elaborate = [&](System& sys, Host& host) {
    run.sideband = SideBandDecoder(host.frames()[0].program, 4);
    rec = std::make_unique<Recorder>("recorder");
    rec->clk(sys.clk_i);
    rec->on_cycle = [&run, &sys](long) {
      Snapshot s;
      for (int n = 0; n < 4; ++n) {
        const ConvolutionGroup& g = sys.core.pipe[size_t(n)].group(kI);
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

json in_child(const std::function<json()>& f) {
  if (std::getenv("PPCONV_NO_FORK")) return f();  // debugging: one simulation, in this process
  std::fflush(stdout);
  std::fflush(stderr);
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe() failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork() failed");
  if (pid == 0) {
    close(fds[0]);
    int rc = 0;
    std::string out;
    try {
      out = f().dump();
    } catch (const std::exception& e) {
      out = json{{"error", e.what()}}.dump();
      rc = 3;
    } catch (...) {
      out = json{{"error", "unknown exception in the simulation"}}.dump();
      rc = 3;
    }
    size_t off = 0;
    while (off < out.size()) {
      const ssize_t n = write(fds[1], out.data() + off, out.size() - off);
      if (n <= 0) break;
      off += size_t(n);
    }
    close(fds[1]);
    _exit(rc);
  }
  close(fds[1]);
  std::string text;
  char buf[65536];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) text.append(buf, size_t(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (text.empty()) throw std::runtime_error("simulation child process failed");
  json j = json::parse(text);
  if (j.is_object() && j.contains("error")) throw std::runtime_error(j["error"].get<std::string>());
  return j;
}

// Runs the Table 1/2 simulation and calls row(time, now, before) for times 1 .. last: `now` is
// the cycle of that time, `before` the cycle before it (the registers written in the last cycle).
json table_rows(int last,
               const std::function<void(json&, const SideBandDecoder&, int, const Snapshot&, const Snapshot&)>& row) {
  return in_child([&] {
    const TableRun run = record_table_run(2000);
    const size_t t1 = time_one(run.snaps);
    json rows = json::array();
    for (int time = 1; time <= last; ++time)
      row(rows, run.sideband, time, run.snaps[t1 + size_t(time) - 1], run.snaps[t1 + size_t(time) - 2]);
    return rows;
  });
}

json table1() {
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
  });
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

namespace {

// Tag tracking on the data path. Every element carries the id of the voxel read that started
// it (id = stream cycle * N_p + pipeline), so the cycle it was read is known: a tap consumed by
// stage s in cycle c came over s lateral hops and waited c - (arrival + s) cycles on its tap path
// (the folding selector's choice); a chain's partial sum leaving stage 0 in cycle c0 enters stage
// 1 in cycle c1 = c0 + 1 + the j- or k-delay.
struct PathDelays {  // tap delay by (folds crossed f, across the row's wrap)
  std::map<std::pair<int, bool>, long> d;
  bool consistent = true;
  void see(int f, bool wrap, long delay) {
    auto [it, fresh] = d.emplace(std::make_pair(f, wrap), delay);
    if (!fresh && it->second != delay) consistent = false;
  }
  long at(int f, bool wrap) const {
    auto it = d.find({f, wrap});
    return it == d.end() ? -1 : it->second;
  }
  // One folding delay: a tap that crosses one more fold waits one cycle less.
  long folding() const {
    for (const auto& [key, v] : d)
      if (!key.second && at(key.first + 1, false) >= 0) return v - at(key.first + 1, false);
    return -1;
  }
  // The left-folding delay: what a tap across the row's wrap waits more than one with as many
  // folds that does not wrap (derived from the direct path when no such tap exists, V = N_p).
  long left_folding(long fold) const {
    for (const auto& [key, v] : d)
      if (key.second) {
        if (at(key.first, false) >= 0) return v - at(key.first, false);
        if (at(0, false) >= 0 && fold >= 0) return v - (at(0, false) - key.first * fold);
      }
    return -1;
  }
};

struct ChainDelay {
  int32_t id = -1;
  long c0 = -1, c1 = -1;
  void see(const Element& p0, const Element& p1, long c) {
    if (id < 0 && p0.valid()) id = p0.id, c0 = c;
    if (id >= 0 && c1 < 0 && p1.id == id) c1 = c;
  }
  long delay() const { return c1 >= 0 ? c1 - c0 - 1 : -1; }
};

// dims: the volume (a cube of side V when all equal); the stream is the paper's (no border slots).
json measure_delays(std::array<int, 3> dims, int Np, Fault fault = FAULT_NONE) {
  const int V = std::max({dims[0], dims[1], dims[2]});
  Prepared p = arch_scene(V, Np, KernelKind::lagrange3);
  if (dims != std::array<int, 3>{V, V, V}) {
    p.volume = Volume();
    p.volume.dims = dims;
    p.volume.bits = 8;
    p.volume.data.assign(size_t(dims[0]) * dims[1] * dims[2], 0);
    p.fz = factorize(p.view, dims, p.cfg.kernel.phi(), p.source);
    p.cfg = elaborate(dims, 8, p.cfg.kernel, Formats{}, Np, 8.0, p.source, 0, std::max(p.fz.base_w, p.fz.base_h));
  }
  const int n = Np > 1 ? 1 : 0;  // any pipeline would do
  PathDelays taps_i, taps_j;
  ChainDelay j, k;
  long fold_in = -1, fold_out = -1;
  int32_t fold_id = -1;
  long row = 0, slice = 0, pre = 0, lat_i = 0, ext_i = 0, folds = 0;
  std::unique_ptr<Recorder> rec;
  CycleOptions o;
  o.cross_check = false;
  o.fault = fault;
  o.on_elaborate = [&](System& sys, Host& host) {
    const FrameProgram& prog = host.frames()[0].program;
    row = prog.get(ROW_CYCLES);
    slice = prog.get(SLICE_CYCLES);
    pre = prog.get(PREAMBLE);
    ext_i = prog.get(EXT_I);
    folds = sys.core.params().folds;
    rec = std::make_unique<Recorder>("recorder");
    rec->clk(sys.clk_i);
    rec->on_cycle = [&, &sys = sys, &host = host](long c) {
      const long start = host.frames()[0].start;
      if (start < 0) return;
      const long e0 = start + 1;  // the core's first edge of the frame
      const int Npp = sys.core.params().Np, M = sys.core.params().M;
      lat_i = sys.core.pipe[0].group(kI).latency();
      for (int q = 0; q < Npp; ++q)  // every pipeline: the wraps happen in the last ones
        for (int grp = kI; grp <= kJ; ++grp) {
          const ConvolutionGroup& G = sys.core.pipe[size_t(q)].group(Axis(grp));
          for (int s = 1; s < M; ++s) {
            const Tap& t = G.tap(s);
            if (!t.valid()) continue;
            // the tap entered its pipeline as that pipeline's own element at `arrival`
            const long arrival = e0 + 2 + pre + t.id / Npp + (grp == kI ? 0 : lat_i);
            const int pv = q;  // the view is not mirrored: the pipeline's stream position is its index
            (grp == kI ? taps_i : taps_j).see((pv + s) / Npp, G.tap_path(s) == TapPath::left_folded, c - arrival - s);
          }
        }
      const auto& pp = sys.core.pipe[size_t(n)];
      j.see(pp.group(kJ).partial(0), pp.group(kJ).partial(1), c);
      k.see(pp.group(kK).partial(0), pp.group(kK).partial(1), c);
      // the folding delay: an impulse through the folding-delay registers (the own element's,
      // A of them), from the cycle it enters to the cycle it reaches W0-D
      const Element& d = pp.group(kI).own_delayed();
      if (fold_id < 0 && d.valid()) {
        fold_id = d.id;
        fold_in = e0 + 2 + pre + d.id / Npp;
        fold_out = c;
      }
    };
  };
  o.max_cycles = 0;  // set below, once the frame's length is known
  {
    // the run: the preamble, two slices and a few rows past the first read are enough
    FrameSpec fs;
    fs.core = &p.cfg.core;
    fs.layout = p.cfg.layout;
    fs.fz = &p.fz;
    fs.kernel = p.cfg.kernel;
    fs.transfer = &p.transfer;
    const FrameProgram prog = program_frame(fs);
    o.max_cycles = long(prog.writes.size()) + 4 + prog.get(PREAMBLE) + 2 * prog.get(SLICE_CYCLES) +
                   4 * prog.get(ROW_CYCLES) + 200;
  }
  run_cycle_level(p, o);
  const long fold_total = fold_out >= 0 ? fold_out - fold_in : -1;
  const long folding = folds > 0 && fold_total >= 0 ? fold_total / folds : -1;
  json paths = json::object();
  for (const auto& [key, v] : taps_i.d)
    paths[std::string(key.second ? "wrap" : "no wrap") + ", folds " + std::to_string(key.first)] = v;
  const long fold_path = taps_i.folding();
  return {{"V", V},
          {"dims", dims},
          {"Np", Np},
          {"j_delay", j.delay()},
          {"k_delay", k.delay()},
          {"left_folding_delay", taps_i.left_folding(fold_path >= 0 ? fold_path : folding)},
          {"left_folding_delay_j_group", taps_j.left_folding(fold_path >= 0 ? fold_path : folding)},
          {"folding_delay", folding},
          {"folding_delay_method", "an impulse through the folding-delay registers (the own element's, A = " +
                                       std::to_string(folds) + "), per register"},
          {"folding_delay_tap_paths", fold_path},
          {"tap_paths_consistent", taps_i.consistent && taps_j.consistent},
          {"tap_delays_i_group", paths},
          {"row_cycles", row},
          {"slice_cycles", slice},
          {"ext_i", ext_i},
          {"fault", fault_name(fault)},
          {"formula", {{"j_delay", V / Np}, {"k_delay", long(V) * V / Np}, {"left_folding_delay", V / Np}, {"folding_delay", 1}}}};
}

}  // namespace

json table3(int V, int Np, hw::Fault fault) {
  json rows = json::array();
  if (V > 0 && Np > 0) {
    rows.push_back(in_child([=] { return measure_delays({V, V, V}, Np, fault); }));
    return rows;
  }
  for (int v : {4, 8, 16, 32, 64, 256})
    for (int np : {1, 2, 4, 8, 16})
      if (np <= v) rows.push_back(in_child([=] { return measure_delays({v, v, v}, np, fault); }));
  return rows;
}

json table3_extents(std::array<int, 3> dims, int Np) {
  return in_child([=] { return measure_delays(dims, Np); });
}

// The whole frame of a V^3 cube at N_p with lagrange2, as the tlm level times it (timing only: its
// estimate is the cycle level's count, tested): register writes, frame_start, preamble, reads, drain.
long whole_frame_cycles(int V, int Np, double tm_ns) {
  const json j = in_child([=] {
    const Prepared p = arch_scene(V, Np, KernelKind::lagrange2, tm_ns, false);
    TlmOptions o;
    o.timing_only = true;
    const TlmResult r = run_tlm_level(p, o);
    if (!r.failure.empty()) throw std::runtime_error(r.failure);
    return json{{"cycles", r.cycles_estimate}};
  });
  return j["cycles"].get<long>();
}

json table4(double tm_ns, bool whole_frame) {
  // Measure one frame per N_p: the read period (first read to last read) and the whole frame.
  json measured = json::array();
  for (int np : {2, 4, 8, 16, 32, 64}) {
    const int V = std::max(16, 2 * np);
    measured.push_back(in_child([=] {
      Prepared p = arch_scene(V, np, KernelKind::lagrange2, tm_ns);
      long first = -1, last = -1;
      uint64_t reads = 0;
      long frame = 0;
      std::unique_ptr<Recorder> rec;
      CycleOptions o;
      o.cross_check = false;
      o.on_elaborate = [&](System& sys, Host&) {
        rec = std::make_unique<Recorder>("recorder");
        rec->clk(sys.clk_i);
        rec->on_cycle = [&, &sys = sys](long c) {
          uint64_t r = 0;
          for (auto& b : sys.bank) r += b.reads();
          if (r > reads) {
            if (first < 0) first = c;
            last = c;
            reads = r;
          }
        };
      };
      const CycleResult cr = run_cycle_level(p, o);
      frame = cr.frame().cycles;
      return json{{"V", V}, {"Np", np}, {"read_period_cycles", last - first + 1}, {"reads", reads},
                  {"frame_cycles", frame}};
    }));
  }
  json rows = json::array();
  for (const auto& m : measured) {
    const double V = m["V"].get<double>();
    const int np = m["Np"].get<int>();
    const double cycles_per_voxel = m["read_period_cycles"].get<double>() / (V * V * V);  // measured: 1/N_p
    for (int nf : {30, 20, 10}) {
      // Equation 15 with the measured cost: V^3 * cycles_per_voxel * T_m * N_f <= 1; the paper
      // rounds the root to the nearest integer (e.g. 202.7 -> 203 for N_p = 2 at 30 Hz).
      const double vmax = std::cbrt(1.0 / (nf * tm_ns * 1e-9 * cycles_per_voxel));
      json row = {{"frames_per_s", nf}, {"Np", np}, {"Vmax", int(std::lround(vmax))}, {"Vmax_exact", vmax},
                  {"measured", m}};
      if (whole_frame) {
        // The largest V (a multiple of N_p) whose whole frame fits 1/N_f.
        const double budget = 1.0 / (nf * tm_ns * 1e-9);
        int v = int(std::floor(vmax)) / np * np;
        long cyc = 0;
        while (v > np && double(cyc = whole_frame_cycles(v, np, tm_ns)) > budget) v -= np;
        row["Vmax_whole_frame"] = v;
        row["whole_frame_cycles"] = cyc;
        row["whole_frame_budget_cycles"] = budget;
      }
      rows.push_back(row);
    }
  }
  return rows;
}

std::string format_table(int n, const json& t) {
  std::ostringstream os;
  auto cell = [](const json& v) {
    std::string s;
    if (v.size() == 1) return v[0].get<std::string>();
    s = "(";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i].get<std::string>();
    return s + ")";
  };
  if (n == 1 || n == 2) {
    os << (n == 1 ? "Table 1: data flow of the i-direction 1D convolution (V = N_p = 4, M = 3), from the cycle level's registers\n"
                  : "Table 2: resampling and sheared positions (i-direction), from the cycle level's registers\n");
    os << "time  location  pipe 0                 pipe 1                 pipe 2                 pipe 3\n";
    for (size_t r = 0; r < t.size(); r += 4) {
      char head[32];
      std::snprintf(head, sizeof head, "%-5d %-9s", t[r]["time"].get<int>(), t[r]["location"].get<std::string>().c_str());
      os << head;
      for (int p = 0; p < 4; ++p) {
        char c[64];
        std::snprintf(c, sizeof c, " %-22s", cell(t[r + size_t(p)]["value"]).c_str());
        os << c;
      }
      os << "\n";
    }
    if (n == 1)
      os << "(p, q, r) = p W1 + q W2 + r W3 with W1 = 1, W2 = 128, W3 = 128^2.\n"
            "Note: at time 5, W0-D follows equation 12, (0 + 0 + 1) mod 4 puts v001 in bank 1: the row reads\n"
            "v301 v001 v101 v201; the copy of the paper prints v001 v101 v201 v301.\n";
  } else if (n == 3) {
    os << "Table 3: delays measured on the elaborated design (units of T_m), beside the paper's formulas\n"
          "(j-, k-delay: a chain's partial sum from stage 0 to stage 1, by its tag; left folding: what a tap waits on\n"
          " its path across the row's wrap beyond one that does not wrap; folding: an impulse through the folding-delay\n"
          " registers)\n";
    os << "   V  N_p | j-delay (V/N_p) | k-delay (V^2/N_p) | left folding (V/N_p) | folding (1)\n";
    for (const auto& r : t) {
      char line[160];
      std::snprintf(line, sizeof line, "%4d %4d | %6ld (%6d)  | %8ld (%8ld) | %8ld (%6d)      | %3ld (1)\n", r["V"].get<int>(),
                    r["Np"].get<int>(), r["j_delay"].get<long>(), r["formula"]["j_delay"].get<int>(),
                    r["k_delay"].get<long>(), r["formula"]["k_delay"].get<long>(), r["left_folding_delay"].get<long>(),
                    r["formula"]["left_folding_delay"].get<int>(), r["folding_delay"].get<long>());
      os << line;
    }
  } else if (n == 4) {
    os << "Table 4: maximum volume dimension V for a frame rate. Paper's model: equation 15 with the read cycles\n"
          "per voxel counted in simulation (1/N_p), rounded to the nearest integer as the paper does; in brackets,\n"
          "the largest V (a multiple of N_p) whose whole measured frame (register writes, preamble, reads, drain)\n"
          "fits 1/N_f\n";
    os << "N_f \\ N_p";
    for (int np : {2, 4, 8, 16, 32, 64}) os << "\t" << np;
    os << "\n";
    for (int nf : {30, 20, 10}) {
      os << nf;
      for (const auto& r : t)
        if (r["frames_per_s"].get<int>() == nf) {
          os << "\t" << r["Vmax"].get<int>();
          if (r.contains("Vmax_whole_frame")) os << " [" << r["Vmax_whole_frame"].get<int>() << "]";
        }
      os << "\n";
    }
  }
  return os.str();
}

}  // namespace ppconv
