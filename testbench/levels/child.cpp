#include "levels/child.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "support/interrupt.h"

namespace ppconv {

using nlohmann::json;

json in_child(const std::function<json()>& f) {
  if (std::getenv("PPCONV_NO_FORK")) return f();  // debugging: one simulation, in this process
  // an interrupted run starts no further simulation
  if (interrupted()) throw Interrupted(interrupt_signal(), "the start of a simulation in a child process");
  std::fflush(stdout);
  std::fflush(stderr);
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe() failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork() failed");
  if (pid == 0) {
    // the child ends with its parent (an interrupted ppconv leaves no simulation running) and on
    // SIGINT / SIGTERM itself (the parent reports the interruption)
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    interrupt_reset_in_child();
    if (getppid() == 1) _exit(3);  // the parent ended before prctl
    close(fds[0]);
    int rc = 0;
    std::string out;
    try {
      out = f().dump();
    } catch (const std::exception& e) {
      out = json{{"error", e.what()}}.dump();
      rc = 3;
    } catch (...) {
      out = json{{"error", "unknown exception in the simulation"}}.dump();
      rc = 3;
    }
    size_t off = 0;
    while (off < out.size()) {
      const ssize_t n = write(fds[1], out.data() + off, out.size() - off);
      if (n <= 0) break;
      off += size_t(n);
    }
    close(fds[1]);
    _exit(rc);
  }
  close(fds[1]);
  std::string text;
  char buf[65536];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) text.append(buf, size_t(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (interrupted())
    throw Interrupted(interrupt_signal(), "a simulation in a child process (pid " + std::to_string(pid) + ", ended)");
  if (text.empty()) throw std::runtime_error("simulation child process failed");
  json j = json::parse(text);
  if (j.is_object() && j.contains("error")) throw std::runtime_error(j["error"].get<std::string>());
  return j;
}

}  // namespace ppconv
