// ppconv — work counted where nothing can print: the golden renderers' loops (on several threads)
// name a phase and its total, and bump a count as they go; a ProgressWatch (support/progress.h) of
// the front door samples it and prints the progress line. Header-only (the golden reference links
// nothing of support): one relaxed atomic add per slice or row.
//
//   { WorkPhase phase("golden-fixed", "slices", Nk);   // the phase ends with the scope
//     for (...) { ...; work_done(); } }
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace ppconv {

struct WorkMeter {
  std::mutex m;                       // guards what, unit, total, per_unit
  std::string what, unit;             // "" when no phase runs
  uint64_t total = 0, per_unit = 1;   // the count reaches total * per_unit (per_unit: the threads
                                      // that each go through every unit, e.g. golden-float's bands)
  std::chrono::steady_clock::time_point start;  // when the phase began
  std::atomic<uint64_t> generation{0};  // bumped when a phase begins or ends
  std::atomic<uint64_t> count{0};

  struct Snapshot {
    uint64_t generation = 0;  // the generation its phase began with
    std::string what, unit;
    uint64_t total = 0, per_unit = 1;
    std::chrono::steady_clock::time_point start;
    uint64_t count = 0;  // (ended phases: the final count)
  };
  Snapshot ended;  // the phase that ended last (guarded by m): a watch that sampled too late to
                   // see it running still reports it
  Snapshot snapshot() {
    std::lock_guard<std::mutex> lock(m);
    return {generation.load(), what, unit, total, per_unit, start, 0};
  }
  Snapshot last_ended() {
    std::lock_guard<std::mutex> lock(m);
    return ended;
  }
};

inline WorkMeter& work_meter() {
  static WorkMeter meter;
  return meter;
}

inline void work_done(uint64_t n = 1) { work_meter().count.fetch_add(n, std::memory_order_relaxed); }

// One phase of work: what ("golden-float"), its unit ("slices", "rows") and how many.
class WorkPhase {
 public:
  WorkPhase(const char* what, const char* unit, uint64_t total, uint64_t per_unit = 1) {
    WorkMeter& w = work_meter();
    std::lock_guard<std::mutex> lock(w.m);
    w.what = what;
    w.unit = unit;
    w.total = total;
    w.per_unit = per_unit > 0 ? per_unit : 1;
    w.start = std::chrono::steady_clock::now();
    w.count.store(0);
    began_ = w.generation.fetch_add(1) + 1;
  }
  ~WorkPhase() {
    WorkMeter& w = work_meter();
    std::lock_guard<std::mutex> lock(w.m);
    w.ended = {began_, w.what, w.unit, w.total, w.per_unit, w.start, w.count.load()};
    w.what.clear();
    w.unit.clear();
    w.total = 0;
    w.generation.fetch_add(1);
  }
  WorkPhase(const WorkPhase&) = delete;
  WorkPhase& operator=(const WorkPhase&) = delete;

 private:
  uint64_t began_ = 0;
};

}  // namespace ppconv
