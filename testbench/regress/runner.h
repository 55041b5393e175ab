// ppconv regress — running runs: each one `ppconv render` (or `ppconv table`) child process in a
// process group of its own, in its own folder (OUT/runs/ID: the render's outputs and report.json,
// stdout.txt, stderr.txt, and result.json, the verdict), at most `jobs` at a time, the slowest
// (by estimate) first. A child that crashes, is killed or outlives its time limit is a failed run
// with its reason; it never takes the others down.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "regress/matrix.h"

namespace ppconv::regress {

struct RunnerOptions {
  std::string exe;        // the ppconv binary the children run
  std::string out;        // OUT
  int jobs = 1;
  bool progress = true;   // one line per finished run on stderr
};

// Runs `runs` (their order does not matter: they start slowest first) and writes each one's
// result.json. Returns false when the runner was interrupted (SIGINT, SIGTERM: the children are
// stopped and their runs left without a result); `*signal_out` then holds the signal.
bool execute(const std::vector<Run>& runs, const RunnerOptions& opt, int* signal_out);

// The verdict of one finished child, from its exit status and its outputs (no cross-run checks).
nlohmann::json evaluate(const Run& r, const std::string& run_dir, int exit_status, int term_signal, bool timed_out,
                        double wall_s, uint64_t child_max_rss);

// OUT/runs/ID
std::string run_dir(const std::string& out, const Run& r);

// The name of a signal (SIGKILL), or "signal N".
std::string signal_name(int sig);

}  // namespace ppconv::regress
