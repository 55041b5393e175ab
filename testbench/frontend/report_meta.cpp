#include "frontend/report_meta.h"

#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#define TOML_EXCEPTIONS 1
#include <toml++/toml.h>

#include "frontend/version.h"
#include "golden/error.h"

namespace ppconv {

nlohmann::json scene_to_json(const Scene& s) {
  using nlohmann::json;
  json j;
  j["description"] = s.description;
  const auto& v = s.volume;
  json vol = {{"source", v.source}, {"type", v.type}, {"name", v.name}, {"size", v.size}, {"period", v.period}};
  if (v.source != "builtin") {
    std::filesystem::path p(v.path);
    if (p.is_relative()) p = std::filesystem::path(s.dir) / p;
    vol["path"] = std::filesystem::absolute(p).lexically_normal().string();
  }
  if (v.source == "raw") vol["dims"] = v.dims;
  j["volume"] = vol;
  json op = json::array(), co = json::array();
  for (const auto& [sc, a] : s.transfer.opacity) op.push_back(json::array({sc, a}));
  for (const auto& [sc, c] : s.transfer.color) co.push_back(json::array({sc, json::array({c[0], c[1], c[2]})}));
  j["transfer"] = {{"opacity", op}, {"color", co}};
  j["view"] = {{"projection", s.view.perspective ? "perspective" : "parallel"},
               {"yaw", s.view.yaw},
               {"pitch", s.view.pitch},
               {"distance", s.view.distance},
               {"image", {s.view.image_w, s.view.image_h}}};
  j["kernel"] = {{"name", to_string(s.kernel.kind)}, {"width", s.kernel.width}};
  j["hardware"] = {{"pipelines", s.hardware.pipelines},
                   {"memory_cycle_ns", s.hardware.memory_cycle_ns},
                   {"V", s.hardware.V}};
  const auto& f = s.format;
  j["format"] = {{"weight_frac_bits", f.weight_frac_bits},
                 {"phase_bits", f.phase_bits},
                 {"guard_bits", f.guard_bits},
                 {"dda_frac_bits", f.dda_frac_bits},
                 {"lut_bits", f.lut_bits},
                 {"lut_index_bits", f.lut_index_bits},
                 {"color_bits", f.color_bits},
                 {"alpha_bits", f.alpha_bits},
                 {"rounding", f.rounding == Rounding::nearest ? "nearest" : "truncate"},
                 {"saturation", f.saturate ? "saturate" : "wrap"},
                 {"stage_bits", f.stage_width}};
  const auto& r = s.render;
  j["render"] = {{"level", r.level},
                 {"classification", r.classification},
                 {"opacity_correction", r.opacity_correction},
                 {"opacity_bits", r.opacity_bits},
                 {"raycast_mipmap", r.raycast_mipmap != 0},
                 {"raycast_supersample", r.raycast_supersample}};
  return j;
}

namespace {

std::string toml_value(const nlohmann::json& v) {
  if (v.is_string()) {
    std::ostringstream os;
    os << toml::value<std::string>(v.get<std::string>());
    return os.str();
  }
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_float()) {
    // nlohmann prints the shortest text that reads back to the same double, with a ".0" on whole numbers
    return v.dump();
  }
  if (v.is_number()) return v.dump();
  if (v.is_array()) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + toml_value(v[i]);
    return s + "]";
  }
  return "\"\"";
}

}  // namespace

std::string scene_to_toml(const Scene& s) {
  const nlohmann::json j = scene_to_json(s);
  std::string out = "description = " + toml_value(j["description"]) + "\n";
  for (const char* sec : {"volume", "transfer", "view", "kernel", "hardware", "format", "render"}) {
    out += std::string("\n[") + sec + "]\n";
    for (const auto& [k, v] : j[sec].items()) out += k + " = " + toml_value(v) + "\n";
  }
  return out;
}

std::string shell_join(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) {
    if (!out.empty()) out += ' ';
    const bool plain = !a.empty() && std::all_of(a.begin(), a.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || std::string("-_./:=,+@%").find(c) != std::string::npos;
    });
    if (plain) {
      out += a;
    } else {
      out += '\'';
      for (char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
      out += '\'';
    }
  }
  return out;
}

