// Wave dumps (FST through GTKWave's fstapi, VCD by hand) and GTKWave save files: see
// wave_writer.h.
#include "support/wave_writer.h"

#include "support/interrupt.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "fstapi.h"

namespace ppconv {

namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Splits a hierarchical name into its components; std::invalid_argument if a component is
// empty or the name holds whitespace or control characters.
std::vector<std::string> split_name(const std::string& name) {
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u <= ' ' || u == 0x7f)
      throw std::invalid_argument("wave signal name '" + name +
                                  "': spaces and control characters are not allowed");
  }
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const size_t dot = name.find('.', start);
    parts.push_back(name.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (parts.back().empty())
      throw std::invalid_argument("wave signal name '" + name + "': empty component");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

// "top.pipe[2]" matches "top.pipe[2]", "top.pipe[2].x", "top.pipe[2][1]", not "top.pipe[20]".
bool prefix_matches(const std::string& prefix, const std::string& name) {
  if (prefix.empty()) return true;
  if (name.size() < prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return false;
  if (name.size() == prefix.size()) return true;
  const char next = name[prefix.size()];
  return next == '.' || next == '[';
}

std::string vcd_timescale(int exp) {
  // exp in -15..-9
  static const char* const units[] = {"fs", "ps", "ns"};
  const int e = exp + 15;  // 0..6
  static const char* const mult[] = {"1", "10", "100"};
  return std::string(mult[e % 3]) + units[e / 3];
}

std::string vcd_id(size_t i) {
  std::string id;
  do {
    id += char('!' + i % 94);
    i /= 94;
  } while (i);
  return id;
}

void append_bin(std::string& out, uint64_t v) {
  if (v == 0) {
    out += '0';
    return;
  }
  const int n = 64 - __builtin_clzll(v);
  char tmp[64];
  for (int i = 0; i < n; ++i) tmp[i] = char('0' + ((v >> (n - 1 - i)) & 1));
  out.append(tmp, size_t(n));
}

double bits_real(uint64_t b) {
  double d;
  std::memcpy(&d, &b, sizeof d);
  return d;
}

std::string temp_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// Tree of scopes built from the dotted names, children in order of first appearance.
struct ScopeNode {
  std::string name;
  std::vector<int> vars;  // handles
  std::vector<std::unique_ptr<ScopeNode>> kids;
  std::unordered_map<std::string, ScopeNode*> index;
  ScopeNode* child(const std::string& n) {
    auto it = index.find(n);
    if (it != index.end()) return it->second;
    kids.push_back(std::make_unique<ScopeNode>());
    kids.back()->name = n;
    index[n] = kids.back().get();
    return kids.back().get();
  }
};

}  // namespace

// ------------------------------------------------------------------------------------ backend

struct WaveWriter::Backend {
  Format fmt = Format::fst;
  // VCD
  FILE* f = nullptr;
  std::string buf;
  std::vector<std::string> ids;  // per handle
  bool io_error = false;
  // FST
  void* fst = nullptr;
  std::vector<fstHandle> fh;  // per handle
  fstHandle placeholder = 0;  // the variable of an FST without signals (0: none)

  void flush() {
    if (!f || buf.empty()) return;
    if (std::fwrite(buf.data(), 1, buf.size(), f) != buf.size()) io_error = true;
    buf.clear();
  }
  void maybe_flush() {
    if (buf.size() >= (1u << 20)) flush();
  }
  ~Backend() {
    if (f) std::fclose(f);
    if (fst) fstWriterClose(fst);
  }
};

// ------------------------------------------------------------------------------ construction

static WaveWriter::Format format_from_path(const std::string& path) {
  const std::string l = lower(path);
  if (ends_with(l, ".fst")) return WaveWriter::Format::fst;
  if (ends_with(l, ".vcd")) return WaveWriter::Format::vcd;
  throw std::invalid_argument("wave dump '" + path + "': unknown format (expected .fst or .vcd)");
}

WaveWriter::WaveWriter(const std::string& path, double cycle_ns)
    : WaveWriter(path, format_from_path(path), cycle_ns) {}

WaveWriter::WaveWriter(const std::string& path, Format format, double cycle_ns)
    : path_(path), format_(format) {
  if (!(cycle_ns > 0) || !std::isfinite(cycle_ns))
    throw std::invalid_argument("wave dump '" + path + "': cycle_ns must be positive");
  // The coarsest unit from 1 ns down to 1 fs in which a cycle is a whole number of units.
  bool found = false;
  double scale = 1;
  for (int k = 0; k <= 6; ++k, scale *= 10) {
    const double t = cycle_ns * scale;
    const double r = std::round(t);
    if (r >= 1 && std::fabs(t - r) <= 1e-9 * t) {
      timescale_exp_ = -9 - k;
      ticks_per_cycle_ = uint64_t(r);
      found = true;
      break;
    }
  }
  if (!found) {
    const double r = std::round(cycle_ns * 1e6);
    if (r < 1) throw std::invalid_argument("wave dump '" + path + "': cycle_ns below 1 fs");
    if (r > 1e18) throw std::invalid_argument("wave dump '" + path + "': cycle_ns too large");
    timescale_exp_ = -15;
    ticks_per_cycle_ = uint64_t(r);
  }
  if (path.empty()) throw std::invalid_argument("wave dump: empty file name");

  tmp_path_ = temp_name(path_);
  register_temporary(tmp_path_);  // removed if the run is interrupted before close()
  be_ = std::make_unique<Backend>();
  be_->fmt = format_;
  if (format_ == Format::vcd) {
    be_->f = std::fopen(tmp_path_.c_str(), "wb");
    if (!be_->f)
      throw std::runtime_error("wave dump '" + path_ + "': cannot write " + tmp_path_ + ": " +
                               std::strerror(errno));
  } else {
    // fstWriterCreate() also writes <name>.hier next to it (removed by fstWriterClose()).
    be_->fst = fstWriterCreate(tmp_path_.c_str(), 1);
    if (!be_->fst) {
      std::remove(tmp_path_.c_str());
      std::remove((tmp_path_ + ".hier").c_str());
      throw std::runtime_error("wave dump '" + path_ + "': cannot write " + tmp_path_);
    }
    fstWriterSetPackType(be_->fst, FST_WR_PT_LZ4);
    fstWriterSetTimescale(be_->fst, timescale_exp_);
    fstWriterSetVersion(be_->fst, "ppconv WaveWriter");
    fstWriterSetFileType(be_->fst, FST_FT_VERILOG);
  }
}

WaveWriter::~WaveWriter() {
  try {
    close();
  } catch (...) {
  }
}

// ------------------------------------------------------------------------------ configuration

void WaveWriter::set_scopes(std::vector<std::string> prefixes) {
  if (scopes_locked_)
    throw std::logic_error("wave dump '" + path_ + "': set_scopes() after a declaration");
  for (auto& p : prefixes)
    while (!p.empty() && p.back() == '.') p.pop_back();
  scopes_ = std::move(prefixes);
  scope_used_.assign(scopes_.size(), false);
}

std::vector<std::string> WaveWriter::unmatched_scopes() const {
  std::vector<std::string> out;
  for (size_t i = 0; i < scopes_.size(); ++i)
    if (!scope_used_[i]) out.push_back(scopes_[i]);
  return out;
}

void WaveWriter::set_window(uint64_t first, uint64_t last) {
  if (sampled_) throw std::logic_error("wave dump '" + path_ + "': set_window() after sample()");
  if (first > last)
    throw std::invalid_argument("wave dump '" + path_ + "': window first " +
                                std::to_string(first) + " > last " + std::to_string(last));
  first_ = first;
  last_ = last;
}

int WaveWriter::declare(const std::string& name, Kind kind, int bits) {
  if (sampled_ || closed_)
    throw std::logic_error("wave dump '" + path_ + "': declaration of '" + name +
                           "' after sample() or close()");
  if (bits < 1 || bits > 64)
    throw std::invalid_argument("wave signal '" + name + "': bits " + std::to_string(bits) +
                                " outside 1..64");
  split_name(name);  // validates
  scopes_locked_ = true;
  if (!scopes_.empty()) {
    bool keep = false;
    for (size_t i = 0; i < scopes_.size(); ++i)
      if (prefix_matches(scopes_[i], name)) keep = true, scope_used_[i] = true;
    if (!keep) return -1;
  }
  if (index_.count(name))
    throw std::invalid_argument("wave signal '" + name + "': declared twice");
  Sig s;
  s.kind = kind;
  s.mask = bits == 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1;
  sigs_.push_back(s);
  decls_.push_back({name, kind, bits});
  index_.emplace(name, int(sigs_.size() - 1));
  return int(sigs_.size() - 1);
}

int WaveWriter::add_int(const std::string& name, int bits, bool is_signed) {
  if (bits == 1) return declare(name, Kind::bit, 1);
  return declare(name, is_signed ? Kind::sint : Kind::uint, bits);
}
int WaveWriter::add_bool(const std::string& name) { return declare(name, Kind::bit, 1); }
int WaveWriter::add_real(const std::string& name) { return declare(name, Kind::real, 64); }

uint64_t WaveWriter::real_bits(double d) {
  uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}

void WaveWriter::bad_handle(int handle) {
  throw std::out_of_range("wave signal handle " + std::to_string(handle) + " not declared");
}
void WaveWriter::not_real(int handle) {
  throw std::invalid_argument("wave signal handle " + std::to_string(handle) +
                              ": set_real() on an integer signal");
}

std::string WaveWriter::gtkwave_name(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) return "";
  const Decl& d = decls_[size_t(it->second)];
  return d.kind == Kind::uint ? name + "[" + std::to_string(d.bits - 1) + ":0]" : name;
}

