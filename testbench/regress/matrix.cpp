#include "regress/matrix.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "frontend/estimate.h"
#include "frontend/render.h"
#include "golden/error.h"
#include "levels/levels.h"
#include "modules/register_map.h"
#include "modules/rtl/rtl_configs.h"

namespace ppconv::regress {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// ---- TOML values as --set text and as labels -------------------------------------------------

bool bare_ok(const std::string& s) {
  if (s.empty() || !std::isalpha((unsigned char)s[0])) return false;
  for (char c : s)
    if (!std::isalnum((unsigned char)c) && c != '_' && c != '-' && c != '+') return false;
  return s != "true" && s != "false" && s != "inf" && s != "nan";
}

// The value as TOML text (what --set takes; strings bare when they can be).
std::string toml_text(const toml::node& n) {
  if (const auto* s = n.as_string()) {
    if (bare_ok(s->get())) return s->get();
  }
  std::ostringstream os;
  if (const auto* a = n.as_array()) os << *a;
  else if (const auto* t = n.as_table()) os << *t;
  else if (const auto* s = n.as_string()) os << *s;
  else if (const auto* i = n.as_integer()) os << i->get();
  else if (const auto* f = n.as_floating_point()) os << *f;
  else if (const auto* b = n.as_boolean()) os << (b->get() ? "true" : "false");
  else os << n.type();
  std::string text = os.str();
  text.erase(std::remove(text.begin(), text.end(), '\n'), text.end());
  return text;
}

// A label: strings as they are, other values as TOML text.
std::string label(const toml::node& n) {
  if (const auto* s = n.as_string()) return s->get();
  return toml_text(n);
}

std::string where(const toml::node& n) {
  const auto& b = n.source().begin;
  return b.line ? " (line " + std::to_string(b.line) + ")" : "";
}

// Flattens a table's entries: nested tables become dotted keys (hardware.pipelines), except the
// keys in `keep` (taken as they are).
void flatten(const toml::table& t, const std::string& prefix, std::vector<std::pair<std::string, const toml::node*>>& out,
             const std::set<std::string>& keep = {}) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (v.is_table() && !keep.count(key)) flatten(*v.as_table(), key, out, keep);
    else out.emplace_back(key, &v);
  }
}

std::string sanitize(const std::string& s) {
  std::string o;
  for (char c : s)
    o += (std::isalnum((unsigned char)c) || c == '.' || c == '_' || c == '-' || c == '+' || c == '=' || c == ',') ? c : '_';
  return o;
}

std::string scene_label(const std::string& scene) {
  if (scene.rfind("builtin:", 0) == 0) return scene.substr(8);
  return fs::path(scene).stem().string();
}

// ---- axes -----------------------------------------------------------------------------------

struct AxisValue {
  std::string label;
  std::vector<std::string> sets;  // override axes
  std::string value;              // scene, level, fault
};

struct Axis {
  std::string name;  // scene, level, fault, section.key, or section (a bundle of keys)
  std::vector<AxisValue> values;
};

bool is_special(const std::string& k) { return k == "scene" || k == "level" || k == "fault"; }

std::string resolve_scene(const std::string& s, const fs::path& dir) {
  if (s.rfind("builtin:", 0) == 0) return s;
  fs::path p(s);
  if (p.is_relative()) p = dir / p;
  return p.lexically_normal().string();
}

// A rule's value (exclude, when): a scalar, or an array meaning any of its elements.
std::vector<std::string> rule_labels(const std::string& key, const toml::node& v, const fs::path& dir) {
  std::vector<std::string> out;
  auto one = [&](const toml::node& n) {
    std::string l = label(n);
    if (key == "scene") l = resolve_scene(l, dir);
    out.push_back(l);
  };
  if (const auto* a = v.as_array())
    for (const auto& e : *a) one(e);
  else
    one(v);
  return out;
}

struct Rule {
  std::vector<std::pair<std::string, std::vector<std::string>>> keys;
  bool matches(const std::map<std::string, std::string>& axes) const {
    for (const auto& [k, vals] : keys) {
      auto it = axes.find(k);
      if (it == axes.end() || std::find(vals.begin(), vals.end(), it->second) == vals.end()) return false;
    }
    return true;
  }
};

// ---- expectations ---------------------------------------------------------------------------

fs::path g_matrix_dir;  // the matrix's folder, for table_file (set by load_matrix)

