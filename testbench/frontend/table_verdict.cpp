#include "frontend/table_verdict.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "frontend/data_dir.h"

namespace ppconv {

using nlohmann::json;

namespace {

json verdict(const std::string& against, size_t compared, const std::vector<std::string>& mismatches) {
  json m = json::array();
  for (size_t i = 0; i < mismatches.size() && i < 10; ++i) m.push_back(mismatches[i]);
  json v = {{"result", !mismatches.empty() ? "mismatch" : compared ? "match" : "not compared"},
            {"against", against},
            {"compared", compared},
            {"mismatch_count", mismatches.size()},
            {"mismatches", m}};
  if (!compared) v["reason"] = "no row was measured (rtl: no built configuration serves them)";
  return v;
}

json read_expected(const std::string& table, std::string* where) {
  const std::string dir = find_data_dir("vectors");
  if (dir.empty()) throw std::runtime_error("the vectors/ folder is neither beside the install prefix nor in the source tree");
  *where = (std::filesystem::path(dir) / table / "expected.json").string();
  std::ifstream in(*where);
  if (!in) throw std::runtime_error("cannot read " + *where);
  return json::parse(in);
}

}  // namespace

json table_verdict(int n, const json& rows, double memory_cycle_ns) {
  std::vector<std::string> bad;
  if (n == 1 || n == 2) {
    std::string where;
    const json expected = read_expected(n == 1 ? "table1" : "table2", &where);
    for (const auto& e : expected) {
      const json* got = nullptr;
      for (const auto& g : rows)
        if (g["time"] == e["time"] && g["location"] == e["location"] && g["pipe"] == e["pipe"]) got = &g;
      const std::string at = "time " + e["time"].dump() + " " + e["location"].get<std::string>() + " pipe " + e["pipe"].dump();
      if (!got) bad.push_back(at + ": no cell");
      else if ((*got)["value"] != e["value"])
        bad.push_back(at + ": the paper has " + e["value"].dump() + ", the simulation " + (*got)["value"].dump());
    }
    if (rows.size() != expected.size())
      bad.push_back("the simulation has " + std::to_string(rows.size()) + " cells, the paper " +
                    std::to_string(expected.size()));
    return verdict(where, expected.size(), bad);
  }
  if (n == 3) {
    size_t compared = 0;
    for (const auto& r : rows) {
      if (r.contains("not_measured")) continue;  // (rtl: a row no built configuration serves)
      const std::string at = "V " + r["V"].dump() + " N_p " + r["Np"].dump();
      for (const char* k : {"j_delay", "k_delay", "left_folding_delay", "folding_delay"}) {
        ++compared;
        if (r[k] != r["formula"][k])
          bad.push_back(at + ": " + k + " measured " + r[k].dump() + ", the paper's formula " + r["formula"][k].dump());
      }
      if (r.contains("tap_paths_consistent") && !r["tap_paths_consistent"].get<bool>())
        bad.push_back(at + ": the taps on one path wait unalike");
    }
    return verdict("the paper's Table 3 formulas (j-delay V/N_p, k-delay V^2/N_p, left folding V/N_p, folding 1)",
                   compared, bad);
  }
  // Table 4: the paper's values are for T_m = 8 ns
  if (std::fabs(memory_cycle_ns - 8.0) > 1e-12)
    return {{"result", "not compared"},
            {"reason", "the paper's Table 4 is for T_m = 8 ns"},
            {"compared", 0},
            {"mismatch_count", 0},
            {"mismatches", json::array()}};
  std::string where;
  const json expected = read_expected("table4", &where);
  for (const auto& e : expected) {
    const json* got = nullptr;
    for (const auto& g : rows)
      if (g["frames_per_s"] == e["frames_per_s"] && g["Np"] == e["Np"]) got = &g;
    const std::string at = "N_f " + e["frames_per_s"].dump() + " N_p " + e["Np"].dump();
    if (!got) bad.push_back(at + ": no entry");
    else if ((*got)["Vmax"] != e["Vmax"])
      bad.push_back(at + ": the paper has V " + e["Vmax"].dump() + ", the read-period model " + (*got)["Vmax"].dump());
  }
  return verdict(where + " (the read-period model, equation 15)", expected.size(), bad);
}

}  // namespace ppconv
