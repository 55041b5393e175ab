// ppconv — the paper's tables, reproduced from simulation (SPEC section 8):
//  Table 1: the i-direction data flow (W0-D, W0-c, W1-c, W2-c at times 1-5), V = N_p = 4, M = 3,
//           read from the cycle level's registers with identifier voxels and stage weights
//           1, B, B^2 so that a partial sum decodes to the voxels it holds;
//  Table 2: the resampling and sheared positions (W0-A,B, W0-a,b, W1-a,b, W2-a,b);
//  Table 3: the delays, measured by tag tracking on the delay lines of the elaborated design;
//  Table 4: the largest V per frame rate, from measured frame cycle counts (equation 15).
// Each simulation runs in a child process of its own (SystemC elaborates once per process).
#pragma once
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace ppconv {

nlohmann::json table1();
nlohmann::json table2();
// One configuration, or the sweep V in {4, 8, 16, 32, 64, 256}, N_p in {1, 2, 4, 8, 16}, N_p <= V.
nlohmann::json table3(int V = 0, int Np = 0);
nlohmann::json table4(double memory_cycle_ns = 8.0);

// Text renderings, as the paper prints them.
std::string format_table(int n, const nlohmann::json& t);

// Runs f() in a forked child and returns its JSON (throws std::runtime_error if the child fails).
nlohmann::json in_child(const std::function<nlohmann::json()>& f);

}  // namespace ppconv