void read_expect(const std::string& file, const std::string& field, const toml::table& t, Expect& e,
                 const std::set<std::string>& skip = {}) {
  for (auto&& [k, node] : t) {
    const std::string key(k.str());
    if (skip.count(key)) continue;
    const std::string f = field + "." + key;
    const toml::node& v = node;  // (a lambda may not capture a structured binding in C++17)
    auto need_bool = [&]() {
      if (!v.is_boolean()) throw InputError(file, f, "expects true or false" + where(v));
      return v.as_boolean()->get();
    };
    auto need_num = [&](double lo, double hi) {
      const auto d = v.value<double>();
      if (!d || !std::isfinite(*d) || *d < lo || *d > hi)
        throw InputError(file, f, "expects a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + where(v));
      return *d;
    };
    if (key == "bit_exact") e.bit_exact = need_bool();
    else if (key == "fault_caught") e.fault_caught = need_bool();
    else if (key == "psnr_min_db") e.psnr_min_db = need_num(0, 400);
    else if (key == "time_limit_s") e.time_limit_s = need_num(0.1, 7 * 24 * 3600);
    else if (key == "exit_status") {
      // one status or a list of the allowed ones
      e.exit_status.clear();
      auto one = [&](const toml::node& n) {
        const auto i = n.value<int64_t>();
        if (!n.is_integer() || !i || *i < 0 || *i > 255) throw InputError(file, f, "expects an exit status 0-255 or a list of them" + where(n));
        e.exit_status.push_back(int(*i));
      };
      if (const auto* a = v.as_array()) {
        for (const auto& el : *a) one(el);
        if (e.exit_status.empty()) throw InputError(file, f, "expects an exit status 0-255 or a list of them" + where(v));
      } else {
        one(v);
      }
    }
    else if (key == "cycles") {
      if (const auto* s = v.as_string()) {
        if (s->get() != "estimate") throw InputError(file, f, "expects a cycle count or \"estimate\"" + where(v));
        e.cycles_estimate = true;
        e.cycles.reset();
      } else if (const auto* i = v.as_integer()) {
        if (i->get() < 0) throw InputError(file, f, "expects a non-negative cycle count" + where(v));
        e.cycles = long(i->get());
        e.cycles_estimate = false;
      } else {
        throw InputError(file, f, "expects a cycle count or \"estimate\"" + where(v));
      }
    } else if (key == "cycles_equal_level") {
      const auto s = v.value<std::string>();
      const auto& L = available_levels();
      if (!s || (*s != "tlm" && *s != "cycle" && *s != "rtl") || std::find(L.begin(), L.end(), *s) == L.end())
        throw InputError(file, f, "expects the level whose cycles must be equal: tlm, cycle or rtl" + where(v));
      e.cycles_equal_level = *s;
    } else if (key == "table_file") {
      // a JSON list (e.g. vectors/table1/expected.json), relative to the matrix: every entry must be in the table
      const auto p = v.value<std::string>();
      if (!p) throw InputError(file, f, "expects a path to a JSON list of entries" + where(v));
      fs::path tp(*p);
      if (tp.is_relative()) tp = g_matrix_dir / tp;
      std::ifstream in(tp);
      json arr;
      try {
        if (in) arr = json::parse(in);
      } catch (const std::exception&) {
        arr = nullptr;
      }
      if (!arr.is_array() || arr.empty())
        throw InputError(file, f, "'" + tp.string() + "' is not a readable JSON list of entries" + where(v));
      e.table = arr;
    } else if (key == "table") {
      const auto* a = v.as_array();
      if (!a) throw InputError(file, f, "expects an array of tables (the entries the table must hold)" + where(v));
      json arr = json::array();
      for (const auto& el : *a) {
        const auto* et = el.as_table();
        if (!et) throw InputError(file, f, "expects an array of tables (the entries the table must hold)" + where(el));
        json o = json::object();
        for (auto&& [ek, ev] : *et) {
          if (const auto* i = ev.as_integer()) o[std::string(ek.str())] = i->get();
          else if (const auto* d = ev.as_floating_point()) o[std::string(ek.str())] = d->get();
          else if (const auto* s = ev.as_string()) o[std::string(ek.str())] = s->get();
          else if (const auto* b = ev.as_boolean()) o[std::string(ek.str())] = b->get();
          else throw InputError(file, f + "." + std::string(ek.str()), "expects a number, string or boolean" + where(ev));
        }
        arr.push_back(o);
      }
      e.table = arr;
    } else {
      throw InputError(file, f,
                       "unknown expectation (expected bit_exact, psnr_min_db, cycles, cycles_equal_level, "
                       "fault_caught, exit_status, table, table_file, time_limit_s)" + where(v));
    }
  }
}

void merge(Expect& into, const Expect& e) {
  if (e.bit_exact) into.bit_exact = e.bit_exact;
  if (e.fault_caught) into.fault_caught = e.fault_caught;
  if (e.psnr_min_db) into.psnr_min_db = e.psnr_min_db;
  if (e.time_limit_s) into.time_limit_s = e.time_limit_s;
  if (!e.exit_status.empty()) into.exit_status = e.exit_status;
  if (e.cycles || e.cycles_estimate) {
    into.cycles = e.cycles;
    into.cycles_estimate = e.cycles_estimate;
  }
  if (e.cycles_equal_level) into.cycles_equal_level = e.cycles_equal_level;
  if (!e.table.is_null()) into.table = e.table;
}

template <class T>
json opt(const std::optional<T>& o) { return o ? json(*o) : json(nullptr); }

}  // namespace

