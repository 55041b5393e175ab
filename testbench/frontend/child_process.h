// ppconv — what the commands that run ppconv children and gnuplot share (ppconv bench, ppconv
// report, ppconv regress): this program's path, a child process with its stdout and stderr in a
// scratch folder, gnuplot on a script, and the run's date and load for the records.
#pragma once
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/atomic_file.h"
#include "support/interrupt.h"

extern char** environ;

namespace ppconv {

inline std::string self_exe() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot read /proc/self/exe: " + ec.message());
  return p.string();
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return b;
}

inline std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

inline bool have_gnuplot() {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  for (std::string d; std::getline(ss, d, ':');)
    if (!d.empty() && access((std::filesystem::path(d) / "gnuplot").c_str(), X_OK) == 0) return true;
  return false;
}

struct ChildExit {
  int code = 0;             // exit status, or 128 + the signal that ended it
  uint64_t maxrss = 0;      // its own peak RSS (wait4)
  std::string stderr_text;  // what it wrote on stderr
  bool interrupted = false; // this program was interrupted: the child was stopped (SIGTERM)
};

// Runs args[0] with args, its stdout and stderr in scratch/stdout.txt and scratch/stderr.txt, and
// waits for it. With stop_on_interrupt, a SIGINT or SIGTERM of this program stops the child too.
inline ChildExit run_child(std::vector<std::string> args, const std::filesystem::path& scratch,
                           bool stop_on_interrupt) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out_path = (scratch / "stdout.txt").string(), err_path = (scratch / "stderr.txt").string();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0].c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0]);
  ChildExit r;
  int status = 0;
  struct rusage ru {};
  for (;;) {
    const pid_t w = wait4(pid, &status, stop_on_interrupt ? WNOHANG : 0, &ru);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) throw std::runtime_error("waiting for " + args[0] + " failed");
    if (stop_on_interrupt && interrupted()) {
      kill(pid, SIGTERM);
      while (wait4(pid, &status, 0, &ru) < 0 && errno == EINTR) {
      }
      r.interrupted = true;
      break;
    }
    if (w == 0) usleep(10000);
  }
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.maxrss = uint64_t(ru.ru_maxrss) * 1024;
  r.stderr_text = read_text(err_path);
  return r;
}

// Runs gnuplot on dir/plot.gp (which writes tmp_png, temp_name(png)), publishes tmp_png as png
// and removes dir; throws with gnuplot's stderr when it fails.
inline void run_gnuplot(const std::filesystem::path& dir, const std::string& tmp_png, const std::string& png) {
  const std::string cmd = "gnuplot '" + (dir / "plot.gp").string() + "' 2>'" + (dir / "gnuplot.err").string() + "'";
  const int rc = std::system(cmd.c_str());
  const std::string err = read_text(dir / "gnuplot.err");
  std::error_code ec;
  if (rc != 0 || !std::filesystem::exists(tmp_png)) {
    std::filesystem::remove(tmp_png, ec);
    std::filesystem::remove_all(dir, ec);
    throw std::runtime_error("gnuplot failed: " + err);
  }
  commit(tmp_png, png);
  std::filesystem::remove_all(dir, ec);
}

}  // namespace ppconv
