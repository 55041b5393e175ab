#include "frontend/render.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "golden/error.h"
#include "frontend/image_io.h"
#include "support/atomic_file.h"
#include "support/interrupt.h"

#include <zlib.h>

namespace ppconv {

Prepared prepare(const Scene& scene) {
  Prepared p;
  p.source = scene.file;
  p.description = scene.description;
  p.transfer = scene.transfer;
  p.view = scene.view;
  p.render = scene.render;
  p.volume = load_scene_volume(scene);
  const auto& d = p.volume.dims;
  // M may depend on sigma_max (aa- kernels), and the cell anchor phi on M's parity.
  // (the largest any part of the view needs)
  const std::vector<Factorization> first = factorize_view(scene.view, d, -0.5, scene.file);
  double sigma_max = 1;
  for (const Factorization& f : first) sigma_max = std::max(sigma_max, f.sigma_max());
  Kernel k = scene.kernel;
  k.M = kernel_taps(k.kind, k.width, sigma_max);
  if (k.M > 32)
    throw InputError(scene.file, "kernel.name",
                     "the view needs M = " + std::to_string(k.M) + " taps (equation 2), more than 32");
  bool border = scene.hardware.border_slots;
  for (int round = 0;; ++round) {
    // the border slots (ARCHITECTURE.md §6): every slot whose taps touch the volume, slots
    // -above .. N - 1 + below; the base plane covers their cells
    border = scene.hardware.border_slots;
    const int above = k.M - 1 + k.first_tap_offset(), below = -k.first_tap_offset();
    if (border) {
      // they stream M - 1 more voxels per side: past the core's largest side (1024) a scene that
      // does not ask for them gets the paper's slots (the report's config.border_slots says so)
      const int longest = std::max({d[0], d[1], d[2]});
      const auto ext = Layout::for_volume(d, std::max(1, scene.hardware.pipelines), k.M, true).ext;
      const int streamed = *std::max_element(ext.begin(), ext.end());
      if (streamed > 1024 && longest <= 1024) {
        if (scene.hardware.border_slots_given)
          throw InputError(scene.file, "hardware.border_slots",
                           "a side of " + std::to_string(longest) + " streams " + std::to_string(streamed) +
                               " voxels with the border slots, more than the core's largest side, 1024: set it to false");
        border = false;
      }
    }
    p.parts = factorize_view(scene.view, d, k.phi(), scene.file, border ? above : 0, border ? below : 0);
    // a view in parts: M for the parts it has with the border slots (their first slices, so their
    // sigma, follow the served cells), if more than the first estimate
    double need = 1;
    for (const Factorization& f : p.parts) need = std::max(need, f.sigma_max());
    const int m = kernel_taps(k.kind, k.width, need);
    if (m <= k.M || round == 3) break;
    if (m > 32)
      throw InputError(scene.file, "kernel.name",
                       "the view needs M = " + std::to_string(m) + " taps (equation 2), more than 32");
    k.M = m;
  }
  p.fz = p.parts.front();
  int base_side = 1;
  double part_sigma = 1;
  const std::vector<Factorization>* views[] = {&p.parts, &first};
  for (const auto* parts : views)
    for (const Factorization& f : *parts)
      if (f.base_w < 1 || f.base_h < 1)
        throw InputError(scene.file, scene.view.perspective ? "view.distance" : "view.image",
                         "the view gives an empty base plane (" + std::to_string(f.base_w) + "x" +
                             std::to_string(f.base_h) + ")");
  for (const Factorization& f : p.parts) {
    part_sigma = std::max(part_sigma, f.sigma_max());
    base_side = std::max({base_side, f.base_w, f.base_h});
  }
  p.cfg = elaborate(d, p.volume.bits, k, scene.format, scene.hardware.pipelines, scene.hardware.memory_cycle_ns,
                    scene.file, scene.hardware.V, base_side, border, part_sigma);
  return p;
}

nlohmann::json make_report(const Prepared& p, const RenderRun& r) {
  using nlohmann::json;
  const auto& c = p.cfg;
  const auto& f = c.fmt;
  json j;
  j["level"] = r.level;
  j["scene"] = p.source;
  j["description"] = p.description;
  j["config"] = {
      {"dims", c.dims},
      {"V", c.V},
      {"Np", c.Np},
      {"M", c.M},
      {"kernel", to_string(c.kernel.kind)},
      {"projection", p.fz.perspective ? "perspective" : "parallel"},
      {"principal_axis", std::string(1, "xyz"[p.fz.axis_k])},
      {"mirrored", p.fz.mirror_k},
      {"sigma_max", p.fz.sigma_max()},
      {"baseplane", {p.fz.base_w, p.fz.base_h}},
      {"image", {p.view.image_w, p.view.image_h}},
      {"memory_cycle_ns", c.memory_cycle_ns},
      {"border_slots", c.border},
      {"delays", {{"j_delay", c.j_delay()}, {"k_delay", c.k_delay()}, {"left_folding_delay", c.left_folding_delay()},
                  {"folding_delay", c.folding_delay()}}},
      {"formats",
       {{"voxel_bits", f.voxel_bits}, {"weight_frac_bits", f.weight_frac_bits}, {"phase_bits", f.phase_bits},
        {"guard_bits", f.guard_bits}, {"dda_frac_bits", f.dda_frac_bits}, {"lut_bits", f.lut_bits},
        {"lut_index_bits", f.lut_index()}, {"color_bits", f.color_bits}, {"alpha_bits", f.alpha_bits},
        {"stage_bits", f.stage_bits()}, {"rounding", to_string(f.rounding)},
        {"saturation", f.saturate ? "saturate" : "wrap"}}},
  };
  // What the core elaborated for this scene is built with (the cycle and tlm levels report the
  // counts of their elaborated modules instead).
  const auto& hw = c.core;
  const uint64_t Np = uint64_t(c.Np), M = uint64_t(c.M), SB = uint64_t(f.stage_bits());
  j["config"]["core"] = {{"V_max", hw.V_max}, {"base_max", hw.base_max}, {"folds", hw.folds},
                         {"stage_bits", hw.stage_bits}, {"dda_bits", hw.dda_bits}, {"weight_bits", hw.weight_bits},
                         {"weight_table", hw.weight_table}, {"verilog_parameters", hw::verilog_parameters(hw)}};
  if (r.extra.contains("rtl") && r.extra["rtl"].contains("core")) {
    // the rtl level ran on a verilated configuration: its parameters (V_max, the base plane, the
    // DDA's fraction bits and the delay lines' capacities follow it), at every level of the run
    j["config"]["core"] = r.extra["rtl"]["core"];
    j["config"]["delays"] = r.extra["rtl"]["core"]["delays"];
    j["config"]["formats"]["dda_frac_bits"] = r.extra["rtl"]["core"]["dda_frac_bits"];
  }
  j["config"]["layout"] = c.layout.ext;
  {
    // Table 3 in the streamed length (the lengths the frame programs; "delays" are the core's
    // capacities): with the border slots a row streams EXT_I = N_I + M - 1 (padded to N_p) voxels
    const long ei = c.layout.ext[size_t(p.fz.axis_i)], ej = c.layout.ext[size_t(p.fz.axis_j)];
    j["config"]["stream_delays"] = {{"j_delay", ei / c.Np}, {"k_delay", ei * ej / c.Np},
                                    {"left_folding_delay", ei / c.Np}, {"folding_delay", c.folding_delay()},
                                    {"streamed_extents", {ei, ej, p.fz.Nk}}};
  }
  j["resources"] = {
      {"source", "elaboration parameters"},
      {"multipliers", 3 * M * Np},
      {"adders", 3 * M * Np},
      {"delay_line_bits", Np * (M > 0 ? M - 1 : 0) * uint64_t(hw.j_delay_capacity + hw.k_delay_capacity) * SB},
      {"bank_words", uint64_t(c.layout.bank_words())},
      {"banks", Np},
  };
  j["cycles"] = r.cycles ? json(*r.cycles) : json(nullptr);
  uint64_t voxels = 0;  // (a view in parts: every pass's)
  if (!p.multi_part()) voxels = c.frame_voxels(p.fz);
  for (const Factorization& part : p.parts)
    if (p.multi_part()) voxels += c.frame_voxels(part);
  j["frame_cycles_budget"] = voxels / uint64_t(c.Np);
  j["frame_voxels"] = voxels;
  j["wall_s"] = r.wall_s;
  // (a window of slices: the cycles it simulated over its wall time)
  const double ran = r.extra.contains("window") ? r.extra["window"]["simulated_cycles"].get<double>()
                                                : r.cycles ? double(*r.cycles) : 0.0;
  j["wall_cycles_per_s"] = r.cycles && r.wall_s > 0 ? json(ran / r.wall_s) : json(nullptr);
  j["samples"] = r.samples;
  j["samples_per_s"] = r.wall_s > 0 ? double(r.samples) / r.wall_s : 0.0;
  j["peak_rss_bytes"] = peak_rss_bytes();
  if (r.vs_float) {
    j["error_vs_golden_float"] = {{"max_abs", r.vs_float->max_abs},
                                  {"rmse", r.vs_float->rmse},
                                  {"psnr_db", std::isfinite(r.vs_float->psnr_db) ? json(r.vs_float->psnr_db) : json(nullptr)}};
  } else {
    j["error_vs_golden_float"] = nullptr;
  }
  for (auto& [k, v] : r.extra.items()) j[k] = v;
  if (r.failure) j["failure"] = *r.failure;
  return j;
}

void check_output_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (dir.empty()) throw InputError(dir, "--out", "the output folder's name is empty");
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw InputError(dir, "--out", "exists and is not a folder");
    if (access(dir.c_str(), W_OK) != 0) throw InputError(dir, "--out", "the output folder is not writable");
    for (const char* n : kOutputNames) {
      const fs::path f = fs::path(dir) / n;
      if (fs::exists(fs::symlink_status(f, ec)) && !fs::is_regular_file(f, ec))
        throw InputError(dir, "--out", std::string("its ") + n + " is not a regular file (a folder?): it would not be replaced");
    }
    return;
  }
  // the nearest folder that exists must let us create the rest
  fs::path up = fs::absolute(dir, ec).parent_path();
  while (!up.empty() && !fs::exists(up, ec) && up != up.parent_path()) up = up.parent_path();
  if (!fs::is_directory(up, ec)) throw InputError(dir, "--out", "cannot create the output folder (" + up.string() + " is not a folder)");
  if (access(up.c_str(), W_OK) != 0)
    throw InputError(dir, "--out", "cannot create the output folder (" + up.string() + " is not writable)");
}

