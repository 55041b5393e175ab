// ppconv — the paper's tables, reproduced from simulation (the paper's results):
//  Table 1: the i-direction data flow (W0-D, W0-c, W1-c, W2-c at times 1-5), V = N_p = 4, M = 3,
//           read from the cycle level's registers with identifier voxels and stage weights
//           1, B, B^2 so that a partial sum decodes to the voxels it holds;
//  Table 2: the resampling and sheared positions (W0-A,B, W0-a,b, W1-a,b, W2-a,b);
//  Table 3: the delays, measured by tag tracking on the data path and an impulse through the
//           folding-delay registers of the elaborated design;
//  Table 4: the largest V per frame rate, by the paper's read-period model (equation 15) with the
//           read cycles counted in simulation, and beside it the largest V whose whole measured
//           frame (reads, latency, register writes) fits.
// Each simulation runs in a child process of its own (SystemC elaborates once per process).
#pragma once
#include <array>
#include <string>

#include <nlohmann/json.hpp>

#include "modules/register_map.h"

namespace ppconv {

// rtl: from the Verilog core's table configuration (table_np4_m3_v4), its registers read by name.
nlohmann::json table1(bool rtl = false);
nlohmann::json table2();
// One configuration, or the sweep V in {4, 8, 16, 32, 64, 256}, N_p in {1, 2, 4, 8, 16}, N_p <= V.
// rtl: measured on the verilated Verilog core, each row on the first built configuration with its
// N_p, sides up to V and M >= 2 (the delays do not depend on M); a row no configuration serves
// says so ("not_measured") instead of its delays.
nlohmann::json table3(int V = 0, int Np = 0, hw::Fault fault = hw::FAULT_NONE, bool rtl = false);
// The delays of a volume of other extents: the j-delay is its row period, the k-delay its slice period.
nlohmann::json table3_extents(std::array<int, 3> dims, int Np);
// whole_frame: also the largest V whose whole frame fits (the tlm level's timing, a few seconds).
nlohmann::json table4(double memory_cycle_ns = 8.0, bool whole_frame = true);

// Text renderings, as the paper prints them.
std::string format_table(int n, const nlohmann::json& t);

}  // namespace ppconv