json Expect::to_json() const {
  json j = json::object();
  if (bit_exact) j["bit_exact"] = *bit_exact;
  if (psnr_min_db) j["psnr_min_db"] = *psnr_min_db;
  if (cycles) j["cycles"] = *cycles;
  if (cycles_estimate) j["cycles"] = "estimate";
  if (cycles_equal_level) j["cycles_equal_level"] = *cycles_equal_level;
  if (fault_caught) j["fault_caught"] = *fault_caught;
  if (!exit_status.empty()) j["exit_status"] = exit_status;
  if (!table.is_null()) j["table"] = table;
  if (time_limit_s) j["time_limit_s"] = *time_limit_s;
  return j;
}

std::string Expect::exit_text() const {
  if (exit_status.empty()) return "0";
  std::string s;
  for (size_t i = 0; i < exit_status.size(); ++i)
    s += (i == 0 ? "" : i + 1 == exit_status.size() ? " or " : ", ") + std::to_string(exit_status[i]);
  return s;
}

std::vector<std::string> Run::args() const {
  std::vector<std::string> a;
  if (kind == "table") {
    a = {"table", std::to_string(table), "--json"};
    a.insert(a.end(), table_args.begin(), table_args.end());
    return a;
  }
  a = {"render", scene, "--level", level, "--quiet"};
  for (const auto& s : sets) {
    a.push_back("--set");
    a.push_back(s);
  }
  if (!fault.empty()) {
    a.push_back("--fault");
    a.push_back(fault);
  }
  return a;
}

double Run::time_limit_s() const {
  if (expect.time_limit_s) return *expect.time_limit_s;
  return std::max(60.0, 20.0 * est_time_s);
}

json Run::to_json() const {
  json j = {{"id", id}, {"kind", kind}, {"axes", axes}, {"expect", expect.to_json()},
            {"estimate", {{"time_s", est_time_s}, {"memory_bytes", est_memory_bytes}, {"cycles", opt(est_cycles)}}},
            {"time_limit_s", time_limit_s()}, {"args", args()}};
  if (kind == "render") {
    j["scene"] = scene;
    j["level"] = level;
    j["sets"] = sets;
    j["fault"] = fault;
  } else {
    j["table"] = table;
    j["table_args"] = table_args;
  }
  if (!skip.empty()) j["skip"] = skip;
  return j;
}

Run Run::from_json(const json& j) {
  Run r;
  r.id = j.at("id").get<std::string>();
  r.kind = j.at("kind").get<std::string>();
  r.axes = j.at("axes").get<std::map<std::string, std::string>>();
  if (r.kind == "render") {
    r.scene = j.at("scene").get<std::string>();
    r.level = j.at("level").get<std::string>();
    r.sets = j.at("sets").get<std::vector<std::string>>();
    r.fault = j.at("fault").get<std::string>();
  } else {
    r.table = j.at("table").get<int>();
    r.table_args = j.at("table_args").get<std::vector<std::string>>();
  }
  const json& e = j.at("expect");
  if (e.contains("bit_exact")) r.expect.bit_exact = e["bit_exact"].get<bool>();
  if (e.contains("psnr_min_db")) r.expect.psnr_min_db = e["psnr_min_db"].get<double>();
  if (e.contains("cycles")) {
    if (e["cycles"].is_string()) r.expect.cycles_estimate = true;
    else r.expect.cycles = e["cycles"].get<long>();
  }
  if (e.contains("cycles_equal_level")) r.expect.cycles_equal_level = e["cycles_equal_level"].get<std::string>();
  if (e.contains("fault_caught")) r.expect.fault_caught = e["fault_caught"].get<bool>();
  if (e.contains("exit_status")) r.expect.exit_status = e["exit_status"].get<std::vector<int>>();
  if (e.contains("table")) r.expect.table = e["table"];
  if (e.contains("time_limit_s")) r.expect.time_limit_s = e["time_limit_s"].get<double>();
  const json& est = j.at("estimate");
  r.est_time_s = est.at("time_s").get<double>();
  r.est_memory_bytes = est.at("memory_bytes").get<uint64_t>();
  if (!est.at("cycles").is_null()) r.est_cycles = est["cycles"].get<long>();
  if (j.contains("skip")) r.skip = j["skip"].get<std::string>();
  return r;
}

