// ppconv — the golden model's threads: one call runs work on this thread and threads - 1 more.
#pragma once
#include <algorithm>
#include <exception>
#include <functional>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace ppconv {

// work(t) for t = 0 .. threads - 1, t = 0 on this thread and each other t on a thread of its own;
// a thread the system refuses has its t run here, after the others have started. An exception of
// one (bad_alloc) is rethrown here once every thread is joined.
inline void run_threads(int threads, const std::function<void(int)>& work) {
  std::mutex m;
  std::exception_ptr first;
  const auto guarded = [&](int t) {
    try {
      work(t);
    } catch (...) {
      std::lock_guard<std::mutex> lock(m);
      if (!first) first = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  int t = 1;
  try {
    for (; t < threads; ++t) pool.emplace_back(guarded, t);
  } catch (const std::system_error&) {
  }
  for (int u = t; u < threads; ++u) guarded(u);
  guarded(0);
  for (auto& th : pool) th.join();
  if (first) std::rethrow_exception(first);
}

// f(begin, end) over [0, n) in `threads` contiguous chunks, one thread each (0: every hardware
// thread): when each chunk writes only its own part, the result does not depend on the number.
template <class F>
void parallel_chunks(long n, int threads, const F& f) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  const int T = int(std::max(1L, std::min<long>(threads, n)));
  run_threads(T, [&](int t) { f(n * t / T, n * (t + 1) / T); });
}

}  // namespace ppconv
