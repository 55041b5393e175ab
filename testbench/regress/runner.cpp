#include "regress/runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "support/atomic_file.h"

namespace ppconv::regress {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

volatile sig_atomic_t g_stop = 0;
void on_signal(int sig) { g_stop = sig; }

std::string read_file(const std::string& path, size_t max = 1 << 20) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::string s(max, '\0');
  in.read(&s[0], std::streamsize(max));
  s.resize(size_t(in.gcount()));
  return s;
}

// The last non-empty line of a text (the child's error line).
std::string last_line(const std::string& text) {
  std::string line, last;
  std::istringstream is(text);
  while (std::getline(is, line))
    if (!line.empty()) last = line;
  if (last.size() > 400) last = last.substr(0, 400) + "...";
  return last;
}

struct Child {
  const Run* run = nullptr;
  pid_t pid = -1;
  std::chrono::steady_clock::time_point start;
  bool timed_out = false;
  std::chrono::steady_clock::time_point term_sent;
  bool killed = false;
};

pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const std::string& dir) {
  std::vector<std::string> argv_s = {exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    setpgid(0, 0);  // its own process group: a time limit stops it and everything it forked
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // and it does not outlive a runner killed with SIGKILL
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    const int fo = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fe = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fi = open("/dev/null", O_RDONLY);
    if (fo < 0 || fe < 0 || fi < 0) _exit(126);
    dup2(fi, 0);
    dup2(fo, 1);
    dup2(fe, 2);
    close(fi);
    close(fo);
    close(fe);
    execv(exe.c_str(), argv.data());
    const std::string m = "ppconv regress: cannot run " + exe + ": " + std::strerror(errno) + "\n";
    (void)!write(2, m.data(), m.size());
    _exit(127);
  }
  setpgid(pid, pid);  // (both sides, so that it holds before either proceeds)
  return pid;
}

std::string fmt_num(double v, int prec = 3) {
  std::ostringstream os;
  os.precision(prec);
  os << std::fixed << v;
  return os.str();
}

}  // namespace

std::string signal_name(int sig) {
  switch (sig) {
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGHUP: return "SIGHUP";
    case SIGPIPE: return "SIGPIPE";
    case SIGXCPU: return "SIGXCPU";
    default: return "signal " + std::to_string(sig);
  }
}

std::string run_dir(const std::string& out, const Run& r) { return (fs::path(out) / "runs" / r.id).string(); }

