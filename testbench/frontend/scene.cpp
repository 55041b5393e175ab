// Scene loading: TOML (toml++), --set overrides, validation with errors naming file and field.
#include "frontend/scene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#define TOML_EXCEPTIONS 1
#include <toml++/toml.h>

#include <nlohmann/json.hpp>

#include "golden/error.h"

namespace ppconv {
namespace {

// The public keys (README "Scene keys") and ppconv's additions; anything else is an error, so
// that a misspelt key does not silently fall back to a default.
const std::map<std::string, std::set<std::string>>& known_keys() {
  static const std::map<std::string, std::set<std::string>> k = {
      {"volume", {"source", "path", "dims", "type", "name", "size", "period"}},
      {"transfer", {"opacity", "color"}},
      {"view", {"projection", "yaw", "pitch", "distance", "image"}},
      {"kernel", {"name", "width"}},
      {"hardware", {"pipelines", "memory_cycle_ns", "V", "border_slots"}},
      {"format",
       {"preset", "weight_frac_bits", "phase_bits", "guard_bits", "dda_frac_bits", "lut_bits", "lut_index_bits",
        "color_bits", "alpha_bits", "rounding", "saturation", "stage_bits"}},
      {"render", {"level", "classification", "opacity_correction", "opacity_bits", "raycast_mipmap", "raycast_supersample",
                  "early_termination", "empty_space_skipping"}},
  };
  return k;
}

struct Reader {
  const toml::table& t;
  const std::string& file;

  const toml::node* node(const std::string& sec, const std::string& key) const {
    const auto* s = t.get_as<toml::table>(sec);
    return s ? s->get(key) : nullptr;
  }
  [[noreturn]] void fail(const std::string& field, const std::string& what) const { throw InputError(file, field, what); }

