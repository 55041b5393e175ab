// ppconv — vector folders of the core's ports (README "Vector folders"): a scene run at the rtl
// level with the lock-step comparison on, recorded at every clock edge: the inputs the core
// samples (reset, the register port, frame_start), the voxel banks' images, and the core's outputs
// after each edge, so that another simulator (the Icarus testbench, testbench/icarus) can run the
// same Verilog from the same stimulus and compare bit for bit; `check_vectors` replays a folder
// on the verilated core.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "levels/job.h"

namespace ppconv {

// Writes DIR/{README.md, params.txt, meta.txt, stimulus.hex, bank<n>.hex, expected.hex}; returns
// a summary (configuration, cycles, files). Throws InputError when no built configuration serves
// the scene, or the run fails its checks (then nothing is written).
nlohmann::json write_vectors(const Prepared& p, const std::string& dir);

// Replays DIR's stimulus and banks on the verilated configuration with DIR's parameters and
// compares every edge's outputs with DIR/expected.hex: "" when they all agree, else the first
// difference ("cycle K: expected 0x..., got 0x...").
std::string check_vectors(const std::string& dir);

}  // namespace ppconv
