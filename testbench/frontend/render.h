// ppconv — the front door every model level shares: scene -> elaborated configuration (prepare)
// -> render at a level (levels/levels.h) -> outputs (final.exr, baseplane.exr, final.png,
// report.json).
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "frontend/scene.h"
#include "levels/levels.h"

namespace ppconv {

// Loads the volume, factorises the view, elaborates M (equation 2 for the aa- kernels) and the
// configuration. Throws InputError for bad input.
Prepared prepare(const Scene& scene);

nlohmann::json make_report(const Prepared& p, const RenderRun& r);

// The outputs render writes, report.json last.
inline constexpr const char* kOutputNames[] = {"final.exr", "baseplane.exr", "final.png", "report.json"};
// Checks, before any work, that `dir` is (or can be created as) a writable folder whose output
// names are free or regular files; InputError(dir, "--out", ...) otherwise.
void check_output_folder(const std::string& dir);

// Writes the four outputs to dir (created if missing), each atomically; `extra` is merged into the
// report (the run's metadata and resolved scene, report_meta.h).
void write_outputs(const Prepared& p, const RenderRun& r, const std::string& dir,
                   const nlohmann::json& extra = nlohmann::json::object());

}  // namespace ppconv