  double number(const std::string& sec, const std::string& key, double def) const {
    const auto* n = node(sec, key);
    if (!n) return def;
    double v;
    if (auto i = n->as_integer()) v = double(i->get());
    else if (auto f = n->as_floating_point()) v = f->get();
    else fail(sec + "." + key, "must be a number");
    if (!std::isfinite(v)) fail(sec + "." + key, "must be a finite number (got " + std::to_string(v) + ")");
    return v;
  }
  int integer(const std::string& sec, const std::string& key, int def) const {
    const auto* n = node(sec, key);
    if (!n) return def;
    if (auto i = n->as_integer()) {
      if (i->get() < -1000000000LL || i->get() > 1000000000LL) fail(sec + "." + key, "is out of range");
      return int(i->get());
    }
    if (auto f = n->as_floating_point())
      if (!std::isfinite(f->get())) fail(sec + "." + key, "must be a finite integer");
    fail(sec + "." + key, "must be an integer");
  }
  bool boolean(const std::string& sec, const std::string& key, bool def) const {
    const auto* n = node(sec, key);
    if (!n) return def;
    if (auto b = n->as_boolean()) return b->get();
    if (auto i = n->as_integer()) return i->get() != 0;
    fail(sec + "." + key, "must be true or false");
  }
  std::string str(const std::string& sec, const std::string& key, const std::string& def) const {
    const auto* n = node(sec, key);
    if (!n) return def;
    if (auto s = n->as_string()) return s->get();
    fail(sec + "." + key, "must be a string");
  }
  std::array<int, 3> int3(const std::string& sec, const std::string& key, std::array<int, 3> def) const {
    const auto* n = node(sec, key);
    if (!n) return def;
    const auto* a = n->as_array();
    if (!a || a->size() != 3) fail(sec + "." + key, "must be an array of three integers");
    std::array<int, 3> r{};
    for (int i = 0; i < 3; ++i) {
      auto v = (*a)[i].as_integer();
      if (!v) fail(sec + "." + key, "must be an array of three integers");
      if (v->get() < 1 || v->get() > 1024) fail(sec + "." + key, "each entry must be in 1..1024");
      r[i] = int(v->get());
    }
    return r;
  }
};

double as_number(const toml::node& n, bool* ok) {
  if (auto i = n.as_integer()) return *ok = true, double(i->get());
  if (auto f = n.as_floating_point()) return *ok = std::isfinite(f->get()), f->get();
  *ok = false;
  return 0;
}

void read_transfer(const Reader& r, TransferFunction* tf) {
  if (const auto* n = r.node("transfer", "opacity")) {
    const auto* a = n->as_array();
    if (!a || a->empty()) r.fail("transfer.opacity", "must be a non-empty array of [scalar, alpha] pairs");
    tf->opacity.clear();
    for (const auto& e : *a) {
      const auto* p = e.as_array();
      bool ok1 = false, ok2 = false;
      if (!p || p->size() != 2) r.fail("transfer.opacity", "each entry must be [scalar, alpha]");
      const double s = as_number((*p)[0], &ok1), al = as_number((*p)[1], &ok2);
      if (!ok1 || !ok2) r.fail("transfer.opacity", "entries must be finite numbers");
      if (s < 0 || s > 65535) r.fail("transfer.opacity", "scalars are voxel values, in 0..65535");
      if (al < 0 || al > 1) r.fail("transfer.opacity", "alpha must be in [0, 1]");
      if (!tf->opacity.empty() && s <= tf->opacity.back().first) r.fail("transfer.opacity", "scalars must ascend");
      tf->opacity.emplace_back(s, al);
    }
  }
  if (const auto* n = r.node("transfer", "color")) {
    const auto* a = n->as_array();
    if (!a || a->empty()) r.fail("transfer.color", "must be a non-empty array of [scalar, [r, g, b]] pairs");
    tf->color.clear();
    for (const auto& e : *a) {
      const auto* p = e.as_array();
      if (!p || p->size() != 2 || !(*p)[1].as_array() || (*p)[1].as_array()->size() != 3)
        r.fail("transfer.color", "each entry must be [scalar, [r, g, b]]");
      bool ok = false;
      const double s = as_number((*p)[0], &ok);
      if (!ok) r.fail("transfer.color", "entries must be finite numbers");
      if (s < 0 || s > 65535) r.fail("transfer.color", "scalars are voxel values, in 0..65535");
      std::array<double, 3> c{};
      for (int i = 0; i < 3; ++i) {
        c[i] = as_number((*(*p)[1].as_array())[i], &ok);
        if (!ok) r.fail("transfer.color", "entries must be finite numbers");
        if (c[i] < 0 || c[i] > 1) r.fail("transfer.color", "colour components must be in [0, 1]");
      }
      if (!tf->color.empty() && s <= tf->color.back().first) r.fail("transfer.color", "scalars must ascend");
      tf->color.emplace_back(s, c);
    }
  }
}

Scene from_table(const toml::table& t, const std::string& file, const std::string& dir) {
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (key == "description") continue;
    auto it = known_keys().find(key);
    if (it == known_keys().end()) throw InputError(file, key, "unknown section");
    const auto* sec = v.as_table();
    if (!sec) throw InputError(file, key, "must be a table");
    for (const auto& [k2, v2] : *sec)
      if (!it->second.count(std::string(k2.str())))
        throw InputError(file, key + "." + std::string(k2.str()), "unknown key");
  }
  const Reader r{t, file};
  Scene s;
  s.file = file;
  s.dir = dir;
  if (const auto* d = t.get("description")) {
    if (auto str = d->as_string()) s.description = str->get();
    else throw InputError(file, "description", "must be a string");
  }
  // volume
  auto& v = s.volume;
  v.source = r.str("volume", "source", v.source);
  if (v.source != "raw" && v.source != "den" && v.source != "builtin")
    r.fail("volume.source", "unknown source '" + v.source + "' (expected raw, den or builtin)");
  v.path = r.str("volume", "path", "");
  v.dims = r.int3("volume", "dims", {0, 0, 0});
  v.type = r.str("volume", "type", v.type);
  if (v.type != "uint8" && v.type != "uint16") r.fail("volume.type", "unknown type '" + v.type + "' (expected uint8 or uint16)");
  v.name = r.str("volume", "name", v.name);
  if (const auto* n = r.node("volume", "size"); n && n->as_integer()) {  // a single side for a cube
    const auto side = n->as_integer()->get();
    if (side < 1 || side > 1024) r.fail("volume.size", "must be in 1..1024");
    v.size = {int(side), int(side), int(side)};
  } else {
    v.size = r.int3("volume", "size", v.size);
  }
  v.period = r.integer("volume", "period", v.period);
  if (v.period < 1 || v.period > 2048) r.fail("volume.period", "must be in 1..2048");
  if (v.source == "builtin") {
    if (v.name != "cube" && v.name != "checker" && v.name != "sphere" && v.name != "engine" && v.name != "blobs")
      r.fail("volume.name", "unknown phantom '" + v.name + "' (expected cube, checker, sphere, blobs or engine)");
  } else {
    if (v.path.empty()) r.fail("volume.path", "is required for a " + v.source + " volume");
    if (v.source == "raw" && !r.node("volume", "dims")) r.fail("volume.dims", "is required for a raw volume");
  }
  // transfer
  s.transfer.opacity = {{0, 0.0}, {255, 0.5}};
  s.transfer.color = {{0, {1, 1, 1}}};
  read_transfer(r, &s.transfer);
  // view
  const std::string proj = r.str("view", "projection", "parallel");
  if (proj != "parallel" && proj != "perspective")
    r.fail("view.projection", "unknown projection '" + proj + "' (expected parallel or perspective)");
  s.view.perspective = proj == "perspective";
  s.view.yaw = r.number("view", "yaw", 30);
  s.view.pitch = r.number("view", "pitch", 20);
  s.view.distance = r.number("view", "distance", 2.0);
  // degrees: one turn either way is every view there is (a huge angle loses its precision)
  if (std::fabs(s.view.yaw) > 360) r.fail("view.yaw", "must be in -360..360 degrees");
  if (std::fabs(s.view.pitch) > 360) r.fail("view.pitch", "must be in -360..360 degrees");
  if (s.view.perspective && !(s.view.distance > 0)) r.fail("view.distance", "must be positive");
  // farther than this the perspective view is a parallel one to double precision (the base
  // plane's extent degenerates): use view.projection = "parallel"
  if (s.view.distance > 1e4) r.fail("view.distance", "must be at most 10000 volume sides (farther is parallel)");
  if (const auto* n = r.node("view", "image")) {
    const auto* a = n->as_array();
    if (!a || a->size() != 2 || !(*a)[0].as_integer() || !(*a)[1].as_integer())
      r.fail("view.image", "must be [width, height]");
    s.view.image_w = int((*a)[0].as_integer()->get());
    s.view.image_h = int((*a)[1].as_integer()->get());
    if (s.view.image_w < 1 || s.view.image_h < 1 || s.view.image_w > 16384 || s.view.image_h > 16384)
      r.fail("view.image", "width and height must be in 1..16384");
  }
  // kernel
  const std::string kname = r.str("kernel", "name", "lagrange2");
  if (!parse_kernel(kname, &s.kernel.kind))
    r.fail("kernel.name", "unknown kernel '" + kname + "' (expected nearest, lagrange2, lagrange3, box, aa-box or aa-tent)");
  s.kernel.width = r.integer("kernel", "width", 3);
  if (s.kernel.width < 1 || s.kernel.width > 16) r.fail("kernel.width", "must be in 1..16");
  // hardware
  s.hardware.pipelines = r.integer("hardware", "pipelines", s.hardware.pipelines);
  if (s.hardware.pipelines < 1 || s.hardware.pipelines > 256) r.fail("hardware.pipelines", "must be in 1..256");
  s.hardware.memory_cycle_ns = r.number("hardware", "memory_cycle_ns", s.hardware.memory_cycle_ns);
  {
    // SystemC's time resolution is 1 ps: T_m is a whole number of picoseconds
    const double tm = s.hardware.memory_cycle_ns;
    if (!(tm >= 0.001) || tm > 1e6 || std::fabs(tm * 1000 - std::round(tm * 1000)) > 1e-6)
      r.fail("hardware.memory_cycle_ns",
             "must be a whole number of picoseconds in 0.001..1000000 ns (SystemC's time resolution is 1 ps)");
  }
  s.hardware.V = r.integer("hardware", "V", 0);
  if (s.hardware.V < 0 || s.hardware.V > 1024) r.fail("hardware.V", "must be 0 (auto) or a side in 1..1024");
  s.hardware.border_slots = r.boolean("hardware", "border_slots", s.hardware.border_slots);
  s.hardware.border_slots_given = r.node("hardware", "border_slots") != nullptr;
  // formats
  auto& f = s.format;
  // a preset first: the format keys given beside it override its values
  if (const std::string preset = r.str("format", "preset", ""); !preset.empty() || r.node("format", "preset")) {
    std::string names;
    for (const auto& n : format_preset_names()) names += (names.empty() ? "" : ", ") + n;
    if (!apply_format_preset(preset, &f)) r.fail("format.preset", "unknown preset '" + preset + "' (expected " + names + ")");
  }
  f.weight_frac_bits = r.integer("format", "weight_frac_bits", f.weight_frac_bits);
  f.phase_bits = r.integer("format", "phase_bits", f.phase_bits);
  f.guard_bits = r.integer("format", "guard_bits", f.guard_bits);
  f.dda_frac_bits = r.integer("format", "dda_frac_bits", f.dda_frac_bits);
  f.lut_bits = r.integer("format", "lut_bits", f.lut_bits);
  f.lut_index_bits = r.integer("format", "lut_index_bits", f.lut_index_bits);
  f.color_bits = r.integer("format", "color_bits", f.color_bits);
  f.alpha_bits = r.integer("format", "alpha_bits", f.alpha_bits);
  f.stage_width = r.integer("format", "stage_bits", f.stage_width);
  const std::string rnd = r.str("format", "rounding", to_string(f.rounding));
  if (rnd == "nearest") f.rounding = Rounding::nearest;
  else if (rnd == "truncate") f.rounding = Rounding::truncate;
  else r.fail("format.rounding", "unknown rounding '" + rnd + "' (expected nearest or truncate)");
  const std::string sat = r.str("format", "saturation", "saturate");
  if (sat != "saturate" && sat != "wrap") r.fail("format.saturation", "unknown mode '" + sat + "' (expected saturate or wrap)");
  f.saturate = sat == "saturate";
  f.voxel_bits = v.source == "raw" && v.type == "uint16" ? 16 : 8;
  validate_formats(f, file);
  // render options
  s.render.level = r.str("render", "level", "golden-float");
  {
    static const char* levels[] = {"golden-float", "golden-fixed", "tlm", "cycle", "rtl", "raycast"};
    bool ok = false;
    for (const char* l : levels) ok |= s.render.level == l;
    if (!ok)
      r.fail("render.level", "unknown level '" + s.render.level +
                                 "' (expected golden-float, golden-fixed, tlm, cycle, rtl or raycast)");
  }
  s.render.classification = r.str("render", "classification", "post");
  if (s.render.classification != "post" && s.render.classification != "pre")
    r.fail("render.classification", "unknown mode '" + s.render.classification + "' (expected post or pre)");
  s.render.opacity_correction = r.boolean("render", "opacity_correction", false);
  s.render.opacity_bits = r.integer("render", "opacity_bits", 0);
  if (s.render.opacity_bits < 0 || s.render.opacity_bits > 16) r.fail("render.opacity_bits", "must be in 0..16");
  s.render.early_termination = r.number("render", "early_termination", 1.0);
  if (!(s.render.early_termination > 0 && s.render.early_termination <= 1))
    r.fail("render.early_termination", "must be an opacity in (0, 1] (1: off)");
  s.render.empty_space_skipping = r.boolean("render", "empty_space_skipping", true);
  s.render.raycast_mipmap = r.boolean("render", "raycast_mipmap", false);
  s.render.raycast_supersample = r.integer("render", "raycast_supersample", 1);
  if (s.render.raycast_supersample < 1 || s.render.raycast_supersample > 16)
    r.fail("render.raycast_supersample", "must be in 1..16");
  return s;
}

void apply_override(toml::table& t, const std::string& ov, const std::string& file) {
  const auto eq = ov.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(file, ov, "--set expects section.key=value");
  const std::string path = ov.substr(0, eq), value = ov.substr(eq + 1);
  const auto dot = path.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == path.size())
    throw InputError(file, path, "--set expects section.key=value");
  const std::string sec = path.substr(0, dot), key = path.substr(dot + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};  // a bare string
  }
  auto* s = t.get_as<toml::table>(sec);
  if (!s) {
    t.insert_or_assign(sec, toml::table{});
    s = t.get_as<toml::table>(sec);
  }
  s->insert_or_assign(key, *parsed.get("v"));
}