json evaluate(const Run& r, const std::string& dir, int exit_status, int term_signal, bool timed_out, double wall_s,
              uint64_t child_max_rss) {
  json res = {{"id", r.id},
              {"wall_s", wall_s},
              {"estimate_s", r.est_time_s},
              {"time_limit_s", r.time_limit_s()},
              {"exit_status", exit_status >= 0 ? json(exit_status) : json(nullptr)},
              {"signal", term_signal ? json(signal_name(term_signal)) : json(nullptr)},
              {"max_rss_bytes", child_max_rss},
              {"estimate_memory_bytes", r.est_memory_bytes}};
  json checks = json::array();
  std::string reason;
  auto check = [&](const std::string& name, bool ok, const std::string& detail) {
    checks.push_back({{"check", name}, {"ok", ok}, {"detail", detail}});
    if (!ok && reason.empty()) reason = name + ": " + detail;
  };
  const std::string err_line = last_line(read_file(dir + "/stderr.txt"));
  const std::string out_text = read_file(dir + "/stdout.txt");
  if (timed_out) {
    reason = "hung: killed after its time limit of " + fmt_num(r.time_limit_s(), 1) + " s (estimate " +
             fmt_num(r.est_time_s, 2) + " s)";
  } else if (term_signal) {
    reason = "crashed or killed: " + signal_name(term_signal) + (err_line.empty() ? "" : " (stderr: " + err_line + ")");
  } else if (exit_status == 127 || exit_status == 126) {
    reason = "could not start: " + err_line;
  }
  if (!reason.empty()) {
    res["status"] = "fail";
    res["reason"] = reason;
    res["checks"] = checks;
    return res;
  }
  json report;
  if (r.kind == "render") {
    try {
      std::ifstream in(dir + "/report.json");
      if (in) report = json::parse(in);
    } catch (const std::exception&) {
      report = nullptr;
    }
    if (report.is_object()) {
      res["cycles"] = report.value("cycles", json(nullptr));
      if (report.contains("error_vs_golden_float") && report["error_vs_golden_float"].is_object())
        res["psnr_db"] = report["error_vs_golden_float"].value("psnr_db", json(nullptr));
      if (report.contains("cross_check")) res["cross_check"] = report["cross_check"].value("result", "");
      if (report.contains("peak_rss_bytes")) res["peak_rss_bytes"] = report["peak_rss_bytes"];
    }
  }
  const bool fault_run = r.kind == "render" && !r.fault.empty() && r.expect.fault_caught.value_or(false);
  if (r.kind == "table") {
    const bool exit_ok = r.expect.exit_ok(exit_status);
    check("exit status", exit_ok,
          "exit " + std::to_string(exit_status) + (exit_ok ? "" : ", expected " + r.expect.exit_text()) +
              (!exit_ok && !err_line.empty() ? " (stderr: " + err_line + ")" : ""));
    if (!r.expect.table.is_null() && exit_ok) {
      json t;
      try {
        t = json::parse(out_text);
      } catch (const std::exception& e) {
        t = nullptr;
      }
      if (t.is_object() && t.contains("rows")) t = t["rows"];  // {table, rows, verdict}, or the rows alone
      if (!t.is_array()) {
        check("table", false, "the table's JSON (stdout.txt) is not a list of rows");
      } else {
        for (const auto& want_e : r.expect.table) {
          bool found = false;
          for (const auto& e : t) {
            bool all = e.is_object();
            for (auto it = want_e.begin(); all && it != want_e.end(); ++it) all = e.contains(it.key()) && e[it.key()] == it.value();
            if (all) found = true;
          }
          check("table", found, (found ? "holds " : "holds no entry ") + want_e.dump());
        }
      }
    }
  } else if (fault_run) {
    // the fault must be caught: the cross-check fails, the run exits 1 with its mismatch
    const bool caught = exit_status == 1 && report.is_object() && report.contains("failure");
    std::string detail;
    if (caught) detail = "caught: " + report["failure"].get<std::string>();
    else if (exit_status == 0) detail = "not caught: the run passed its cross-check";
    else detail = "exit " + std::to_string(exit_status) + (err_line.empty() ? "" : ": " + err_line);
    if (detail.size() > 300) detail = detail.substr(0, 300) + "...";
    check("fault caught", caught, detail);
  } else {
    std::string why = "exit " + std::to_string(exit_status);
    if (exit_status == 1) why += ": " + last_line(out_text);
    else if (exit_status != 0 && !err_line.empty()) why += ": " + err_line;
    if (!r.expect.exit_ok(exit_status)) {
      const char* kind = exit_status == 1 ? "check failed" : exit_status == 2 ? "bad input" : exit_status == 3 ? "internal error" : "exit status";
      check(kind, false, why);
    } else {
      check("exit status", true, why);
    }
    if (exit_status == 0 && !report.is_object()) check("report", false, "no readable report.json");
    if (exit_status == 0 && report.is_object()) {
      if (r.expect.bit_exact && *r.expect.bit_exact) {
        const std::string cc = report.contains("cross_check") ? report["cross_check"].value("result", "") : "";
        check("bit-exact with golden-fixed", cc == "bit-exact", cc.empty() ? "the level has no cross-check" : "cross-check: " + cc);
      }
      if (r.expect.psnr_min_db) {
        const json pj = res.value("psnr_db", json(nullptr));
        const bool identical = pj.is_null() && report.contains("error_vs_golden_float") && report["error_vs_golden_float"].is_object();
        const bool ok = identical || (pj.is_number() && pj.get<double>() >= *r.expect.psnr_min_db);
        check("PSNR vs golden-float", ok,
              (identical ? std::string("identical") : pj.is_number() ? fmt_num(pj.get<double>(), 2) + " dB" : "none") +
                  (ok ? " >= " : " < ") + fmt_num(*r.expect.psnr_min_db, 2) + " dB");
      }
      const json cyc = report.value("cycles", json(nullptr));
      if (r.expect.cycles) {
        const bool ok = cyc.is_number_integer() && cyc.get<long>() == *r.expect.cycles;
        check("cycles", ok, cyc.dump() + (ok ? " = " : " != ") + std::to_string(*r.expect.cycles) + " (the measurement)");
      }
      if (r.expect.cycles_estimate) {
        const bool ok = cyc.is_number_integer() && r.est_cycles && cyc.get<long>() == *r.est_cycles;
        check("cycles = estimate", ok,
              cyc.dump() + (ok ? " = " : " != ") + (r.est_cycles ? std::to_string(*r.est_cycles) : "none") + " (render --estimate)");
      }
    }
  }
  res["status"] = reason.empty() ? "pass" : "fail";
  if (!reason.empty()) res["reason"] = reason;
  res["checks"] = checks;
  return res;
}

namespace {
// MemAvailable (bytes), 0 when unknown
uint64_t mem_available() {
  std::ifstream in("/proc/meminfo");
  std::string k;
  uint64_t v = 0;
  std::string unit;
  while (in >> k >> v >> unit)
    if (k == "MemAvailable:") return v * 1024;
  return 0;
}
}  // namespace