// ------------------------------------------------------------------------------------ dumping

void WaveWriter::begin_dump() {
  header_done_ = true;
  // Tree of scopes.
  ScopeNode root;
  for (size_t h = 0; h < decls_.size(); ++h) {
    const auto parts = split_name(decls_[h].name);
    ScopeNode* n = &root;
    for (size_t i = 0; i + 1 < parts.size(); ++i) n = n->child(parts[i]);
    n->vars.push_back(int(h));
  }
  auto leaf = [&](int h) {
    const std::string& s = decls_[size_t(h)].name;
    const auto dot = s.rfind('.');
    return dot == std::string::npos ? s : s.substr(dot + 1);
  };

  Backend& b = *be_;
  if (format_ == Format::vcd) {
    b.ids.resize(decls_.size());
    for (size_t h = 0; h < decls_.size(); ++h) b.ids[h] = vcd_id(h);
    b.buf += "$version ppconv WaveWriter $end\n";
    b.buf += "$timescale " + vcd_timescale(timescale_exp_) + " $end\n";
    std::function<void(const ScopeNode&)> emit = [&](const ScopeNode& n) {
      for (int h : n.vars) {
        const Decl& d = decls_[size_t(h)];
        const std::string range = " [" + std::to_string(d.bits - 1) + ":0]";
        switch (d.kind) {
          case Kind::bit:
            b.buf += "$var wire 1 " + b.ids[size_t(h)] + " " + leaf(h) + " $end\n";
            break;
          case Kind::uint:
            b.buf += "$var wire " + std::to_string(d.bits) + " " + b.ids[size_t(h)] + " " +
                     leaf(h) + range + " $end\n";
            break;
          case Kind::sint:
            b.buf += "$var integer " + std::to_string(d.bits) + " " + b.ids[size_t(h)] + " " +
                     leaf(h) + range + " $end\n";
            break;
          case Kind::real:
            // A trailing "[...]" in the name would be taken as a bit range: an explicit range
            // keeps it in the name (GTKWave ignores ranges of reals).
            b.buf += "$var real 64 " + b.ids[size_t(h)] + " " + leaf(h) +
                     (leaf(h).back() == ']' ? " [63:0]" : "") + " $end\n";
            break;
        }
      }
      for (const auto& k : n.kids) {
        b.buf += "$scope module " + k->name + " $end\n";
        emit(*k);
        b.buf += "$upscope $end\n";
      }
    };
    emit(root);
    b.buf += "$enddefinitions $end\n";
    b.maybe_flush();
  } else {
    b.fh.resize(decls_.size());
    std::function<void(const ScopeNode&)> emit = [&](const ScopeNode& n) {
      for (int h : n.vars) {
        const Decl& d = decls_[size_t(h)];
        fstVarType vt = FST_VT_VCD_WIRE;
        if (d.kind == Kind::sint) vt = FST_VT_VCD_INTEGER;
        if (d.kind == Kind::real) vt = FST_VT_VCD_REAL;
        b.fh[size_t(h)] = fstWriterCreateVar(b.fst, vt, FST_VD_IMPLICIT, uint32_t(d.bits),
                                             leaf(h).c_str(), 0);
      }
      for (const auto& k : n.kids) {
        fstWriterSetScope(b.fst, FST_ST_VCD_MODULE, k->name.c_str(), nullptr);
        emit(*k);
        fstWriterSetUpscope(b.fst);
      }
    };
    emit(root);
    // An FST without variables cannot be opened (by GTKWave or fstReaderOpen): say so instead.
    if (decls_.empty())
      b.placeholder = fstWriterCreateVar(b.fst, FST_VT_VCD_WIRE, FST_VD_IMPLICIT, 1,
                                         "ppconv_no_signals", 0);
  }
}