// JSON (report.json's resolved_scene) to the TOML table the scene reader takes.
toml::array json_to_toml_array(const nlohmann::json& a, const std::string& file, const std::string& field);
void json_to_toml_insert(toml::table& t, const std::string& key, const nlohmann::json& v, const std::string& file,
                         const std::string& field);
void json_to_toml_push(toml::array& t, const nlohmann::json& v, const std::string& file, const std::string& field) {
  if (v.is_object()) throw InputError(file, field, "a table inside an array is not a scene value");
  if (v.is_array()) t.push_back(json_to_toml_array(v, file, field));
  else if (v.is_boolean()) t.push_back(v.get<bool>());
  else if (v.is_number_float()) t.push_back(v.get<double>());
  else if (v.is_number_integer()) t.push_back(v.get<int64_t>());
  else if (v.is_string()) t.push_back(v.get<std::string>());
  else throw InputError(file, field, "null is not a scene value");
}
toml::array json_to_toml_array(const nlohmann::json& a, const std::string& file, const std::string& field) {
  toml::array out;
  for (const auto& e : a) json_to_toml_push(out, e, file, field);
  return out;
}
void json_to_toml_insert(toml::table& t, const std::string& key, const nlohmann::json& v, const std::string& file,
                         const std::string& field) {
  if (v.is_object()) {
    toml::table sub;
    for (const auto& [k, x] : v.items()) json_to_toml_insert(sub, k, x, file, field + "." + k);
    t.insert_or_assign(key, std::move(sub));
  } else if (v.is_array()) t.insert_or_assign(key, json_to_toml_array(v, file, field));
  else if (v.is_boolean()) t.insert_or_assign(key, v.get<bool>());
  else if (v.is_number_float()) t.insert_or_assign(key, v.get<double>());
  else if (v.is_number_integer()) t.insert_or_assign(key, v.get<int64_t>());
  else if (v.is_string()) t.insert_or_assign(key, v.get<std::string>());
  else throw InputError(file, field, "null is not a scene value");
}

}  // namespace

