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

// Writes the four outputs to dir (created if missing), each atomically.
void write_outputs(const Prepared& p, const RenderRun& r, const std::string& dir);

}  // namespace ppconv