void WaveWriter::emit_time(uint64_t cycle) {
  const uint64_t t = time_of(cycle);
  Backend& b = *be_;
  if (format_ == Format::vcd) {
    b.buf += '#';
    b.buf += std::to_string(t);
    b.buf += '\n';
  } else {
    fstWriterEmitTimeChange(b.fst, t);
  }
  last_time_ = t;
  time_emitted_ = true;
}

void WaveWriter::emit_value(int handle) {
  const Sig& s = sigs_[size_t(handle)];
  Backend& b = *be_;
  if (format_ == Format::vcd) {
    const std::string& id = b.ids[size_t(handle)];
    switch (s.kind) {
      case Kind::bit:
        b.buf += char('0' + (s.cur & 1));
        break;
      case Kind::uint:
      case Kind::sint:
        b.buf += 'b';
        append_bin(b.buf, s.cur);
        b.buf += ' ';
        break;
      case Kind::real: {
        char tmp[40];
        std::snprintf(tmp, sizeof tmp, "r%.17g ", bits_real(s.cur));
        b.buf += tmp;
        break;
      }
    }
    b.buf += id;
    b.buf += '\n';
  } else {
    const fstHandle h = b.fh[size_t(handle)];
    const Decl& d = decls_[size_t(handle)];
    if (s.kind == Kind::real) {
      const double v = bits_real(s.cur);
      fstWriterEmitValueChange(b.fst, h, &v);
    } else if (d.bits <= 32) {
      fstWriterEmitValueChange32(b.fst, h, uint32_t(d.bits), uint32_t(s.cur));
    } else {
      fstWriterEmitValueChange64(b.fst, h, uint32_t(d.bits), s.cur);
    }
  }
}

