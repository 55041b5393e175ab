// Wave dumps of the cycle model: FST (through GTKWave's fstapi) or VCD (written here), one time
// unit per clock cycle scaled to nanoseconds, restricted to a window of cycles and to a set of
// scopes, values written only when they change; and GTKWave save files (.gtkw) that open a dump
// with the signals grouped in named, collapsible folders.
//
// Typical use (a cycle loop):
//
//   ppconv::WaveWriter w("out/run.fst", 8.0);          // 8 ns per cycle
//   w.set_scopes({"top.pipe[0]"});                       // optional, before the declarations
//   w.set_window(1000, 1999);                            // optional, before the first sample()
//   int h = w.add_int("top.pipe[0].i_group.W0_c", 12, true);
//   for (uint64_t c = 0; c < cycles; ++c) {
//     step();
//     if (w.active(c)) w.set(h, value);                  // set() is O(1); skipping it is optional
//     w.sample(c);                                       // O(1) outside the window
//   }
//   w.close();                                           // the dump appears at its name
//   ppconv::write_gtkw("out/run.gtkw", w, {{"W", {"top.pipe[0].i_group.W0_c"}}});
//
// Names are hierarchical with '.' separators; every component but the last is a scope (a VCD
// $scope / FST scope), the last is the variable. Brackets are allowed ("pipe[2]", "W[3]"); spaces,
// control characters and empty components are not. How GTKWave names what is declared here
// (what a .gtkw file must list, gtkwave_name() below):
//   add_bool, add_int of 1 bit    -> the name itself          (VCD wire 1,  FST wire 1)
//   add_int unsigned, bits > 1    -> name + "[bits-1:0]"      (VCD wire N [N-1:0], FST wire N)
//   add_int signed, bits > 1      -> the name itself          (VCD integer N, FST integer N)
//   add_real                      -> the name itself          (VCD real 64, FST real)
// GTKWave shows integer variables as signed decimal and wires in hex (binary for 1 bit).
// An FST cannot hold zero variables (readers refuse it): one without signals (e.g. a scope filter
// that matches nothing) holds a single constant 1-bit "ppconv_no_signals" instead.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace ppconv {

class WaveWriter {
 public:
  enum class Format { fst, vcd };

  // Opens `path`; the format comes from the extension (.fst or .vcd, any case), else
  // std::invalid_argument. Timescale: time of cycle c is c * cycle_ns nanoseconds; the dump's
  // unit is 1 ns, or the coarsest of 100 ps ... 1 fs in which cycle_ns is a whole number (else
  // 1 fs, rounded). The dump is written under a temporary name in the same folder and renamed to
  // `path` by close(); std::runtime_error if that folder cannot be written.
  explicit WaveWriter(const std::string& path, double cycle_ns = 1.0);
  WaveWriter(const std::string& path, Format format, double cycle_ns = 1.0);
  ~WaveWriter();  // close(), errors swallowed (call close() to see them)
  WaveWriter(const WaveWriter&) = delete;
  WaveWriter& operator=(const WaveWriter&) = delete;

  // Writes what is pending, closes the dump and renames it to path(); idempotent.
  // std::runtime_error if the file cannot be finished or renamed.
  void close();
  // Closes the dump and removes it (its temporary files included) instead of publishing it: for a
  // run that ends in an error before it simulated anything. Idempotent; after close(), a no-op.
  void discard();
  // The scope prefixes (set_scopes) no declaration so far has matched.
  std::vector<std::string> unmatched_scopes() const;

  // Scope filter (before the first declaration, else std::logic_error): a signal is dumped only
  // if its name starts with one of the prefixes at a component boundary ("top.pipe[2]" takes
  // "top.pipe[2]" and "top.pipe[2].x", not "top.pipe[20].x"; "top.pipe" also takes
  // "top.pipe[2].x"). Empty = all (the default).
  void set_scopes(std::vector<std::string> prefixes);

  // Window (before the first sample(), else std::logic_error; first > last is
  // std::invalid_argument): only cycles first..last are dumped; the values at the first sampled
  // cycle of the window are written as the initial state, and the dump ends at the last sampled
  // cycle of the window. Default: all cycles.
  void set_window(uint64_t first, uint64_t last);

  // Declarations (before the first sample(), else std::logic_error; a bad or duplicate name, or
  // bits outside 1..64, is std::invalid_argument). Returns a handle, or -1 if the scope filter
  // drops the signal (set() on -1 is a no-op). Initial value 0.
  int add_int(const std::string& name, int bits, bool is_signed = false);
  int add_bool(const std::string& name);
  int add_real(const std::string& name);

  // Value of the current cycle: O(1), only stores the value (truncated to the signal's width,
  // two's complement for signed). set() on a real signal stores the value as a double;
  // set_real() on an integer signal is std::invalid_argument. A handle that is neither -1 nor
  // one returned by add_*() is std::out_of_range.
  void set(int handle, int64_t value) {
    if (handle < 0) return;
    Sig& s = sig_at(handle);
    const uint64_t v = s.kind == Kind::real ? real_bits(double(value)) : uint64_t(value) & s.mask;
    s.cur = v;
    if (!s.dirty && v != s.last) mark_dirty(s, handle);
  }
  void set_real(int handle, double value) {
    if (handle < 0) return;
    Sig& s = sig_at(handle);
    if (s.kind != Kind::real) not_real(handle);
    const uint64_t v = real_bits(value);
    s.cur = v;
    if (!s.dirty && v != s.last) mark_dirty(s, handle);
  }