Scene parse_scene_json(const nlohmann::json& j, const std::string& file, const std::string& dir,
                       const std::vector<std::string>& overrides) {
  if (!j.is_object()) throw InputError(file, "resolved_scene", "must be an object of sections");
  toml::table t;
  for (const auto& [k, v] : j.items()) json_to_toml_insert(t, k, v, file, "resolved_scene." + k);
  for (const auto& ov : overrides) apply_override(t, ov, file);
  return from_table(t, file, dir);
}

Scene parse_scene_toml(const std::string& text, const std::string& file, const std::string& dir,
                       const std::vector<std::string>& overrides) {
  toml::table t;
  try {
    t = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "line " << e.source().begin.line << ": " << e.description();
    throw InputError(file, "toml", os.str());
  }
  for (const auto& ov : overrides) apply_override(t, ov, file);
  return from_table(t, file, dir);
}

Scene load_scene(const std::string& scene, const std::vector<std::string>& overrides) {
  const std::string prefix = "builtin:";
  if (scene.rfind(prefix, 0) == 0) {
    const std::string name = scene.substr(prefix.size());
    for (const auto& b : builtin_scenes())
      if (name == b.name) {
        return parse_scene_toml(b.toml, scene, ".", overrides);
      }
    throw InputError(scene, "scene", "unknown built-in scene '" + name + "' (see `ppconv scenes`)");
  }
  // A folder or a FIFO is not a scene: refused before it is opened (a FIFO would block).
  std::error_code ec;
  const auto st = std::filesystem::status(scene, ec);
  if (!ec && std::filesystem::is_directory(st)) throw InputError(scene, "scene", "is a folder, not a scene file");
  if (!ec && !std::filesystem::is_regular_file(st)) throw InputError(scene, "scene", "is not a regular file");
  std::ifstream in(scene, std::ios::binary);
  if (!in) throw InputError(scene, "scene", "cannot open scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string dir = std::filesystem::path(scene).parent_path().string();
  return parse_scene_toml(ss.str(), scene, dir.empty() ? "." : dir, overrides);
}

Volume load_scene_volume(const Scene& s) {
  const auto& v = s.volume;
  if (v.source == "builtin") return make_phantom(v.name, v.size, v.period);
  std::filesystem::path p(v.path);
  if (p.is_relative()) p = std::filesystem::path(s.dir) / p;
  if (v.source == "den") return load_den(p.string(), s.file);
  return load_raw(p.string(), v.dims, v.type == "uint16" ? 16 : 8, s.file);
}

// The documented presets (README "Fixed-point error analysis"): the smallest formats
// `ppconv fixed-sweep --out DIR` found that keep the final image of every Fig. 11 scene and of
// brainsmall within 50 dB and 40 dB PSNR of golden-float (searched one parameter at a time from
// the default, then confirmed together). Keys they do not name keep the default.
namespace {
struct FormatPreset {
  const char* name;
  int W, P, G, F, L, index, C, A;
  Rounding rounding;
};
const FormatPreset kPresets[] = {
    {"default", 10, 8, 4, 0, 12, 0, 16, 16, Rounding::nearest},
    // W, P, G, F, L, LUT index, C, A: `ppconv fixed-sweep --out DIR` (2026-12-19), results/fixed-sweep/
    {"min50db", 6, 6, 0, 16, 8, 7, 11, 11, Rounding::nearest},
    // (F 14, not the search's 12: re-measured with the border slots, README "Fixed-point error analysis")
    {"min40db", 5, 6, 0, 14, 8, 6, 9, 10, Rounding::nearest},
};
}  // namespace

const std::vector<std::string>& format_preset_names() {
  static const std::vector<std::string> n = [] {
    std::vector<std::string> v;
    for (const auto& p : kPresets) v.push_back(p.name);
    return v;
  }();
  return n;
}

bool apply_format_preset(const std::string& name, Formats* f) {
  for (const auto& p : kPresets)
    if (name == p.name) {
      f->weight_frac_bits = p.W;
      f->phase_bits = p.P;
      f->guard_bits = p.G;
      f->dda_frac_bits = p.F;
      f->lut_bits = p.L;
      f->lut_index_bits = p.index;
      f->color_bits = p.C;
      f->alpha_bits = p.A;
      f->rounding = p.rounding;
      return true;
    }
  return false;
}

}  // namespace ppconv