namespace {
// CRC-32 (zlib's) and size of a file, for the manifest
nlohmann::json file_digest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> buf(1 << 16);
  uLong crc = crc32(0L, Z_NULL, 0);
  uint64_t bytes = 0;
  while (in) {
    in.read(buf.data(), std::streamsize(buf.size()));
    const auto n = in.gcount();
    if (n <= 0) break;
    crc = crc32(crc, reinterpret_cast<const Bytef*>(buf.data()), uInt(n));
    bytes += uint64_t(n);
  }
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08lx", (unsigned long)crc);
  return {{"bytes", bytes}, {"crc32", hex}};
}
}  // namespace

void write_outputs(const Prepared& p, const RenderRun& r, const std::string& dir, const nlohmann::json& extra) {
  check_output_folder(dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(dir, "--out", "cannot create the output folder (" + (ec ? ec.message() : "not a folder") + ")");
  if (access(dir.c_str(), W_OK) != 0) throw InputError(dir, "--out", "the output folder is not writable");
  remove_stale_temporaries(dir);
  const auto path = [&](const char* n) { return (std::filesystem::path(dir) / n).string(); };
  // Every file under its temporary name first; then renamed into place, report.json last: it is
  // the manifest of the set (each file's size and CRC-32), so a report always names the images
  // beside it. A signal while staging leaves nothing (the temporaries are removed); the renames
  // run to the end before a signal ends the process.
  std::vector<std::pair<std::string, std::string>> staged;  // temporary, final name
  staged.emplace_back(write_exr_staged(r.final_image, path("final.exr")), "final.exr");
  // The ray caster has no base plane: its baseplane.exr is a 1x1 placeholder.
  staged.emplace_back(write_exr_staged(r.baseplane.width ? r.baseplane : Image(1, 1), path("baseplane.exr")),
                      "baseplane.exr");
  staged.emplace_back(write_png_staged(r.final_image, path("final.png")), "final.png");
  nlohmann::json report = make_report(p, r);
  for (const auto& [k, v] : extra.items()) report[k] = v;
  nlohmann::json manifest = nlohmann::json::object();
  for (const auto& [tmp, name] : staged) manifest[name] = file_digest(tmp);
  report["outputs"] = manifest;
  staged.emplace_back(write_text_staged(path("report.json"), report.dump(2) + "\n"), "report.json");
  CriticalSection cs;
  for (const auto& [tmp, name] : staged) commit(tmp, path(name.c_str()));
}

}  // namespace ppconv
