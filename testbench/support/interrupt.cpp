#include "support/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <thread>

namespace ppconv {
namespace {

volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_count = 0;
std::atomic<int> g_critical{0};
std::atomic<bool> g_ack{false};
std::atomic<int> g_polling{0};  // InterruptPollers alive
std::mutex g_mu;
std::set<std::string>& temporaries() {
  static std::set<std::string> t;
  return t;
}
std::string& phase() {
  static std::string p = "starting";
  return p;
}

extern "C" void on_signal(int sig) {
  if (g_signal == 0) g_signal = sig;
  g_count = g_count + 1;
}

const char* sig_name(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "signal"; }

[[noreturn]] void stop_now(int sig) {
  std::string what;
  {
    std::lock_guard<std::mutex> lock(g_mu);
    for (const auto& t : temporaries()) {
      std::remove(t.c_str());
      std::remove((t + ".hier").c_str());  // an FST writer's hierarchy file beside its dump
    }
    temporaries().clear();
    what = phase();
  }
  std::fprintf(stderr, "ppconv: interrupted by %s during %s; no output written\n", sig_name(sig), what.c_str());
  std::fflush(stderr);
  _exit(128 + sig);
}

}  // namespace

void install_interrupt_handling(double grace_s) {
  static std::once_flag once;
  std::call_once(once, [grace_s] {
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::thread([grace_s] {
      using clock = std::chrono::steady_clock;
      while (g_signal == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      const auto t0 = clock::now();
      while (g_count < 2 && g_polling.load() == 0 && !g_ack.load() &&
             std::chrono::duration<double>(clock::now() - t0).count() < grace_s)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      // a dump being closed, the outputs being renamed, or the run stopping by itself: let it
      // finish (at most 30 s; a second signal ends it at once)
      const auto t1 = clock::now();
      while ((g_critical.load() > 0 || g_ack.load() || g_polling.load() > 0) && g_count < 2 &&
             std::chrono::duration<double>(clock::now() - t1).count() < 30)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      stop_now(g_signal);
    }).detach();
  });
}

int interrupt_signal() { return g_signal; }
void acknowledge_interrupt() { g_ack = true; }
void interrupt_reset_in_child() {
  g_signal = 0;
  g_count = 0;
  g_ack = false;
}

CriticalSection::CriticalSection() { ++g_critical; }
InterruptPoller::InterruptPoller() { ++g_polling; }
InterruptPoller::~InterruptPoller() { --g_polling; }
CriticalSection::~CriticalSection() { --g_critical; }
int interrupt_exit_status() { return g_signal ? 128 + g_signal : 0; }

void set_phase(const std::string& what) {
  std::lock_guard<std::mutex> lock(g_mu);
  phase() = what;
}

void register_temporary(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_mu);
  temporaries().insert(path);
}
void unregister_temporary(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_mu);
  temporaries().erase(path);
}
void remove_temporaries() {
  std::lock_guard<std::mutex> lock(g_mu);
  for (const auto& t : temporaries()) {
    std::remove(t.c_str());
    std::remove((t + ".hier").c_str());
  }
  temporaries().clear();
}

}  // namespace ppconv
