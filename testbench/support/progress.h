// ppconv — progress of a long run on stderr: what is done of how much, the rate and the time
// left. On a terminal one line that updates in place (twice a second); otherwise a plain line
// every 10 s. Nothing for a run that ends within its first two seconds (PPCONV_PROGRESS_AFTER_S
// sets that limit, for the tests).
#pragma once
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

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
  // The total is the exact count ("12 of 256 slices"), not a bound ("of at most").
  void exact_total() { exact_ = true; }
  // The work began at t0 (before this Progress was made): the elapsed time and the rate count from it.
  void started_at(std::chrono::steady_clock::time_point t0) { t0_ = last_ = t0; }

 private:
  std::string what_, unit_;
  uint64_t total_;
  bool enabled_, tty_, printed_ = false, finished_ = false, warned_ = false, exact_ = false;
  double warn_s_ = -1, after_s_ = 2.0;
  std::chrono::steady_clock::time_point t0_, last_;
};

// While one is alive, a thread samples the work meter (support/work_meter.h: the phases the
// golden renderers count, which cannot print themselves) every 25 ms and prints each phase's
// progress as a Progress does (after two seconds, the rate, the time left). Disabled: nothing.
class ProgressWatch {
 public:
  explicit ProgressWatch(bool enabled);
  ~ProgressWatch();
  ProgressWatch(const ProgressWatch&) = delete;
  ProgressWatch& operator=(const ProgressWatch&) = delete;

 private:
  void run();
  uint64_t seen0_ = 0;  // the work meter's generation when the watch was made (before its thread
                        // runs: a phase that begins before the thread's first look is still its)
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

// "1 min 05 s", "12.3 s"
std::string format_duration(double s);

}  // namespace ppconv