namespace {

struct ExpectRule {
  Rule when;
  Expect e;
};

std::vector<ExpectRule> read_expects(const std::string& path, const toml::table& t, const std::string& prefix,
                                     const fs::path& dir) {
  std::vector<ExpectRule> expects;
  if (const auto* arr = t.get_as<toml::array>("expect")) {
    int i = 0;
    for (const auto& el : *arr) {
      const auto& et = *el.as_table();
      const std::string field = prefix + "expect[" + std::to_string(i) + "]";
      ExpectRule er;
      if (const auto* w = et.get("when")) {
        if (!w->is_table()) throw InputError(path, field + ".when", "expects a table of axis values" + where(*w));
        std::vector<std::pair<std::string, const toml::node*>> entries;
        flatten(*w->as_table(), "", entries);
        for (const auto& [k, v] : entries) er.when.keys.emplace_back(k, rule_labels(k, *v, dir));
      }
      read_expect(path, field, et, er.e, {"when"});
      expects.push_back(er);
      ++i;
    }
  }
  return expects;
}

bool is_section(const std::string& k) {
  return k == "volume" || k == "transfer" || k == "view" || k == "kernel" || k == "hardware" || k == "format" ||
         k == "render";
}

// One product: its [axes], [[exclude]] and [[expect]] (prefix: "" at the top, "matrix[i]." inside
// a [[matrix]]); its runs' ids start with `product/` when it is named.
void expand_product(const std::string& path, const toml::table& t, const std::string& prefix, const std::string& product,
                    const fs::path& dir, const std::vector<ExpectRule>& outer_expects, std::optional<double> limit,
                    std::vector<Run>& runs, std::vector<std::string>& run_field) {
  const toml::table* axes_t = t.get_as<toml::table>("axes");
  if (!axes_t) return;
  // The axes: scene, level, then the overrides by key, fault last.
  std::vector<Axis> axes;
  {
    std::vector<std::pair<std::string, const toml::node*>> entries;
    flatten(*axes_t, "", entries);
    for (const auto& [key, node] : entries) {
      const std::string field = prefix + "axes." + key;
      const auto* arr = node->as_array();
      if (!arr || arr->empty())
        throw InputError(path, field, "expects a non-empty list of values (an axis is a list: " + key + " = [...])" + where(*node));
      Axis ax;
      ax.name = key;
      std::set<std::string> seen;
      for (const auto& el : *arr) {
        AxisValue av;
        if (is_special(key)) {
          if (!el.is_string()) throw InputError(path, field, "expects a list of strings" + where(el));
          av.value = el.as_string()->get();
          if (key == "scene") av.value = resolve_scene(av.value, dir);
          av.label = av.value;
          if (key == "fault" && av.value == "none") av.value.clear();
        } else if (key.find('.') == std::string::npos) {
          // a bundle: a list of tables of keys applied together; named by a section (view =
          // [{yaw = 95, pitch = 5}]) the keys are that section's, otherwise they are section.key
          const auto* et = el.as_table();
          if (!et)
            throw InputError(path, field, "an axis without a dot in its name expects tables of keys, e.g. " + key +
                                              " = [{name = \"a\", ...}, ...]; a scene key's axis is section.key" + where(el));
          std::string lab;
          std::vector<std::pair<std::string, const toml::node*>> sub_entries;
          flatten(*et, "", sub_entries);
          for (const auto& [sub, ev] : sub_entries) {
            if (sub == "name") {
              if (!ev->is_string()) throw InputError(path, field + ".name", "expects a string" + where(*ev));
              continue;
            }
            const std::string full = is_section(key) ? key + "." + sub : sub;
            if (full.find('.') == std::string::npos)
              throw InputError(path, field + "." + sub, "expects section.key (the axis '" + key + "' is no scene section)" + where(*ev));
            av.sets.push_back(full + "=" + toml_text(*ev));
            lab += (lab.empty() ? "" : ",") + sub + "=" + label(*ev);
          }
          if (const auto* nm = et->get_as<std::string>("name")) lab = nm->get();
          if (lab.empty()) throw InputError(path, field, "a value sets no key and has no name" + where(el));
          av.label = lab;
        } else {
          av.sets.push_back(key + "=" + toml_text(el));
          av.label = label(el);
        }
        if (!seen.insert(av.label).second) throw InputError(path, field, "the value '" + av.label + "' appears twice" + where(el));
        ax.values.push_back(av);
      }
      axes.push_back(ax);
    }
  }
  auto rank = [](const Axis& a) { return a.name == "scene" ? 0 : a.name == "level" ? 1 : a.name == "fault" ? 3 : 2; };
  std::stable_sort(axes.begin(), axes.end(), [&](const Axis& a, const Axis& b) { return rank(a) < rank(b); });
  bool has_scene = false, has_level = false;
  for (const auto& a : axes) {
    has_scene |= a.name == "scene";
    has_level |= a.name == "level";
  }
  if (!has_scene || !has_level)
    throw InputError(path, prefix + (has_scene ? "axes.level" : "axes.scene"), "the axes need a scene and a level list");

  auto read_rules = [&](const std::string& key) {
    std::vector<Rule> rules;
    if (const auto* arr = t.get_as<toml::array>(key)) {
      if (!arr->is_array_of_tables()) throw InputError(path, prefix + key, "expects an array of tables: [[" + key + "]]");
      int i = 0;
      for (const auto& el : *arr) {
        Rule r;
        std::vector<std::pair<std::string, const toml::node*>> entries;
        flatten(*el.as_table(), "", entries);
        for (const auto& [k, v] : entries) r.keys.emplace_back(k, rule_labels(k, *v, dir));
        if (r.keys.empty()) throw InputError(path, prefix + key + "[" + std::to_string(i) + "]", "an empty rule matches every run");
        rules.push_back(r);
        ++i;
      }
    }
    return rules;
  };
  const std::vector<Rule> excludes = read_rules("exclude");
  // exclude rules name axes
  for (size_t i = 0; i < excludes.size(); ++i)
    for (const auto& [k, v] : excludes[i].keys)
      if (std::none_of(axes.begin(), axes.end(), [&name = k](const Axis& a) { return a.name == name; }))
        throw InputError(path, prefix + "exclude[" + std::to_string(i) + "]." + k, "names no axis of [axes]");

  std::vector<ExpectRule> expects = outer_expects;
  for (auto& e : read_expects(path, t, prefix, dir)) expects.push_back(e);
  // The cartesian product, in axis order (the last axis fastest), less the excluded.
  {
    std::vector<size_t> idx(axes.size(), 0);
    while (true) {
      Run r;
      std::string id;
      for (size_t a = 0; a < axes.size(); ++a) {
        const Axis& ax = axes[a];
        const AxisValue& v = ax.values[idx[a]];
        r.axes[ax.name] = v.label;
        if (ax.name == "scene") r.scene = v.value;
        else if (ax.name == "level") r.level = v.value;
        else if (ax.name == "fault") r.fault = v.value;
        else r.sets.insert(r.sets.end(), v.sets.begin(), v.sets.end());
        std::string part = ax.name == "scene" ? scene_label(v.value) : ax.name == "level" ? v.value : ax.name + "=" + v.label;
        if (ax.name == "fault" && v.value.empty()) continue;
        if (ax.values.size() == 1 && ax.name != "scene" && ax.name != "level") continue;  // the same in every run
        id += (id.empty() ? "" : ",") + sanitize(part);
      }
      r.id = product.empty() ? id : product + "/" + id;
      if (std::none_of(excludes.begin(), excludes.end(), [&](const Rule& x) { return x.matches(r.axes); })) {
        for (const auto& er : expects)
          if (er.when.keys.empty() || er.when.matches(r.axes)) merge(r.expect, er.e);
        if (limit && !r.expect.time_limit_s) r.expect.time_limit_s = limit;
        runs.push_back(r);
        run_field.push_back(prefix + "axes");
      }
      size_t a = axes.size();
      while (a > 0) {
        --a;
        if (++idx[a] < axes[a].values.size()) break;
        idx[a] = 0;
        if (a == 0) {
          a = size_t(-1);
          break;
        }
      }
      if (a == size_t(-1)) break;
    }
  }

}

}  // namespace

