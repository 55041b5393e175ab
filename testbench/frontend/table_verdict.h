// ppconv — the verdict of `ppconv table N`: the simulated table against the paper's, as the
// repository records it (vectors/table1, table2, table4: the paper's cells; Table 3: the paper's
// formulas). Table 4's verdict is on the paper's read-period model (equation 15 with the
// measured read cycles), at the paper's T_m = 8 ns.
#pragma once
#include <nlohmann/json.hpp>

namespace ppconv {

// {"result": "match" | "mismatch" | "not compared", "against": what, "compared": cells,
//  "mismatches": [the first 10, one line each], "mismatch_count": n, "reason": (not compared)}
nlohmann::json table_verdict(int n, const nlohmann::json& rows, double memory_cycle_ns);

}  // namespace ppconv
