#include "levels/tables.h"

#include <sstream>

namespace ppconv {

using nlohmann::json;

std::string format_table(int n, const json& t) {
  std::ostringstream os;
  auto cell = [](const json& v) {
    std::string s;
    if (v.size() == 1) return v[0].get<std::string>();
    s = "(";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i].get<std::string>();
    return s + ")";
  };
  if (n == 1 || n == 2) {
    os << (n == 1 ? "Table 1: data flow of the i-direction 1D convolution (V = N_p = 4, M = 3), from the cycle level's registers\n"
                  : "Table 2: resampling and sheared positions (i-direction), from the cycle level's registers\n");
    os << "time  location  pipe 0                 pipe 1                 pipe 2                 pipe 3\n";
    for (size_t r = 0; r < t.size(); r += 4) {
      char head[32];
      std::snprintf(head, sizeof head, "%-5d %-9s", t[r]["time"].get<int>(), t[r]["location"].get<std::string>().c_str());
      os << head;
      for (int p = 0; p < 4; ++p) {
        char c[64];
        std::snprintf(c, sizeof c, " %-22s", cell(t[r + size_t(p)]["value"]).c_str());
        os << c;
      }
      os << "\n";
    }
    if (n == 1)
      os << "(p, q, r) = p W1 + q W2 + r W3 with W1 = 1, W2 = 128, W3 = 128^2.\n"
            "Note: at time 5, W0-D follows equation 12, (0 + 0 + 1) mod 4 puts v001 in bank 1: the row reads\n"
            "v301 v001 v101 v201; the copy of the paper prints v001 v101 v201 v301.\n";
  } else if (n == 3) {
    const bool rtl = !t.empty() && t[0].value("level", "") == "rtl";
    os << "Table 3: delays measured on the elaborated design" << (rtl ? ", the Verilog core (rtl level)" : "")
       << " (units of T_m), beside the paper's formulas\n"
          "(j-, k-delay: a chain's partial sum from stage 0 to stage 1, by its tag; left folding: what a tap waits on\n"
          " its path across the row's wrap beyond one that does not wrap; folding: an impulse through the folding-delay\n"
          " registers)\n";
    os << "   V  N_p | j-delay (V/N_p) | k-delay (V^2/N_p) | left folding (V/N_p) | folding (1)\n";
    for (const auto& r : t) {
      char line[200];
      if (r.contains("not_measured")) {
        std::snprintf(line, sizeof line, "%4d %4d | not measured at the rtl level: %s\n", r["V"].get<int>(),
                      r["Np"].get<int>(), r["not_measured"].get<std::string>().c_str());
        os << line;
        continue;
      }
      std::snprintf(line, sizeof line, "%4d %4d | %6ld (%6d)  | %8ld (%8ld) | %8ld (%6d)      | %3ld (1)\n", r["V"].get<int>(),
                    r["Np"].get<int>(), r["j_delay"].get<long>(), r["formula"]["j_delay"].get<int>(),
                    r["k_delay"].get<long>(), r["formula"]["k_delay"].get<long>(), r["left_folding_delay"].get<long>(),
                    r["formula"]["left_folding_delay"].get<int>(), r["folding_delay"].get<long>());
      os << line;
    }
  } else if (n == 4) {
    bool whole = false;
    for (const auto& r : t) whole |= r.contains("Vmax_whole_frame");
    os << "Table 4: maximum volume dimension V for a frame rate. Paper's model: equation 15 with the read cycles\n"
          "per voxel counted in simulation (1/N_p), rounded to the nearest integer as the paper does"
       << (whole ? "; in brackets,\n"
                   "the largest V (a multiple of N_p) whose whole measured frame (register writes, preamble, reads, drain)\n"
                   "fits 1/N_f\n"
                 : "\n");
    os << "N_f \\ N_p";
    for (int np : {2, 4, 8, 16, 32, 64}) os << "\t" << np;
    os << "\n";
    for (int nf : {30, 20, 10}) {
      os << nf;
      for (const auto& r : t)
        if (r["frames_per_s"].get<int>() == nf) {
          os << "\t" << r["Vmax"].get<int>();
          if (r.contains("Vmax_whole_frame")) os << " [" << r["Vmax_whole_frame"].get<int>() << "]";
        }
      os << "\n";
    }
  }
  return os.str();
}

}  // namespace ppconv