Matrix load_matrix(const std::string& path) {
  Matrix m;
  m.file = path;
  if (!fs::is_regular_file(path)) throw InputError(path, "matrix", "cannot open the matrix file (not a file)");
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "line " << e.source().begin.line << ": " << e.description();
    throw InputError(path, "toml", os.str());
  }
  const fs::path dir = fs::absolute(fs::path(path)).parent_path();
  g_matrix_dir = dir;
  m.name = fs::path(path).stem().string();
  std::optional<double> default_limit;
  auto read_limit = [&](const toml::node& v, const std::string& field) {
    const auto d = v.value<double>();
    if (!d || !(*d >= 0.1) || *d > 7 * 24 * 3600) throw InputError(path, field, "expects seconds in [0.1, 604800]" + where(v));
    return *d;
  };
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    if (key == "name" || key == "description") {
      if (!v.is_string()) throw InputError(path, key, "expects a string" + where(v));
      (key == "name" ? m.name : m.description) = v.as_string()->get();
    } else if (key == "time_limit_s") {
      default_limit = read_limit(v, key);
    } else if (key == "axes") {
      if (!v.is_table()) throw InputError(path, key, "expects a table: [axes]" + where(v));
    } else if (key == "exclude" || key == "include" || key == "expect" || key == "matrix") {
      if (!v.is_array_of_tables()) throw InputError(path, key, "expects an array of tables: [[" + key + "]]" + where(v));
    } else {
      throw InputError(path, key, "unknown key (expected name, description, time_limit_s, [axes], [[exclude]], "
                                  "[[include]], [[expect]], [[matrix]])" + where(v));
    }
  }
  if (m.name.empty() || sanitize(m.name) != m.name)
    throw InputError(path, "name", "expects a name of letters, digits and . _ - + =");
  if (t.contains("exclude") && !t.contains("axes")) throw InputError(path, "exclude", "excludes runs of [axes], which is missing");
  const std::vector<ExpectRule> expects = read_expects(path, t, "", dir);
  std::vector<Run> runs;
  std::vector<std::string> run_field;  // the field a run's errors name
  expand_product(path, t, "", "", dir, expects, default_limit, runs, run_field);
  // [[matrix]]: more products, each its own axes, excludes and expectations, named
  std::set<std::string> products;
  if (const auto* arr = t.get_as<toml::array>("matrix")) {
    int i = 0;
    for (const auto& el : *arr) {
      const auto& pt = *el.as_table();
      const std::string prefix = "matrix[" + std::to_string(i) + "].";
      std::optional<double> limit = default_limit;
      std::string pname;
      for (auto&& [k, v] : pt) {
        const std::string key(k.str());
        if (key == "name") {
          if (!v.is_string() || v.as_string()->get().empty() || sanitize(v.as_string()->get()) != v.as_string()->get())
            throw InputError(path, prefix + key, "expects a name of letters, digits and . _ - + =" + where(v));
          pname = v.as_string()->get();
        } else if (key == "description") {
          if (!v.is_string()) throw InputError(path, prefix + key, "expects a string" + where(v));
        } else if (key == "time_limit_s") {
          limit = read_limit(v, prefix + key);
        } else if (key == "axes") {
          if (!v.is_table()) throw InputError(path, prefix + key, "expects a table: [matrix.axes]" + where(v));
        } else if (key == "exclude" || key == "expect") {
          if (!v.is_array_of_tables()) throw InputError(path, prefix + key, "expects an array of tables: [[matrix." + key + "]]" + where(v));
        } else {
          throw InputError(path, prefix + key, "unknown key (expected name, description, time_limit_s, [matrix.axes], "
                                               "[[matrix.exclude]], [[matrix.expect]])" + where(v));
        }
      }
      if (pname.empty()) throw InputError(path, prefix + "name", "each [[matrix]] needs a name (its runs' prefix)");
      if (!products.insert(pname).second) throw InputError(path, prefix + "name", "two [[matrix]] are named '" + pname + "'");
      if (!pt.contains("axes")) throw InputError(path, prefix + "axes", "a [[matrix]] needs its [matrix.axes]");
      expand_product(path, pt, prefix, pname, dir, expects, limit, runs, run_field);
      ++i;
    }
  }

  // [[include]]: one run each, stated whole.
  if (const auto* arr = t.get_as<toml::array>("include")) {
    int i = 0;
    for (const auto& el : *arr) {
      const auto& it = *el.as_table();
      const std::string field = "include[" + std::to_string(i) + "]";
      Run r;
      std::string name;
      std::vector<std::pair<std::string, const toml::node*>> entries;
      flatten(it, "", entries, {"expect"});
      for (const auto& [k, node] : entries) {
        const std::string f = field + "." + k;
        const toml::node* v = node;  // (a lambda may not capture a structured binding in C++17)
        auto str = [&]() {
          if (!v->is_string()) throw InputError(path, f, "expects a string" + where(*v));
          return v->as_string()->get();
        };
        if (k == "scene") r.scene = resolve_scene(str(), dir), r.axes["scene"] = r.scene;
        else if (k == "level") r.level = str(), r.axes["level"] = r.level;
        else if (k == "fault") {
          r.fault = str();
          r.axes["fault"] = r.fault;
          if (r.fault == "none") r.fault.clear();
        } else if (k == "name") name = str();
        else if (k == "table") {
          const auto n = v->value<int64_t>();
          if (!v->is_integer() || !n || *n < 1 || *n > 4) throw InputError(path, f, "expects a table number 1-4" + where(*v));
          r.kind = "table";
          r.table = int(*n);
          r.axes["table"] = std::to_string(*n);
        } else if (k == "args") {
          const auto* a = v->as_array();
          if (!a) throw InputError(path, f, "expects a list of strings (the table's options)" + where(*v));
          for (const auto& e : *a) {
            if (!e.is_string()) throw InputError(path, f, "expects a list of strings (the table's options)" + where(e));
            r.table_args.push_back(e.as_string()->get());
          }
        } else if (k == "expect") {
          if (!v->is_table()) throw InputError(path, f, "expects a table of expectations" + where(*v));
          read_expect(path, f, *v->as_table(), r.expect);
        } else if (k.find('.') != std::string::npos) {
          r.sets.push_back(k + "=" + toml_text(*v));
          r.axes[k] = label(*v);
        } else {
          throw InputError(path, f, "unknown key (expected scene, level, fault, section.key = value, table, args, name, expect)" +
                                        where(*v));
        }
      }
      if (r.kind == "render" && !r.axes.count("fault")) r.axes["fault"] = "none";  // as an axis run without a fault
      if (r.kind == "table") {
        if (!r.scene.empty() || !r.level.empty() || !r.sets.empty() || !r.fault.empty())
          throw InputError(path, field, "a table run takes table, args, name and expect only");
        r.id = name.empty() ? sanitize("table" + std::to_string(r.table) + (r.table_args.empty() ? "" : ",")) : sanitize(name);
        if (name.empty())
          for (size_t a = 0; a < r.table_args.size(); ++a) r.id += (a ? "_" : "") + sanitize(r.table_args[a]);
      } else {
        if (r.scene.empty() || r.level.empty()) throw InputError(path, field, "an include needs scene and level (or table)");
        if (!r.table_args.empty()) throw InputError(path, field + ".args", "args belong to a table run");
        if (name.empty()) {
          r.id = sanitize(scene_label(r.scene)) + "," + r.level;
          for (const auto& s : r.sets) r.id += "," + sanitize(s);
          if (!r.fault.empty()) r.id += ",fault=" + sanitize(r.fault);
        } else {
          r.id = sanitize(name);
        }
      }
      const Expect own = r.expect;
      r.expect = Expect{};
      // (an [[expect]] without `when` is for the render runs; a table run takes those naming it)
      for (const auto& er : expects)
        if ((er.when.keys.empty() && r.kind == "render") || (!er.when.keys.empty() && er.when.matches(r.axes)))
          merge(r.expect, er.e);
      merge(r.expect, own);  // the include's own expectations last
      if (default_limit && !r.expect.time_limit_s) r.expect.time_limit_s = default_limit;
      runs.push_back(r);
      run_field.push_back(field);
      ++i;
    }
  }
  if (runs.empty()) throw InputError(path, "axes", "the matrix has no runs");

  // Expectations of the axis runs; defaults; validation, estimates.
  std::map<std::string, size_t> ids;
  std::map<std::string, Estimate> cache;  // scene + sets -> prepared once per level
  for (size_t n = 0; n < runs.size(); ++n) {
    Run& r = runs[n];
    const std::string& field = run_field[n];
    if (r.id.size() > 200) throw InputError(path, field, "run '" + r.id.substr(0, 60) + "...': the run's name is too long; name the values");
    if (!ids.emplace(r.id, n).second) throw InputError(path, field, "two runs are named '" + r.id + "' (give them names)");
    const std::string what = "run '" + r.id + "': ";
    if (r.kind == "table") {
      if (r.expect.bit_exact || r.expect.psnr_min_db || r.expect.cycles || r.expect.cycles_estimate ||
          r.expect.cycles_equal_level || r.expect.fault_caught)
        throw InputError(path, field + ".expect", what + "a table run checks exit_status and table only");
      r.est_time_s = r.table == 4 ? 40 : r.table == 3 ? (r.table_args.empty() ? 8 : 0.2) : 0.2;  // measured (cosim.toml)
      r.est_memory_bytes = 200u << 20;
      // Table 1 from the Verilog core needs its table configuration verilated
      for (size_t a = 0; a + 1 < r.table_args.size(); ++a)
        if (r.table_args[a] == "--level" && r.table_args[a + 1] == "rtl") {
          bool built = false;
          for (const auto& c : hw::rtl_configs()) built |= c.table_mode;
          if (!built) r.skip = "no verilated table-mode configuration in this build (table_np4_m3_v4)";
        }
      continue;
    }
    if (!r.expect.table.is_null()) throw InputError(path, field + ".expect.table", what + "only a table run has a table");
    const auto& L = available_levels();
    if (std::find(L.begin(), L.end(), r.level) == L.end()) {
      std::string list;
      for (const auto& l : L) list += (list.empty() ? "" : ", ") + l;
      throw InputError(path, field + ".level",
                       what + "unknown level '" + r.level + "' (this build has " + list + ")");
    }
    const bool hw_level = r.level == "tlm" || r.level == "cycle" || r.level == "rtl";
    if (!r.fault.empty()) {
      hw::Fault f;
      if (!hw::find_fault(r.fault, &f)) {
        std::string list;
        for (const auto& x : hw::fault_catalogue()) list += (list.empty() ? "" : ", ") + std::string(x.name);
        throw InputError(path, field + ".fault",
                         what + "unknown fault '" + r.fault + "' (the catalogue: none, " + list + ")");
      }
      if (!hw_level)
        throw InputError(path, field + ".fault",
                         what + "faults are injected at tlm, cycle or rtl (add an [[exclude]] for level " + r.level + ")");
      if (r.level == "tlm")
        for (const auto& x : hw::fault_catalogue())
          if (x.fault == f && !x.tlm)
            throw InputError(path, field + ".fault",
                             what + "the tlm level does not have the block " + r.fault + " hits (add an [[exclude]])");
      if (!r.expect.fault_caught) r.expect.fault_caught = true;
      if (r.expect.bit_exact && *r.expect.bit_exact && *r.expect.fault_caught)
        throw InputError(path, field, what + "expects bit_exact and a caught fault at once");
    } else if (r.expect.fault_caught) {
      throw InputError(path, field, what + "fault_caught needs a fault");
    }
    if (hw_level && !r.expect.bit_exact && !(r.expect.fault_caught && *r.expect.fault_caught)) r.expect.bit_exact = true;
    if ((r.expect.cycles || r.expect.cycles_estimate || r.expect.cycles_equal_level) && !hw_level)
      throw InputError(path, field, what + "cycles are measured at tlm, cycle or rtl, not " + r.level);
    // the scene and its overrides, elaborated as the child will
    try {
      std::string key = r.scene;
      for (const auto& s : r.sets) key += "\n" + s;
      key += "\n@" + r.level;
      auto it = cache.find(key);
      if (it == cache.end()) {
        const Prepared p = prepare(load_scene(r.scene, r.sets));
        Estimate e;
        try {
          e = estimate_run(p, r.level);
        } catch (const InputError& ex) {
          if (r.level != "rtl") throw;
          // no verilated configuration of this build serves it: skipped, not failed
          e = estimate_run(p, "cycle");
          e.level = "rtl";
          e.rtl_configuration = std::string("none: ") + ex.what();
        }
        it = cache.emplace(key, e).first;
      }
      const Estimate& e = it->second;
      r.est_time_s = e.time_s;
      r.est_memory_bytes = e.memory_bytes;
      r.est_cycles = e.cycles;
      if (e.rtl_configuration.rfind("none: ", 0) == 0)
      {
        std::string why = e.rtl_configuration.substr(6);
        for (auto& c : why)
          if (c == '\n') c = ' ';
        r.skip = "no verilated configuration of this build serves it (" + why + ")";
      }
    } catch (const InputError& e) {
      throw InputError(path, field, what + e.what());
    }
  }
  m.runs = std::move(runs);
  return m;
}

}  // namespace ppconv::regress
