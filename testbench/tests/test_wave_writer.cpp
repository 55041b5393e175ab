// WaveWriter (testbench/support/wave_writer.h): FST and VCD dumps read back (FST through fstapi's reader,
// VCD parsed here), the window and the scope filter, a dump's size following the window and not
// the run length, atomic writing, GTKWave save files; cross-checked with GTKWave's fst2vcd and
// vcd2fst when they are installed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fstapi.h"
#include "support/wave_writer.h"

using namespace ppconv;
namespace fs = std::filesystem;

namespace {

// ------------------------------------------------------------------------ a dump, read back

struct Change {
  uint64_t t;
  bool known;     // false for x/z
  uint64_t bits;  // integer value (masked to the width)
  double real;
};

struct Dump {
  int timescale_exp = 0;  // 10^exp s per unit
  uint64_t start = 0, end = 0;
  std::set<uint64_t> times;  // every time stamp that holds a change
  std::map<std::string, int> width;
  std::map<std::string, std::string> type;
  std::map<std::string, std::vector<Change>> changes;  // in file order
  size_t vars() const { return width.size(); }

  // Value at time t: the last change at or before t.
  const Change* at(const std::string& name, uint64_t t) const {
    auto it = changes.find(name);
    if (it == changes.end()) return nullptr;
    const Change* c = nullptr;
    for (const auto& ch : it->second)
      if (ch.t <= t) c = &ch;
    return c;
  }
};

Change parse_bits(uint64_t t, const std::string& v) {
  Change c{t, true, 0, 0};
  for (char ch : v) {
    if (ch != '0' && ch != '1') {
      c.known = false;
      return c;
    }
    c.bits = (c.bits << 1) | uint64_t(ch - '0');
  }
  return c;
}

// Strips a " [msb:lsb]" a converter may have put on a variable's name.
std::string strip_range(std::string n) {
  const auto sp = n.find(' ');
  if (sp != std::string::npos) n.erase(sp);
  return n;
}

struct FstCb {
  Dump* d;
  std::map<fstHandle, std::string> names;
  std::set<fstHandle> reals;
};

void fst_cb(void* user, uint64_t t, fstHandle h, const unsigned char* value) {
  auto* cb = static_cast<FstCb*>(user);
  const std::string& name = cb->names[h];
  if (cb->reals.count(h)) {
    double v;
    std::memcpy(&v, value, sizeof v);
    cb->d->changes[name].push_back({t, true, 0, v});
  } else {
    cb->d->changes[name].push_back(parse_bits(t, reinterpret_cast<const char*>(value)));
  }
  cb->d->times.insert(t);
}

Dump read_fst(const std::string& path) {
  Dump d;
  void* ctx = fstReaderOpen(path.c_str());
  if (!ctx) {
    ADD_FAILURE() << "fstReaderOpen failed on " << path;
    return d;
  }
  d.timescale_exp = fstReaderGetTimescale(ctx);
  d.start = fstReaderGetStartTime(ctx);
  d.end = fstReaderGetEndTime(ctx);
  FstCb cb{&d, {}, {}};
  std::vector<std::string> scope;
  while (fstHier* h = fstReaderIterateHier(ctx)) {
    if (h->htyp == FST_HT_SCOPE) {
      scope.push_back(h->u.scope.name);
    } else if (h->htyp == FST_HT_UPSCOPE) {
      scope.pop_back();
    } else if (h->htyp == FST_HT_VAR) {
      std::string n;
      for (const auto& s : scope) n += s + ".";
      n += strip_range(h->u.var.name);
      cb.names[h->u.var.handle] = n;
      const bool real = h->u.var.typ == FST_VT_VCD_REAL;
      if (real) cb.reals.insert(h->u.var.handle);
      d.width[n] = real ? 64 : int(h->u.var.length);
      d.type[n] = real ? "real" : h->u.var.typ == FST_VT_VCD_INTEGER ? "integer" : "wire";
    }
  }
  EXPECT_EQ(fstReaderGetVarCount(ctx), d.vars());
  fstReaderSetFacProcessMaskAll(ctx);
  fstReaderIterBlocksSetNativeDoublesOnCallback(ctx, 1);
  fstReaderIterBlocks(ctx, fst_cb, &cb, nullptr);
  fstReaderClose(ctx);
  return d;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Dump read_vcd(const std::string& path) {
  Dump d;
  std::istringstream in(slurp(path));
  std::string tok;
  std::vector<std::string> scope;
  std::map<std::string, std::string> id_name;
  bool body = false, have_time = false;
  uint64_t t = 0;
  while (in >> tok) {
    if (!body) {
      if (tok == "$timescale") {
        std::string ts, x;
        while (in >> x && x != "$end") ts += x;
        const size_t u = ts.find_first_not_of("0123456789");
        const int mult = std::atoi(ts.substr(0, u).c_str());
        const std::string unit = ts.substr(u);
        int e = unit == "s" ? 0 : unit == "ms" ? -3 : unit == "us" ? -6 : unit == "ns" ? -9
              : unit == "ps" ? -12 : unit == "fs" ? -15 : 99;
        EXPECT_NE(e, 99) << ts;
        e += mult == 100 ? 2 : mult == 10 ? 1 : 0;
        d.timescale_exp = e;
      } else if (tok == "$scope") {
        std::string type, name, end;
        in >> type >> name >> end;
        EXPECT_EQ(end, "$end");
        scope.push_back(name);
      } else if (tok == "$upscope") {
        std::string end;
        in >> end;
        EXPECT_FALSE(scope.empty());
        if (!scope.empty()) scope.pop_back();
      } else if (tok == "$var") {
        std::vector<std::string> f;
        std::string x;
        while (in >> x && x != "$end") f.push_back(x);
        EXPECT_GE(f.size(), 4u);
        if (f.size() < 4) continue;
        std::string n;
        for (const auto& s : scope) n += s + ".";
        n += f[3];
        EXPECT_EQ(id_name.count(f[2]), 0u) << "duplicate id " << f[2];
        id_name[f[2]] = n;
        d.width[n] = std::atoi(f[1].c_str());
        d.type[n] = f[0];
      } else if (tok == "$enddefinitions") {
        std::string end;
        in >> end;
        body = true;
        EXPECT_TRUE(scope.empty());
      } else if (tok[0] == '$') {
        std::string x;
        while (in >> x && x != "$end") {
        }
      }
      continue;
    }
    if (tok == "$dumpvars" || tok == "$end") continue;
    if (tok[0] == '#') {
      const uint64_t nt = std::stoull(tok.substr(1));
      EXPECT_TRUE(!have_time || nt > t) << "time stamps must increase: " << nt << " after " << t;
      if (!have_time) d.start = nt;
      t = nt;
      have_time = true;
      d.end = t;
      continue;
    }
    EXPECT_TRUE(have_time) << "value before the first time stamp: " << tok;
    std::string id, value;
    const char k = tok[0];
    if (k == 'b' || k == 'B' || k == 'r' || k == 'R') {
      value = tok.substr(1);
      in >> id;
    } else {
      value = tok.substr(0, 1);
      id = tok.substr(1);
    }
    auto it = id_name.find(id);
    EXPECT_NE(it, id_name.end()) << "unknown id " << id;
    if (it == id_name.end()) continue;
    d.times.insert(t);
    if (k == 'r' || k == 'R')
      d.changes[it->second].push_back({t, true, 0, std::strtod(value.c_str(), nullptr)});
    else
      d.changes[it->second].push_back(parse_bits(t, value));
  }
  EXPECT_TRUE(body) << "no $enddefinitions";
  return d;
}

Dump read_dump(const std::string& path) {
  return path.size() > 4 && path.substr(path.size() - 4) == ".fst" ? read_fst(path)
                                                                   : read_vcd(path);
}

// ------------------------------------------------------------------------- a small design

constexpr double kCycleNs = 8.0;

struct Design {
  int clk, w0, acc, wide, alpha, konst, far;
  explicit Design(WaveWriter& w) {
    clk = w.add_bool("top.clk");
    w0 = w.add_int("top.pipe[2].i_group.W0_c", 8);
    acc = w.add_int("top.pipe[2].i_group.acc", 16, true);
    wide = w.add_int("top.pipe[0].wide", 40);
    alpha = w.add_real("top.pipe[0].alpha");
    konst = w.add_int("top.const4", 4);
    far = w.add_int("top.pipe[20].z", 3);
  }
  static bool clk_v(uint64_t c) { return c & 1; }
  static uint64_t w0_v(uint64_t c) { return (c * 3) & 0xff; }
  static int64_t acc_v(uint64_t c) { return int64_t(c) * 37 - 2000; }
  static uint64_t wide_v(uint64_t c) { return (c * 0x123456789ull) & ((uint64_t(1) << 40) - 1); }
  static double alpha_v(uint64_t c) { return double(c) * 0.25 - 3.0 + 1.0 / 3.0; }
  static uint64_t far_v(uint64_t c) { return (c / 7) & 7; }
  void set(WaveWriter& w, uint64_t c) const {
    w.set(clk, clk_v(c));
    w.set(w0, int64_t(w0_v(c)));
    w.set(acc, acc_v(c));
    w.set(wide, int64_t(wide_v(c)));
    w.set_real(alpha, alpha_v(c));
    w.set(konst, 5);
    w.set(far, int64_t(far_v(c)));
  }
};

// Runs `cycles` cycles of the design (set() only inside the window, as callers may).
void run(WaveWriter& w, const Design& d, uint64_t cycles) {
  for (uint64_t c = 0; c < cycles; ++c) {
    if (w.active(c)) d.set(w, c);
    w.sample(c);
  }
}

// Checks every signal of the design at every cycle first..last of the dump.
// real_tol: relative tolerance on the real signal (converters may print fewer digits).
void expect_design(const Dump& d, uint64_t first, uint64_t last, bool with_far = true,
                   double real_tol = 0) {
  for (uint64_t c = first; c <= last; ++c) {
    const uint64_t t = c * uint64_t(kCycleNs);
    SCOPED_TRACE("cycle " + std::to_string(c));
    auto bits = [&](const std::string& n) -> uint64_t {
      const Change* ch = d.at(n, t);
      EXPECT_NE(ch, nullptr) << n;
      if (!ch) return ~uint64_t(0);
      EXPECT_TRUE(ch->known) << n;
      return ch->bits;
    };
    EXPECT_EQ(bits("top.clk"), uint64_t(Design::clk_v(c)));
    EXPECT_EQ(bits("top.pipe[2].i_group.W0_c"), Design::w0_v(c));
    EXPECT_EQ(bits("top.pipe[2].i_group.acc"), uint64_t(Design::acc_v(c)) & 0xffff);
    EXPECT_EQ(bits("top.pipe[0].wide"), Design::wide_v(c));
    EXPECT_EQ(bits("top.const4"), 5u);
    if (with_far) {
      EXPECT_EQ(bits("top.pipe[20].z"), Design::far_v(c));
    }
    const Change* a = d.at("top.pipe[0].alpha", t);
    ASSERT_NE(a, nullptr);
    if (real_tol == 0) {
      EXPECT_EQ(a->real, Design::alpha_v(c));
    } else {
      EXPECT_NEAR(a->real, Design::alpha_v(c), real_tol * std::fabs(Design::alpha_v(c)));
    }
  }
}

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string n = std::string("ppconv_waves_") + std::to_string(::getpid()) + "_" +
                    info->test_suite_name() + "_" + info->name();
    for (char& c : n)
      if (c == '/') c = '_';
    dir_ = fs::temp_directory_path() / n;
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string operator/(const std::string& f) const { return (dir_ / f).string(); }
  const fs::path& path() const { return dir_; }
  std::vector<std::string> files() const {  // every file below, relative
    std::vector<std::string> r;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      if (e.is_regular_file()) r.push_back(fs::relative(e.path(), dir_).generic_string());
    return r;
  }

 private:
  fs::path dir_;
};

class WaveFormat : public ::testing::TestWithParam<std::string> {
 protected:
  std::string ext() const { return GetParam(); }
};

// ------------------------------------------------------------------------------- the tests

TEST_P(WaveFormat, HundredCyclesReadBack) {
  TempDir tmp;
  const std::string path = tmp / ("run" + ext());
  {
    WaveWriter w(path, kCycleNs);
    EXPECT_EQ(w.format(), ext() == ".fst" ? WaveWriter::Format::fst : WaveWriter::Format::vcd);
    Design d(w);
    EXPECT_EQ(w.signals(), 7u);
    run(w, d, 100);
    w.close();
  }
  const Dump d = read_dump(path);
  EXPECT_EQ(d.timescale_exp, -9);
  EXPECT_EQ(d.start, 0u);
  EXPECT_EQ(d.end, 99u * 8);
  EXPECT_EQ(d.vars(), 7u);
  EXPECT_EQ(d.width.at("top.pipe[2].i_group.W0_c"), 8);
  EXPECT_EQ(d.width.at("top.pipe[0].wide"), 40);
  EXPECT_EQ(d.type.at("top.pipe[2].i_group.acc"), "integer");
  EXPECT_EQ(d.type.at("top.pipe[0].alpha"), "real");
  expect_design(d, 0, 99);
  // Only changes are written: the constant once, the slow signal once per 7 cycles.
  EXPECT_EQ(d.changes.at("top.const4").size(), 1u);
  EXPECT_EQ(d.changes.at("top.pipe[20].z").size(), 1u + 99 / 7);
  for (uint64_t t : d.times) EXPECT_EQ(t % 8, 0u);
}

TEST_P(WaveFormat, OnlyChangesAreWritten) {
  TempDir tmp;
  const std::string path = tmp / ("run" + ext());
  {
    WaveWriter w(path);
    const int a = w.add_int("top.a", 8), b = w.add_bool("top.b");
    for (uint64_t c = 0; c < 50; ++c) {
      w.set(a, c < 20 ? 7 : 9);  // one change, at cycle 20
      w.set(b, 0);
      if (c == 30) w.set(b, 1), w.set(b, 0);  // changed and back within a cycle: nothing
      w.sample(c);
    }
  }
  const Dump d = read_dump(path);
  EXPECT_EQ(d.times, (std::set<uint64_t>{0, 20}));  // the initial state, the change
  EXPECT_EQ(d.end, 49u);                              // and the end of the run
  ASSERT_TRUE(d.at("top.a", 25));
  EXPECT_EQ(d.at("top.a", 25)->bits, 9u);
  EXPECT_EQ(d.at("top.a", 19)->bits, 7u);
  EXPECT_EQ(d.at("top.b", 30)->bits, 0u);
}

TEST_P(WaveFormat, WindowRestrictsTheTimeRange) {
  TempDir tmp;
  const std::string path = tmp / ("run" + ext());
  {
    WaveWriter w(path, kCycleNs);
    w.set_window(20, 29);
    Design d(w);
    EXPECT_FALSE(w.active(19));
    EXPECT_TRUE(w.active(20));
    EXPECT_TRUE(w.active(29));
    EXPECT_FALSE(w.active(30));
    for (uint64_t c = 0; c < 100; ++c) {  // set() every cycle: the window alone restricts
      d.set(w, c);
      w.sample(c);
    }
  }
  const Dump d = read_dump(path);
  EXPECT_EQ(d.start, 20u * 8);
  EXPECT_EQ(d.end, 29u * 8);
  ASSERT_FALSE(d.times.empty());
  EXPECT_EQ(*d.times.begin(), 20u * 8);
  EXPECT_EQ(*d.times.rbegin(), 29u * 8);
  expect_design(d, 20, 29);  // the values at 20 are the initial state
}

TEST_P(WaveFormat, WindowEndsAtTheLastSampledCycle) {
  TempDir tmp;
  const std::string path = tmp / ("run" + ext());
  {
    WaveWriter w(path, kCycleNs);
    w.set_window(90, 1000);  // the run stops at 99
    Design d(w);
    run(w, d, 100);
  }
  const Dump d = read_dump(path);
  EXPECT_EQ(d.start, 90u * 8);
  EXPECT_EQ(d.end, 99u * 8);
  expect_design(d, 90, 99);
}

TEST_P(WaveFormat, ScopeFilterDropsSignals) {
  TempDir tmp;
  struct Case {
    std::vector<std::string> scopes;
    std::set<std::string> kept;
  };
  const std::vector<Case> cases = {
      {{"top.pipe[2]"}, {"top.pipe[2].i_group.W0_c", "top.pipe[2].i_group.acc"}},
      {{"top.pipe[2].i_group."}, {"top.pipe[2].i_group.W0_c", "top.pipe[2].i_group.acc"}},
      {{"top.pipe[0]", "top.clk"}, {"top.pipe[0].wide", "top.pipe[0].alpha", "top.clk"}},
      {{"top.pipe"},
       {"top.pipe[2].i_group.W0_c", "top.pipe[2].i_group.acc", "top.pipe[0].wide",
        "top.pipe[0].alpha", "top.pipe[20].z"}},
      {{"nothing"}, {}},  // an FST holds a placeholder then
  };
  int i = 0;
  for (const auto& cs : cases) {
    SCOPED_TRACE("case " + std::to_string(i));
    const std::string path = tmp / ("run" + std::to_string(i++) + ext());
    {
      WaveWriter w(path, kCycleNs);
      w.set_scopes(cs.scopes);
      Design d(w);
      EXPECT_EQ(w.signals(), cs.kept.size());
      EXPECT_EQ(d.clk < 0, !cs.kept.count("top.clk"));
      EXPECT_EQ(d.far < 0, !cs.kept.count("top.pipe[20].z"));
      EXPECT_EQ(w.gtkwave_name("top.clk").empty(), !cs.kept.count("top.clk"));
      run(w, d, 30);  // set() on dropped handles is a no-op
    }
    const Dump d = read_dump(path);
    std::set<std::string> names;
    for (const auto& [n, wd] : d.width) names.insert(n);
    if (cs.kept.empty() && ext() == ".fst") {
      EXPECT_EQ(names, std::set<std::string>{"ppconv_no_signals"});
    } else {
      EXPECT_EQ(d.vars(), cs.kept.size());
      EXPECT_EQ(names, cs.kept);
    }
  }
}

TEST_P(WaveFormat, SizeFollowsTheWindowNotTheRunLength) {
  TempDir tmp;
  auto dump = [&](const std::string& name, uint64_t cycles, bool window) {
    const std::string path = tmp / (name + ext());
    WaveWriter w(path, kCycleNs);
    if (window) w.set_window(500, 509);
    Design d(w);
    for (uint64_t c = 0; c < cycles; ++c) {
      d.set(w, c);  // every cycle, even outside the window
      w.sample(c);
    }
    w.close();
    return fs::file_size(path);
  };
  const auto short_run = dump("short", 1000, true);
  const auto long_run = dump("long", 100000, true);
  const auto full = dump("full", 1000, false);
  EXPECT_LE(long_run, short_run + short_run / 20 + 64) << short_run << " vs " << long_run;
  EXPECT_GE(long_run + long_run / 20 + 64, short_run) << short_run << " vs " << long_run;
  EXPECT_GT(full, 3 * short_run) << "a 1000-cycle dump should be much larger than 10 cycles";
}

TEST_P(WaveFormat, WrittenAtomically) {
  TempDir tmp;
  const std::string path = tmp / ("run" + ext());
  {
    WaveWriter w(path, kCycleNs);
    Design d(w);
    run(w, d, 50);
    EXPECT_FALSE(fs::exists(path)) << "the dump appears only on close()";
    w.close();
    EXPECT_TRUE(fs::exists(path));
    w.close();  // idempotent
    EXPECT_THROW(w.sample(60), std::logic_error);
  }
  EXPECT_EQ(tmp.files(), std::vector<std::string>{"run" + ext()});
  {
    WaveWriter w(tmp / ("dtor" + ext()));
    w.add_bool("top.x");
    w.sample(0);
  }  // the destructor closes
  EXPECT_TRUE(fs::exists(tmp / ("dtor" + ext())));
  EXPECT_EQ(tmp.files().size(), 2u);
}

TEST_P(WaveFormat, NoSignalsOrNoSamples) {
  TempDir tmp;
  {
    WaveWriter w(tmp / ("empty" + ext()));
    for (uint64_t c = 0; c < 10; ++c) w.sample(c);
  }
  {
    WaveWriter w(tmp / ("nosample" + ext()));
    w.add_int("top.x", 5);
  }
  const Dump empty = read_dump(tmp / ("empty" + ext()));
  if (ext() == ".fst") {  // an FST cannot be empty: a placeholder says so
    EXPECT_EQ(empty.width, (std::map<std::string, int>{{"ppconv_no_signals", 1}}));
  } else {
    EXPECT_EQ(empty.vars(), 0u);
  }
  EXPECT_EQ(read_dump(tmp / ("nosample" + ext())).vars(), 1u);
  EXPECT_EQ(tmp.files().size(), 2u);
}

TEST_P(WaveFormat, Timescale) {
  TempDir tmp;
  const std::string path = tmp / ("run" + ext());
  {
    WaveWriter w(path, 2.5);  // 2.5 ns = 25 x 100 ps
    EXPECT_EQ(w.timescale_exponent(), -10);
    EXPECT_EQ(w.time_of(4), 100u);
    const int x = w.add_int("top.x", 8);
    for (uint64_t c = 0; c < 5; ++c) w.set(x, int64_t(c)), w.sample(c);
  }
  const Dump d = read_dump(path);
  EXPECT_EQ(d.timescale_exp, -10);
  EXPECT_EQ(d.end, 100u);
  EXPECT_EQ(d.at("top.x", 75)->bits, 3u);
  if (ext() == ".vcd") {
    EXPECT_NE(slurp(path).find("$timescale 100ps $end"), std::string::npos);
  }
  WaveWriter w1(tmp / ("a" + ext()), 1.0);
  EXPECT_EQ(w1.timescale_exponent(), -9);
  WaveWriter w2(tmp / ("b" + ext()), 0.001);
  EXPECT_EQ(w2.timescale_exponent(), -12);
  EXPECT_EQ(w2.time_of(1), 1u);
}

TEST_P(WaveFormat, GtkwNamesTheDumpRelativeAndEveryGroupAndSignal) {
  TempDir tmp;
  fs::create_directories(tmp.path() / "waves");
  fs::create_directories(tmp.path() / "view");
  const std::string dump = tmp / ("waves/run" + ext());
  const std::string gtkw = tmp / "view/run.gtkw", gtkw2 = tmp / "view/run2.gtkw";
  const std::vector<WaveGroup> groups = {
      {"Pipeline 2", {"top.pipe[2].i_group.W0_c", "top.pipe[2].i_group.acc"}},
      {"Misc", {"top.clk", "top.pipe[0].alpha", "top.pipe[0].wide", "top.not_dumped"}},
  };
  {
    WaveWriter w(dump, kCycleNs);
    Design d(w);
    run(w, d, 20);
    write_gtkw(gtkw2, w, groups);  // from the writer, before close
    w.close();
  }
  write_gtkw(gtkw, dump, groups);  // from the closed dump
  const std::string text = slurp(gtkw);
  auto without_savefile = [](std::string t) {
    const auto a = t.find("[savefile]");
    return a == std::string::npos ? t : t.erase(a, t.find('\n', a) - a);
  };
  EXPECT_EQ(without_savefile(text), without_savefile(slurp(gtkw2)));
  EXPECT_NE(text.find("[dumpfile] \"../waves/run" + ext() + "\"\n"), std::string::npos) << text;
  EXPECT_NE(text.find("[savefile] \"" + fs::weakly_canonical(gtkw).generic_string() + "\"\n"),
            std::string::npos)
      << text;
  // Each group a folder, each signal under GTKWave's name with a display format.
  const std::string expected =
      "@800200\n-Pipeline 2\n"
      "@22\ntop.pipe[2].i_group.W0_c[7:0]\n"
      "@420\ntop.pipe[2].i_group.acc\n"
      "@1000200\n-Pipeline 2\n"
      "@800200\n-Misc\n"
      "@28\ntop.clk\n"
      "@20\ntop.pipe[0].alpha\n"
      "@22\ntop.pipe[0].wide[39:0]\n"
      "@20\ntop.not_dumped\n"
      "@1000200\n-Misc\n";
  EXPECT_NE(text.find(expected), std::string::npos) << text;
  EXPECT_EQ(tmp.files().size(), 3u);

  // A dump that cannot be read: names as given.
  write_gtkw(tmp / "other.gtkw", tmp / "missing.fst", {{"G", {"top.x"}}});
  const std::string other = slurp(tmp / "other.gtkw");
  EXPECT_NE(other.find("[dumpfile] \"missing.fst\""), std::string::npos) << other;
  EXPECT_NE(other.find("@800200\n-G\n@20\ntop.x\n@1000200\n-G\n"), std::string::npos) << other;

  // A register narrower than its dump (the rtl level's 64-bit element words): its low bits as one
  // vector of GTKWave's bit extractions, (i) counted from the dump's most significant bit, in
  // signed decimal; a signed integer already at its width only gets the format.
  const WaveShows show = {{"top.pipe[0].wide", {14, true}}, {"top.pipe[2].i_group.acc", {8, true}}};
  write_gtkw(tmp / "shown.gtkw", dump, {{"G", {"top.pipe[0].wide", "top.pipe[2].i_group.acc"}}}, show);
  const std::string shown = slurp(tmp / "shown.gtkw");
  std::string bits;
  for (int i = 26; i <= 39; ++i) bits += " (" + std::to_string(i) + ")top.pipe[0].wide[39:0]";
  EXPECT_NE(shown.find("@420\n#{top.pipe[0].wide[13:0]}" + bits + "\n@420\ntop.pipe[2].i_group.acc\n"),
            std::string::npos)
      << shown;
}

// GTKWave's own converters read what is written here (optional: needs the gtkwave package).
TEST_P(WaveFormat, GtkwaveConvertersAgree) {
  const std::string tool = ext() == ".fst" ? PPCONV_FST2VCD : PPCONV_VCD2FST;
  if (tool.empty() || tool.find("NOTFOUND") != std::string::npos || !fs::exists(tool))
    GTEST_SKIP() << "GTKWave's fst2vcd/vcd2fst not installed";
  TempDir tmp;
  const std::string path = tmp / ("run" + ext());
  {
    WaveWriter w(path, kCycleNs);
    Design d(w);
    run(w, d, 100);
  }
  const std::string out = tmp / (ext() == ".fst" ? "conv.vcd" : "conv.fst");
  const std::string cmd = ext() == ".fst" ? tool + " -f '" + path + "' -o '" + out + "'"
                                          : tool + " '" + path + "' '" + out + "'";
  ASSERT_EQ(std::system((cmd + " >/dev/null 2>&1").c_str()), 0) << cmd;
  const Dump d = read_dump(out);
  EXPECT_EQ(d.vars(), 7u);
  EXPECT_EQ(d.end, 99u * 8);
  expect_design(d, 0, 99, true, 1e-15);
}

INSTANTIATE_TEST_SUITE_P(Formats, WaveFormat, ::testing::Values(".fst", ".vcd"),
                         [](const auto& p) { return p.param.substr(1); });

TEST(WaveWriter, Errors) {
  TempDir tmp;
  EXPECT_THROW(WaveWriter(tmp / "x.txt"), std::invalid_argument);
  EXPECT_THROW(WaveWriter(tmp / "x.vcd", 0.0), std::invalid_argument);
  EXPECT_THROW(WaveWriter(tmp / "x.vcd", -1.0), std::invalid_argument);
  EXPECT_THROW(WaveWriter(tmp / "no/such/dir/x.vcd"), std::runtime_error);
  EXPECT_THROW(WaveWriter(tmp / "no/such/dir/x.fst"), std::runtime_error);
  {
    WaveWriter w(tmp / "x.VCD", WaveWriter::Format::vcd);
    EXPECT_THROW(w.set_window(5, 4), std::invalid_argument);
    EXPECT_THROW(w.add_int("top.x", 0), std::invalid_argument);
    EXPECT_THROW(w.add_int("top.x", 65), std::invalid_argument);
    EXPECT_THROW(w.add_int("top x", 8), std::invalid_argument);
    EXPECT_THROW(w.add_int("top..x", 8), std::invalid_argument);
    EXPECT_THROW(w.add_int(".x", 8), std::invalid_argument);
    EXPECT_THROW(w.add_int("top.", 8), std::invalid_argument);
    EXPECT_THROW(w.add_int("", 8), std::invalid_argument);
    const int x = w.add_int("top.x", 64, true);
    EXPECT_THROW(w.add_bool("top.x"), std::invalid_argument);
    EXPECT_THROW(w.set_scopes({"top"}), std::logic_error);
    EXPECT_THROW(w.set_real(x, 1.0), std::invalid_argument);
    EXPECT_THROW(w.set(x + 1, 1), std::out_of_range);
    w.set(-1, 3);  // a dropped signal: no-op
    w.set(x, INT64_MIN);
    w.sample(3);
    EXPECT_THROW(w.sample(3), std::logic_error);
    EXPECT_THROW(w.sample(2), std::logic_error);
    EXPECT_THROW(w.add_bool("top.y"), std::logic_error);
    EXPECT_THROW(w.set_window(0, 10), std::logic_error);
    w.sample(10);
  }
  const Dump d = read_vcd(tmp / "x.VCD");
  EXPECT_EQ(d.at("top.x", 3)->bits, uint64_t(INT64_MIN));
}

TEST(WaveWriter, GtkwaveNames) {
  TempDir tmp;
  WaveWriter w(tmp / "x.fst");
  w.add_bool("a.b");
  w.add_int("a.u1", 1);
  w.add_int("a.u8", 8);
  w.add_int("a.s8", 8, true);
  w.add_real("a.r");
  w.add_int("a.W[3]", 12);
  EXPECT_EQ(w.gtkwave_name("a.b"), "a.b");
  EXPECT_EQ(w.gtkwave_name("a.u1"), "a.u1");
  EXPECT_EQ(w.gtkwave_name("a.u8"), "a.u8[7:0]");
  EXPECT_EQ(w.gtkwave_name("a.s8"), "a.s8");
  EXPECT_EQ(w.gtkwave_name("a.r"), "a.r");
  EXPECT_EQ(w.gtkwave_name("a.W[3]"), "a.W[3][11:0]");
  EXPECT_EQ(w.gtkwave_name("a.nope"), "");
  ASSERT_EQ(w.declarations().size(), 6u);
  EXPECT_EQ(w.declarations()[1].kind, WaveWriter::Kind::bit);
}

// Leaf names with brackets survive both formats (and their GTKWave names match in .gtkw files).
TEST_P(WaveFormat, BracketsInLeafNames) {
  TempDir tmp;
  const std::string path = tmp / ("run" + ext());
  const std::vector<std::string> names = {"top.W[3]", "top.b[1]", "top.s[2]", "top.r[0]"};
  {
    WaveWriter w(path);
    const int a = w.add_int(names[0], 12), b = w.add_bool(names[1]);
    const int s = w.add_int(names[2], 6, true), r = w.add_real(names[3]);
    for (uint64_t c = 0; c < 4; ++c) {
      w.set(a, int64_t(c * 100));
      w.set(b, c & 1);
      w.set(s, -int64_t(c));
      w.set_real(r, double(c) / 2);
      w.sample(c);
    }
  }
  const Dump d = read_dump(path);
  std::set<std::string> got;
  for (const auto& [n, wd] : d.width) got.insert(n);
  EXPECT_EQ(got, std::set<std::string>(names.begin(), names.end()));
  EXPECT_EQ(d.at("top.W[3]", 3)->bits, 300u);
  EXPECT_EQ(d.at("top.b[1]", 3)->bits, 1u);
  EXPECT_EQ(d.at("top.s[2]", 3)->bits, uint64_t(-3) & 63);
  EXPECT_EQ(d.at("top.r[0]", 3)->real, 1.5);
  write_gtkw(tmp / "v.gtkw", path, {{"G", names}});
  const std::string text = slurp(tmp / "v.gtkw");
  EXPECT_NE(text.find("\ntop.W[3][11:0]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\ntop.b[1]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\ntop.s[2]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\ntop.r[0]\n"), std::string::npos) << text;
}

}  // namespace