bool execute(const std::vector<Run>& runs_in, const RunnerOptions& opt, int* signal_out) {
  std::vector<const Run*> queue;
  for (const auto& r : runs_in)
    if (r.skip.empty()) queue.push_back(&r);
  // the slowest first (ties by name, so that the order is the same every time)
  std::stable_sort(queue.begin(), queue.end(), [](const Run* a, const Run* b) {
    return a->est_time_s != b->est_time_s ? a->est_time_s > b->est_time_s : a->id < b->id;
  });
  struct sigaction sa {}, old_int {}, old_term {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  g_stop = 0;
  std::vector<Child> running;
  size_t next = 0, done = 0;
  const size_t total = queue.size();
  const int jobs = std::max(1, opt.jobs);
  // runs start only while their estimated memory fits beside the running ones' (one always may)
  const uint64_t mem_budget = mem_available();
  uint64_t mem_running = 0;
  while ((next < queue.size() || !running.empty())) {
    if (g_stop) break;
    while (running.size() < size_t(jobs) && next < queue.size()) {
      if (!running.empty() && mem_budget && mem_running + queue[next]->est_memory_bytes > mem_budget) break;
      const Run& r = *queue[next++];
      const std::string dir = run_dir(opt.out, r);
      std::error_code ec;
      fs::remove_all(dir, ec);
      fs::create_directories(dir, ec);
      write_text_atomic(dir + "/run.json", r.to_json().dump(2) + "\n");
      std::vector<std::string> args = r.args();
      if (r.kind == "render") {
        args.push_back("--out");
        args.push_back(dir);
      }
      Child c;
      c.run = &r;
      c.start = std::chrono::steady_clock::now();
      c.pid = spawn(opt.exe, args, dir);
      if (c.pid < 0) {
        json res = evaluate(r, dir, 127, 0, false, 0, 0);
        res["reason"] = "could not start: fork() failed";
        write_text_atomic(dir + "/result.json", res.dump(2) + "\n");
        continue;
      }
      running.push_back(c);
      mem_running += r.est_memory_bytes;
    }
    bool reaped = false;
    for (size_t i = 0; i < running.size();) {
      Child& c = running[i];
      int st = 0;
      struct rusage ru {};
      const pid_t w = wait4(c.pid, &st, WNOHANG, &ru);
      const auto now = std::chrono::steady_clock::now();
      const double el = std::chrono::duration<double>(now - c.start).count();
      if (w == c.pid) {
        kill(-c.pid, SIGKILL);  // anything it left behind in its group
        const std::string dir = run_dir(opt.out, *c.run);
        const int code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
        const int sig = WIFSIGNALED(st) ? WTERMSIG(st) : 0;
        json res = evaluate(*c.run, dir, code, sig, c.timed_out, el, uint64_t(ru.ru_maxrss) * 1024);
        write_text_atomic(dir + "/result.json", res.dump(2) + "\n");
        ++done;
        if (opt.progress)
          std::fprintf(stderr, "regress: [%zu/%zu] %-4s %s (%.1f s)%s%s\n", done, total,
                       res["status"].get<std::string>().c_str(), c.run->id.c_str(), el,
                       res.contains("reason") ? ": " : "", res.contains("reason") ? res["reason"].get<std::string>().c_str() : "");
        mem_running -= std::min(mem_running, c.run->est_memory_bytes);
        running.erase(running.begin() + long(i));
        reaped = true;
        continue;
      }
      if (!c.timed_out && el > c.run->time_limit_s()) {
        c.timed_out = true;
        c.term_sent = now;
        kill(-c.pid, SIGTERM);
      } else if (c.timed_out && !c.killed && std::chrono::duration<double>(now - c.term_sent).count() > 2.0) {
        c.killed = true;
        kill(-c.pid, SIGKILL);
      }
      ++i;
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const int sig = g_stop;
  if (sig) {
    // interrupted: stop every child (their runs keep no result: a rerun picks them up)
    for (auto& c : running) kill(-c.pid, SIGTERM);
    const auto t0 = std::chrono::steady_clock::now();
    while (!running.empty()) {
      for (size_t i = 0; i < running.size();) {
        int st = 0;
        if (waitpid(running[i].pid, &st, WNOHANG) == running[i].pid) {
          kill(-running[i].pid, SIGKILL);
          running.erase(running.begin() + long(i));
        } else {
          ++i;
        }
      }
      if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(2))
        for (auto& c : running) kill(-c.pid, SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  if (signal_out) *signal_out = sig;
  return sig == 0;
}

}  // namespace ppconv::regress