void WaveWriter::write_initial(uint64_t cycle) {
  emit_time(cycle);
  if (format_ == Format::vcd) be_->buf += "$dumpvars\n";
  for (size_t h = 0; h < sigs_.size(); ++h) {
    Sig& s = sigs_[h];
    emit_value(int(h));
    s.last = s.cur;
    s.dirty = false;
  }
  if (format_ == Format::vcd) be_->buf += "$end\n";
  if (be_->placeholder) fstWriterEmitValueChange32(be_->fst, be_->placeholder, 1, 0);
  dirty_.clear();
  initial_done_ = true;
}

void WaveWriter::sample(uint64_t cycle) {
  if (closed_) throw std::logic_error("wave dump '" + path_ + "': sample() after close()");
  if (sampled_ && cycle <= last_cycle_)
    throw std::logic_error("wave dump '" + path_ + "': sample(" + std::to_string(cycle) +
                           ") after sample(" + std::to_string(last_cycle_) + ")");
  sampled_ = true;
  last_cycle_ = cycle;
  if (cycle < first_ || cycle > last_) return;

  if (!header_done_) begin_dump();
  last_in_window_ = cycle;
  if (!initial_done_) {
    write_initial(cycle);
  } else {
    bool any = false;
    for (int h : dirty_) {
      Sig& s = sigs_[size_t(h)];
      s.dirty = false;
      if (s.cur == s.last) continue;
      if (!any) {
        emit_time(cycle);
        any = true;
      }
      emit_value(h);
      s.last = s.cur;
    }
    dirty_.clear();
    if (!any && cycle == last_) emit_time(cycle);  // the dump spans the whole window
  }
  if (format_ == Format::vcd) be_->maybe_flush();
}

