// ppconv regress — a regression matrix (README "The regression"): a TOML file whose [axes] table
// names each axis and lists its values, [[exclude]] and [[include]] rules, and [[expect]] entries
// saying what each combination must show. Expanding it gives the runs, each one `ppconv render`
// (or `ppconv table`) child process, validated and costed before any of them starts.
#pragma once
#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ppconv::regress {

// What a run must show. Unset fields are not checked.
struct Expect {
  std::optional<bool> bit_exact;          // the cross-check against golden-fixed held (tlm, cycle, rtl)
  std::optional<double> psnr_min_db;      // the final image against golden-float's, at least this
  std::optional<long> cycles;             // the frame's cycles equal this measurement
  bool cycles_estimate = false;           // the frame's cycles equal `render --estimate`'s
  std::optional<std::string> cycles_equal_level;  // equal to the run at this level with the same other axes
  std::optional<bool> fault_caught;       // with a fault: the cross-check failed (exit 1)
  std::vector<int> exit_status;           // the child's allowed exit statuses (default: 0)
  bool exit_ok(int status) const {
    return exit_status.empty() ? status == 0
                               : std::find(exit_status.begin(), exit_status.end(), status) != exit_status.end();
  }
  std::string exit_text() const;          // "0", "0 or 1"
  nlohmann::json table = nullptr;         // table runs: each object must match an entry of the JSON
  std::optional<double> time_limit_s;     // killed after this long (default: from the estimate)
  nlohmann::json to_json() const;
};

struct Run {
  std::string id;                         // unique, deterministic, a folder name
  std::string kind = "render";            // render | table
  // render
  std::string scene;                      // builtin:NAME or an absolute path
  std::string level;
  std::vector<std::string> sets;          // section.key=value, in axis order
  std::string fault;                      // "" none
  // table
  int table = 0;
  std::vector<std::string> table_args;
  // the axes' values that made it (for matching and reports): axis -> its value's label
  std::map<std::string, std::string> axes;
  Expect expect;
  // from the estimate
  double est_time_s = 0;
  uint64_t est_memory_bytes = 0;
  std::optional<long> est_cycles;
  std::string skip;                       // non-empty: not run, and why (no rtl configuration serves it)
  // the child's command line after the program (render ... --out RUN_DIR is added by the runner)
  std::vector<std::string> args() const;
  double time_limit_s() const;
  nlohmann::json to_json() const;
  static Run from_json(const nlohmann::json& j);
};

struct Matrix {
  std::string file;                       // as given
  std::string name;                       // `name`, or the file's stem
  std::string description;
  std::vector<Run> runs;                  // in the matrix's order
};

// Parses, expands and validates MATRIX (every scene loaded and elaborated, every level, fault and
// expectation checked, every run estimated); throws InputError naming the file and the field.
Matrix load_matrix(const std::string& path);

}  // namespace ppconv::regress
