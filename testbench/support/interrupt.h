// ppconv — SIGINT and SIGTERM: a run stops within a second, says where it stopped, publishes no
// partial output and exits 130 (SIGINT) or 143 (SIGTERM).
//
// The handler only records the signal. The levels that can stop cleanly poll interrupted() (the
// cycle level between slices of simulated time: it closes its waves, so that GTKWave opens what
// was simulated, and throws Interrupted). A watchdog thread covers every other phase: if the run
// has not stopped `grace` after the signal (a golden level in the middle of a frame), it removes
// the temporaries registered here (no partial file stays behind), prints where the run was
// (set_phase) and exits with 128 + the signal. A second signal exits at once the same way.
#pragma once
#include <stdexcept>
#include <string>

namespace ppconv {

void install_interrupt_handling(double grace_s = 0.5);
int interrupt_signal();  // 0, SIGINT or SIGTERM
inline bool interrupted() { return interrupt_signal() != 0; }
int interrupt_exit_status();  // 128 + the signal (130, 143)
// In a forked child: forget a signal the parent had received (the child starts clean).
void interrupt_reset_in_child();

// What the run is doing (printed by the watchdog if it has to stop the run itself).
void set_phase(const std::string& what);

// Files a run has under a temporary name: removed if the run is interrupted.
void register_temporary(const std::string& path);
void unregister_temporary(const std::string& path);
// Removes them now (the front door, on its way out after an Interrupted).
void remove_temporaries();

// The run is stopping by itself (an Interrupted is on its way to main): the watchdog waits.
void acknowledge_interrupt();

// While one is alive the watchdog waits (a dump being closed, the outputs being renamed into
// place): the process ends after it, with the set whole.
class CriticalSection {
 public:
  CriticalSection();
  ~CriticalSection();
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;
};

// While one is alive the run polls interrupted() itself, often (the cycle level between its steps
// of simulated time): after a signal the watchdog waits for it to stop by itself (up to 30 s, as
// for a CriticalSection) instead of stopping it after the grace, so that a loaded machine, on
// which one step may outlast the grace, still gets the waves closed and the message saying where.
class InterruptPoller {
 public:
  InterruptPoller();
  ~InterruptPoller();
  InterruptPoller(const InterruptPoller&) = delete;
  InterruptPoller& operator=(const InterruptPoller&) = delete;
};

// Thrown by a level that stopped cleanly on a signal; `where` says where (cycle, slice).
class Interrupted : public std::runtime_error {
 public:
  // (it tells the watchdog that the run is stopping by itself: it then waits for it, up to 30 s)
  Interrupted(int sig, const std::string& where) : std::runtime_error(where), sig_(sig) { acknowledge_interrupt(); }
  int signal() const { return sig_; }

 private:
  int sig_;
};

}  // namespace ppconv