void WaveWriter::close() {
  if (closed_) return;
  closed_ = true;
  std::string err;
  try {
    if (!header_done_) begin_dump();
    if (initial_done_ && time_of(last_in_window_) > last_time_) emit_time(last_in_window_);
  } catch (const std::exception& e) {
    err = e.what();
  }
  Backend& b = *be_;
  if (format_ == Format::vcd) {
    b.flush();
    if (std::fflush(b.f) != 0) b.io_error = true;
    if (std::fclose(b.f) != 0) b.io_error = true;
    b.f = nullptr;
    if (b.io_error && err.empty()) err = "write error on " + tmp_path_;
  } else {
    if (fstWriterGetFseekFailed(b.fst) && err.empty()) err = "write error on " + tmp_path_;
    fstWriterClose(b.fst);
    b.fst = nullptr;
  }
  if (err.empty() && std::rename(tmp_path_.c_str(), path_.c_str()) != 0)
    err = "cannot rename " + tmp_path_ + ": " + std::strerror(errno);
  unregister_temporary(tmp_path_);
  if (!err.empty()) {
    std::remove(tmp_path_.c_str());
    throw std::runtime_error("wave dump '" + path_ + "': " + err);
  }
}

void WaveWriter::discard() {
  if (closed_) return;
  closed_ = true;
  Backend& b = *be_;
  if (format_ == Format::vcd) {
    if (b.f) std::fclose(b.f);
    b.f = nullptr;
  } else if (b.fst) {
    fstWriterClose(b.fst);
    b.fst = nullptr;
  }
  std::remove(tmp_path_.c_str());
  std::remove((tmp_path_ + ".hier").c_str());
  unregister_temporary(tmp_path_);
}

// --------------------------------------------------------------------------------- .gtkw files