nlohmann::json run_metadata(const std::vector<std::string>& argv, int threads_asked, const std::string& fault,
                            const nlohmann::json& waves) {
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &tm);
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  char cwd[4096] = {0};
  if (!getcwd(cwd, sizeof cwd - 1)) cwd[0] = 0;
  return {{"command_line", shell_join(argv)},
          {"argv", argv},
          {"cwd", cwd},
          {"version", version()},
          {"commit", git_commit()},
          {"date", date},
          {"host", host},
          {"cores", cores},
          {"threads_asked", threads_asked},
          {"threads", threads_asked > 0 ? threads_asked : cores},
          {"fault", fault.empty() ? nlohmann::json(nullptr) : nlohmann::json(fault)},
          {"waves", waves}};
}

bool is_report_path(const std::string& scene) {
  return scene.size() > 5 && scene.compare(scene.size() - 5, 5, ".json") == 0;
}

ReportRerun load_report(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "report", "is a folder, not a report.json");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "report", "cannot open the report");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, "report", std::string("does not parse as JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(path, "report", "is not a JSON object");
  if (!j.contains("schema_version") || !j["schema_version"].is_number_integer())
    throw InputError(path, "schema_version", "missing: not a report this ppconv can rerun (schema " +
                                                 std::to_string(kReportSchemaVersion) + " and later)");
  const int schema = j["schema_version"].get<int>();
  if (schema < 2 || schema > kReportSchemaVersion)
    throw InputError(path, "schema_version", "is " + std::to_string(schema) + "; this ppconv reruns schema 2.." +
                                                 std::to_string(kReportSchemaVersion));
  if (!j.contains("resolved_scene") || !j["resolved_scene"].is_object())
    throw InputError(path, "resolved_scene", "missing or not an object");
  ReportRerun rr;
  rr.scene = parse_scene_json(j["resolved_scene"], path, ".", overrides);
  if (j.contains("level") && j["level"].is_string()) rr.level = j["level"].get<std::string>();
  if (j.contains("run") && j["run"].is_object()) {
    const auto& run = j["run"];
    if (run.contains("fault") && run["fault"].is_string()) rr.fault = run["fault"].get<std::string>();
    if (run.contains("threads_asked") && run["threads_asked"].is_number_integer())
      rr.threads = run["threads_asked"].get<int>();
    if (run.contains("window_slices") && !run["window_slices"].is_null()) {
      const auto& w = run["window_slices"];
      if (!w.is_array() || w.size() != 2 || !w[0].is_number_unsigned() || !w[1].is_number_unsigned() ||
          w[1].get<uint64_t>() < w[0].get<uint64_t>() || w[1].get<uint64_t>() > 1000000)
        throw InputError(path, "run.window_slices", "is not [FIRST, LAST] slices with FIRST <= LAST");
      rr.window_first = w[0].get<int>();
      rr.window_last = w[1].get<int>();
    }
    if (run.contains("waves") && !run["waves"].is_null()) {
      const auto& w = run["waves"];
      const auto bad = [&path](const std::string& what) { return InputError(path, "run.waves", what); };
      if (!w.is_object() || !w.contains("file") || !w["file"].is_string()) throw bad("is not an object with a \"file\"");
      rr.waves_file = w["file"].get<std::string>();
      const auto ext = std::filesystem::path(rr.waves_file).extension().string();
      if (rr.waves_file.find('/') != std::string::npos || (ext != ".fst" && ext != ".vcd"))
        throw bad("file '" + rr.waves_file + "' is not a .fst or .vcd file name");
      if (w.contains("scope") && !w["scope"].is_null()) {
        if (!w["scope"].is_array()) throw bad("scope is not a list of name prefixes");
        for (const auto& x : w["scope"]) {
          if (!x.is_string() || x.get<std::string>().empty()) throw bad("scope holds an entry that is not a name prefix");
          rr.waves_scopes.push_back(x.get<std::string>());
        }
      }
      if (w.contains("window") && !w["window"].is_null()) {
        const auto& win = w["window"];
        if (!win.is_array() || win.size() != 2 || !win[0].is_number_unsigned() || !win[1].is_number_unsigned() ||
            win[1].get<uint64_t>() < win[0].get<uint64_t>())
          throw bad("window is not [FIRST, LAST] cycles with FIRST <= LAST");
        rr.waves_window = true;
        rr.waves_first = win[0].get<uint64_t>();
        rr.waves_last = win[1].get<uint64_t>();
      }
    }
  }
  return rr;
}

}  // namespace ppconv