  // Ends cycle `cycle` (strictly increasing, else std::logic_error; also after close()). Inside
  // the window it writes the values that changed since the last written cycle (cost proportional
  // to the signals set to a new value); outside the window it is O(1).
  void sample(uint64_t cycle);

  bool active(uint64_t cycle) const { return !closed_ && cycle >= first_ && cycle <= last_; }
  uint64_t signals() const { return sigs_.size(); }  // declared, after the scope filter

  const std::string& path() const { return path_; }
  Format format() const { return format_; }
  uint64_t time_of(uint64_t cycle) const { return cycle * ticks_per_cycle_; }  // in dump units
  int timescale_exponent() const { return timescale_exp_; }  // dump unit = 10^exp s (-9 = 1 ns)

  // The name GTKWave gives a declared signal (see the table above); "" if `name` is not declared
  // here (never declared, or dropped by the scope filter).
  std::string gtkwave_name(const std::string& name) const;

  enum class Kind : uint8_t { bit, uint, sint, real };
  struct Decl {
    std::string name;
    Kind kind;
    int bits;
  };
  const std::vector<Decl>& declarations() const { return decls_; }  // in declaration order

 private:
  struct Sig {
    uint64_t cur = 0;   // value of the current cycle (a double's bits for reals)
    uint64_t last = 0;  // value last written to the dump
    uint64_t mask = 0;
    Kind kind = Kind::bit;
    bool dirty = false;  // in dirty_ (set to a value different from `last` since the last sample)
  };
  struct Backend;

  static uint64_t real_bits(double d);
  Sig& sig_at(int handle) {
    if (static_cast<size_t>(handle) >= sigs_.size()) bad_handle(handle);
    return sigs_[static_cast<size_t>(handle)];
  }
  void mark_dirty(Sig& s, int handle) {
    s.dirty = true;
    dirty_.push_back(handle);
  }
  [[noreturn]] static void bad_handle(int handle);
  [[noreturn]] static void not_real(int handle);
  int declare(const std::string& name, Kind kind, int bits);
  void begin_dump();           // writes the header (declarations)
  void write_initial(uint64_t cycle);
  void emit_time(uint64_t cycle);
  void emit_value(int handle);

  std::string path_, tmp_path_;
  Format format_;
  int timescale_exp_ = -9;
  uint64_t ticks_per_cycle_ = 1;
  std::vector<std::string> scopes_;
  std::vector<bool> scope_used_;  // per prefix: some declaration matched it
  bool scopes_locked_ = false;  // a declaration was made
  uint64_t first_ = 0, last_ = UINT64_MAX;
  std::vector<Decl> decls_;
  std::unordered_map<std::string, int> index_;  // name -> handle
  std::vector<Sig> sigs_;
  std::vector<int> dirty_;
  bool sampled_ = false;        // sample() was called
  uint64_t last_cycle_ = 0;     // last sampled cycle
  bool header_done_ = false;
  bool initial_done_ = false;   // the initial state (first cycle of the window) is written
  uint64_t last_in_window_ = 0; // last sampled cycle inside the window
  bool time_emitted_ = false;
  uint64_t last_time_ = 0;      // last time stamp written (dump units)
  bool closed_ = false;
  std::unique_ptr<Backend> be_;
};

// Writes a GTKWave save file that opens `dump_file` and shows `groups`, each a named,
// collapsible folder ("@800200" / "-name" ... "@1000200" / "-name"). The dump is named relative
// to the .gtkw's folder (GTKWave resolves it against where the .gtkw is, from any working
// directory; [savefile] holds the .gtkw's absolute name for that). Signals are given by their
// full hierarchical name: if `dump_file` exists (an FST or VCD, e.g. written by WaveWriter and
// closed), each declared signal is written under GTKWave's name for it with a display format
// (binary for 1 bit, hex for unsigned vectors, signed decimal for integers); names not in the
// dump, or all names if it cannot be read, are written as given. Written through a temporary
// name and a rename; std::runtime_error if it cannot be written.
struct WaveGroup {
  std::string name;
  std::vector<std::string> signals;
};
// A signal whose dump is wider than its register (Verilator dumps the Verilog core's element words
// at 64 bits, sign-extended): the save file shows its low `bits` bits as one vector (GTKWave's
// "#{name[bits-1:0]} (i)name[W-1:0] ..." bit extraction), in signed decimal when is_signed, else
// hex. Keyed by the full name as in the groups; a signal not wider than `bits` only gets the format.
struct WaveShow {
  int bits = 0;
  bool is_signed = false;
};
using WaveShows = std::unordered_map<std::string, WaveShow>;
void write_gtkw(const std::string& gtkw_path, const std::string& dump_file,
                const std::vector<WaveGroup>& groups, const WaveShows& show = {});
// The same with the dump and its declarations taken from `dump` (open or closed), so it works
// before the dump is closed; names not declared there are written as given.
void write_gtkw(const std::string& gtkw_path, const WaveWriter& dump,
                const std::vector<WaveGroup>& groups);

}  // namespace ppconv