namespace {

struct GtkSig {
  WaveWriter::Kind kind;
  std::string gtk;  // GTKWave's name
  int bits = 0;     // the dumped width (0: unknown)
};
using DeclMap = std::unordered_map<std::string, GtkSig>;

bool is_range(const std::string& s) {  // "[a:b]" or "[a]"
  if (s.size() < 3 || s.front() != '[' || s.back() != ']') return false;
  for (size_t i = 1; i + 1 < s.size(); ++i)
    if (!(std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == ':' || s[i] == '-')) return false;
  return true;
}

// GTKWave's naming of FST variables (its fst.c): integers and reals keep their name, other
// vectors get "[len-1:0]" (or their own trailing "[a:b]").
bool read_fst_decls(const std::string& path, DeclMap& out) {
  void* ctx = fstReaderOpen(path.c_str());
  if (!ctx) return false;
  std::vector<std::string> scope;
  while (fstHier* h = fstReaderIterateHier(ctx)) {
    switch (h->htyp) {
      case FST_HT_SCOPE:
        scope.emplace_back(h->u.scope.name, h->u.scope.name_length);
        break;
      case FST_HT_UPSCOPE:
        if (!scope.empty()) scope.pop_back();
        break;
      case FST_HT_VAR: {
        std::string name;
        for (const auto& s : scope) name += s + ".";
        std::string leaf(h->u.var.name, h->u.var.name_length);
        leaf.erase(std::remove(leaf.begin(), leaf.end(), ' '), leaf.end());
        WaveWriter::Kind kind = WaveWriter::Kind::uint;
        switch (h->u.var.typ) {
          case FST_VT_VCD_INTEGER:
          case FST_VT_VCD_PARAMETER:
          case FST_VT_SV_INT:
          case FST_VT_SV_SHORTINT:
          case FST_VT_SV_LONGINT:
            kind = WaveWriter::Kind::sint;
            break;
          case FST_VT_VCD_REAL:
          case FST_VT_VCD_REAL_PARAMETER:
          case FST_VT_VCD_REALTIME:
          case FST_VT_SV_SHORTREAL:
            kind = WaveWriter::Kind::real;
            break;
          default:
            kind = h->u.var.length > 1 ? WaveWriter::Kind::uint : WaveWriter::Kind::bit;
        }
        std::string gtk = name + leaf;
        if (kind == WaveWriter::Kind::uint) {
          const auto lb = leaf.rfind('[');
          if (lb != std::string::npos && is_range(leaf.substr(lb)) &&
              leaf.find(':', lb) != std::string::npos)
            leaf.erase(lb);  // "x[7:0]": declared as x
          else
            gtk += "[" + std::to_string(h->u.var.length - 1) + ":0]";
        }
        out[name + leaf] = {kind, gtk, int(h->u.var.length)};
        break;
      }
      default:
        break;
    }
  }
  fstReaderClose(ctx);
  return true;
}

// GTKWave's naming of VCD variables (its vcd_recoder.c): integers, parameters and reals keep
// their name, other vectors get their range.
bool read_vcd_decls(const std::string& path, DeclMap& out) {
  std::ifstream in(path);
  if (!in) return false;
  std::vector<std::string> scope;
  std::string tok;
  auto next = [&]() -> bool { return bool(in >> tok); };
  while (next()) {
    if (tok == "$enddefinitions") return true;
    if (tok == "$scope") {
      std::string type, name;
      if (!(in >> type >> name)) return false;
      scope.push_back(name);
      while (next() && tok != "$end") {
      }
    } else if (tok == "$upscope") {
      if (!scope.empty()) scope.pop_back();
      while (next() && tok != "$end") {
      }
    } else if (tok == "$var") {
      std::vector<std::string> f;
      while (next() && tok != "$end") f.push_back(tok);
      if (f.size() < 4) return false;  // type size id ref [range]
      const std::string& type = f[0];
      const int size = std::atoi(f[1].c_str());
      std::string ref = f[3];
      std::string range = f.size() > 4 && is_range(f[4]) ? f[4] : "";
      if (range.empty()) {  // "x[3]" written without a space: the subscript is the range
        const auto lb = ref.rfind('[');
        if (lb != std::string::npos && lb > 0 && is_range(ref.substr(lb))) {
          range = ref.substr(lb);
          ref.erase(lb);
        }
      }
      std::string name;
      for (const auto& s : scope) name += s + ".";
      name += ref;
      WaveWriter::Kind kind;
      std::string gtk = name;
      if (type == "real" || type == "realtime") {
        kind = WaveWriter::Kind::real;
      } else if (type == "integer" || type == "parameter") {
        kind = size > 1 ? WaveWriter::Kind::sint : WaveWriter::Kind::bit;
        if (size <= 1) gtk += range;
      } else if (size > 1) {
        kind = WaveWriter::Kind::uint;
        gtk += range.empty() ? "[" + std::to_string(size - 1) + ":0]" : range;
      } else {
        kind = WaveWriter::Kind::bit;
        gtk += range;
      }
      out[name] = {kind, gtk, size};
    } else if (tok[0] == '$' && tok != "$end") {
      while (next() && tok != "$end") {
      }
    }
  }
  return true;
}

const char* gtk_flags(WaveWriter::Kind k) {
  switch (k) {
    case WaveWriter::Kind::bit:
      return "@28";  // binary, right-justified
    case WaveWriter::Kind::uint:
      return "@22";  // hex
    case WaveWriter::Kind::sint:
      return "@420";  // signed decimal
    case WaveWriter::Kind::real:
      break;
  }
  return "@20";  // the trace's own default format
}

std::string one_line(const std::string& s) {
  std::string r = s;
  for (char& c : r)
    if (c == '\n' || c == '\r') c = ' ';
  return r;
}

// A vector's low `bits` bits as one trace: "#{name[bits-1:0]} (i)gtk ..." where (i) counts
// GTKWave's bit index from the vector's most significant bit ([W-1:0]: bit b is (W-1-b)).
std::string extracted(const std::string& name, const GtkSig& sig, int bits) {
  std::string line = "#{" + name + "[" + std::to_string(bits - 1) + ":0]}";
  for (int b = bits - 1; b >= 0; --b) line += " (" + std::to_string(sig.bits - 1 - b) + ")" + sig.gtk;
  return line;
}

void write_gtkw_impl(const std::string& gtkw_path, const std::string& dump_file,
                     const DeclMap* decls, const std::vector<WaveGroup>& groups, const WaveShows& show) {
  const fs::path g = fs::weakly_canonical(fs::absolute(gtkw_path));
  const fs::path d = fs::weakly_canonical(fs::absolute(dump_file));
  fs::path rel = d.lexically_relative(g.parent_path());
  if (rel.empty()) rel = d;

  std::string out;
  out += "[*]\n";
  out += "[*] GTKWave save file written by ppconv (testbench/support/wave_writer.cpp)\n";
  out += "[*]\n";
  out += "[dumpfile] \"" + rel.generic_string() + "\"\n";
  out += "[savefile] \"" + g.generic_string() + "\"\n";
  // a window that shows the names and the values whole: 1600x900, the hierarchy pane 260 wide,
  // the signal pane 460 (GTKWave's default, about 875x570, cuts the long names off)
  out += "[size] 1600 900\n[pos] -1 -1\n[sst_width] 260\n[signals_width] 460\n[sst_expanded] 1\n";
  for (const auto& grp : groups) {
    const std::string name = one_line(grp.name);
    out += "@800200\n-" + name + "\n";
    for (const auto& s : grp.signals) {
      const GtkSig* info = nullptr;
      if (decls) {
        auto it = decls->find(s);
        if (it != decls->end()) info = &it->second;
      }
      const auto sh = show.find(s);
      if (info && sh != show.end() && sh->second.bits > 0 && info->kind != WaveWriter::Kind::real) {
        // the register's width and signedness where the dump is wider
        const WaveShow& w = sh->second;
        out += w.is_signed ? "@420\n" : w.bits == 1 ? "@28\n" : "@22\n";
        out += (info->kind == WaveWriter::Kind::uint && info->bits > w.bits) ? extracted(s, *info, w.bits) : info->gtk;
        out += "\n";
        continue;
      }
      out += info ? gtk_flags(info->kind) : "@20";
      out += "\n";
      out += info ? info->gtk : one_line(s);
      out += "\n";
    }
    out += "@1000200\n-" + name + "\n";
  }

  const std::string tmp = temp_name(gtkw_path);
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f)
    throw std::runtime_error("GTKWave save file '" + gtkw_path + "': cannot write " + tmp + ": " +
                             std::strerror(errno));
  const bool ok = std::fwrite(out.data(), 1, out.size(), f) == out.size();
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error("GTKWave save file '" + gtkw_path + "': write error");
  }
  if (std::rename(tmp.c_str(), gtkw_path.c_str()) != 0) {
    const std::string e = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error("GTKWave save file '" + gtkw_path + "': cannot rename: " + e);
  }
}

}  // namespace

void write_gtkw(const std::string& gtkw_path, const std::string& dump_file,
                const std::vector<WaveGroup>& groups, const WaveShows& show) {
  DeclMap decls;
  bool have = false;
  std::error_code ec;
  if (fs::is_regular_file(dump_file, ec)) {
    const std::string l = lower(dump_file);
    if (ends_with(l, ".fst")) have = read_fst_decls(dump_file, decls);
    else if (ends_with(l, ".vcd")) have = read_vcd_decls(dump_file, decls);
  }
  write_gtkw_impl(gtkw_path, dump_file, have ? &decls : nullptr, groups, show);
}

void write_gtkw(const std::string& gtkw_path, const WaveWriter& dump,
                const std::vector<WaveGroup>& groups) {
  DeclMap decls;
  for (const auto& d : dump.declarations())
    decls[d.name] = {d.kind, dump.gtkwave_name(d.name), d.bits};
  write_gtkw_impl(gtkw_path, dump.path(), &decls, groups, {});
}

}  // namespace ppconv
