// ppconv — progress of a long run on stderr: what is done of how much, the rate and the time
// left. On a terminal one line that updates in place (twice a second); otherwise a plain line
// every 10 s. Nothing for a run that ends within its first two seconds.
#pragma once
#include <chrono>
#include <cstdint>
#include <string>

namespace ppconv {

class Progress {
 public:
  // what: "cycle", "tlm", ...; unit: "cycles", "slices"; total: 0 if unknown.
  Progress(std::string what, std::string unit, uint64_t total, bool enabled);
  ~Progress() { finish(); }
  void update(uint64_t done);
  void finish();  // ends the updating line (a newline on a terminal)
  // Once the rate is measured (after about a second), a run whose remaining time exceeds
  // `limit_s` says so once: how long, and that Ctrl-C stops it.
  void warn_if_longer_than(double limit_s) { warn_s_ = limit_s; }

 private:
  std::string what_, unit_;
  uint64_t total_;
  bool enabled_, tty_, printed_ = false, finished_ = false, warned_ = false;
  double warn_s_ = -1;
  std::chrono::steady_clock::time_point t0_, last_;
};

// "1 min 05 s", "12.3 s"
std::string format_duration(double s);

}  // namespace ppconv
