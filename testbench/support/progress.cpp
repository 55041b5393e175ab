#include "support/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "support/work_meter.h"

namespace ppconv {

std::string format_duration(double s) {
  char b[64];
  if (!(s >= 0) || !std::isfinite(s)) return "?";
  if (s < 60) std::snprintf(b, sizeof b, "%.1f s", s);
  else if (s < 3600) std::snprintf(b, sizeof b, "%d min %02d s", int(s) / 60, int(s) % 60);
  else std::snprintf(b, sizeof b, "%d h %02d min", int(s) / 3600, int(s) % 3600 / 60);
  return b;
}

Progress::Progress(std::string what, std::string unit, uint64_t total, bool enabled)
    : what_(std::move(what)), unit_(std::move(unit)), total_(total), enabled_(enabled), tty_(isatty(2) == 1),
      t0_(std::chrono::steady_clock::now()), last_(t0_) {
  const char* a = std::getenv("PPCONV_PROGRESS_AFTER_S");  // (the tests: a short run shows its line)
  if (a && *a) after_s_ = std::max(0.0, std::atof(a));
}

void Progress::update(uint64_t done) {
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const double el = std::chrono::duration<double>(now - t0_).count();
  if (warn_s_ >= 0 && !warned_ && el >= 1.0 && total_ > 0 && done > 0) {
    warned_ = true;
    const double left = double(total_ > done ? total_ - done : 0) * el / double(done);
    if (left > warn_s_)
      std::fprintf(stderr, "ppconv: %s: this run will take up to %s more (%llu %s at %.3g %s/s); Ctrl-C stops it\n",
                   what_.c_str(), format_duration(left).c_str(), (unsigned long long)total_, unit_.c_str(),
                   double(done) / el, unit_.c_str());
  }
  if (el < after_s_) return;
  const double since = std::chrono::duration<double>(now - last_).count();
  if (printed_ && since < (tty_ ? 0.5 : 10.0)) return;
  last_ = now;
  const double rate = el > 0 ? double(done) / el : 0;
  char line[256];
  if (total_ > 0) {
    const double left = rate > 0 ? double(total_ > done ? total_ - done : 0) / rate : -1;
    std::snprintf(line, sizeof line, "ppconv: %s: %llu of %s%llu %s (%.0f%%), %.3g %s/s, %s elapsed, %s%s left",
                  what_.c_str(), (unsigned long long)done, exact_ ? "" : "at most ", (unsigned long long)total_, unit_.c_str(),
                  100.0 * double(done) / double(total_), rate, unit_.c_str(), format_duration(el).c_str(),
                  exact_ ? "about " : "at most ", format_duration(left).c_str());
  } else {
    std::snprintf(line, sizeof line, "ppconv: %s: %llu %s, %.3g %s/s, %s elapsed", what_.c_str(),
                  (unsigned long long)done, unit_.c_str(), rate, unit_.c_str(), format_duration(el).c_str());
  }
  if (tty_) std::fprintf(stderr, "\r\033[K%s", line);
  else std::fprintf(stderr, "%s\n", line);
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (printed_ && tty_) {
    std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }
}

ProgressWatch::ProgressWatch(bool enabled) {
  seen0_ = work_meter().generation.load();
  if (enabled) thread_ = std::thread([this] { run(); });
}

ProgressWatch::~ProgressWatch() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void ProgressWatch::run() {
  WorkMeter& w = work_meter();
  uint64_t seen = seen0_;
  std::unique_ptr<Progress> p;
  WorkMeter::Snapshot phase;
  std::unique_lock<std::mutex> lock(m_);
  // When a phase has ended: its last line — the one it was showing, brought to its end, or one this
  // watch never saw running (it began and ended between two samples, or just before the watch was
  // stopped) — so that a run past the limit always shows its line, however the samples fell.
  auto settle_ended = [&] {
    const WorkMeter::Snapshot e = w.last_ended();
    const bool shown = p && e.generation == phase.generation;
    if (shown) p->update(std::min(phase.total, e.count / phase.per_unit));
    if (e.total > 0 && e.generation > seen && !shown) {
      Progress missed(e.what, e.unit, e.total, true);
      missed.exact_total();
      missed.started_at(e.start);
      missed.update(std::min(e.total, e.count / e.per_unit));
      missed.finish();
    }
    if (p) p->finish();
    p.reset();
  };
  for (;;) {
    cv_.wait_for(lock, std::chrono::milliseconds(25), [this] { return stop_; });
    if (stop_) break;
    if (w.generation.load() != seen) {  // a phase began or ended
      settle_ended();
      phase = w.snapshot();
      seen = phase.generation;
      if (!phase.what.empty() && phase.total > 0) {
        p = std::make_unique<Progress>(phase.what, phase.unit, phase.total, true);
        p->exact_total();
        p->started_at(phase.start);
      }
    }
    if (p) p->update(std::min(phase.total, w.count.load(std::memory_order_relaxed) / phase.per_unit));
  }
  if (w.generation.load() != seen) settle_ended();
  if (p) p->finish();
}

}  // namespace ppconv
