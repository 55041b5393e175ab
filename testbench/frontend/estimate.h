// ppconv — what a run will cost, before it starts (`ppconv render SCENE --estimate --json`, the
// regression's sharding): its cycles (exact: the driver's register writes and the frame timing
// of modules/core_timing.h, the sums the tlm level annotates and the cycle level measures), its
// wall time and its peak memory (models calibrated on this project's own measurements, see
// estimate.cpp). A front door that refuses runs up front should call this too.
#pragma once
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "levels/job.h"

namespace ppconv {

struct Estimate {
  std::string level;
  std::optional<long> cycles;      // the frame's cycles (tlm, cycle, rtl); none for the golden levels
  uint64_t voxels = 0;             // voxels streamed per frame
  double time_s = 0;               // the whole run's wall time (with the golden-float comparison)
  uint64_t memory_bytes = 0;       // its peak resident memory
  std::string rtl_configuration;   // rtl: the verilated configuration that serves it
  nlohmann::json to_json() const;
};

// For `level` (one of available_levels()); throws InputError for what the level cannot run (an rtl
// scene no built configuration serves, a driver refusal), as the run itself would.
Estimate estimate_run(const Prepared& p, const std::string& level);

}  // namespace ppconv
