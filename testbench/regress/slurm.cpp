#include "regress/slurm.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <stdexcept>

#include "support/atomic_file.h"

namespace ppconv::regress {

namespace fs = std::filesystem;

namespace {

std::string sh_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

}  // namespace

int run_capture(const std::vector<std::string>& argv_s, std::string* out, std::string* err) {
  int po[2], pe[2];
  if (pipe(po) != 0) return -1;
  if (pipe(pe) != 0) {
    close(po[0]);
    close(po[1]);
    return -1;
  }
  std::vector<std::string> a = argv_s;
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    dup2(po[1], 1);
    dup2(pe[1], 2);
    close(po[0]);
    close(pe[0]);
    close(po[1]);
    close(pe[1]);
    const int fi = open("/dev/null", O_RDONLY);
    if (fi >= 0) dup2(fi, 0);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  close(po[1]);
  close(pe[1]);
  std::string o, e;
  struct pollfd fds[2] = {{po[0], POLLIN, 0}, {pe[0], POLLIN, 0}};
  int open_n = 2;
  char buf[4096];
  while (open_n > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n > 0) (i == 0 ? o : e).append(buf, size_t(n));
      else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_n;
      }
    }
  }
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  if (out) *out = o;
  if (err) *err = e;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string slurm_submit(const std::string& out, const std::string& exe, const std::string& name, int submission,
                         int shards, const SlurmOptions& opt, int* ended_status) {
  const fs::path dir = fs::absolute(out) / "slurm";
  fs::create_directories(dir);
  const std::string script = (dir / ("shard-" + std::to_string(submission) + ".sh")).string();
  const std::string text =
      "#!/bin/sh\n"
      "# ppconv regress: submission " + std::to_string(submission) + " of " + fs::absolute(out).string() +
      ", one shard per array task (written by ppconv regress --slurm)\n"
      "exec " + sh_quote(exe) + " regress --run-shard \"$SLURM_ARRAY_TASK_ID\" --submission " + std::to_string(submission) +
      " --out " + sh_quote(fs::absolute(out).string()) + " --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n";
  write_text_atomic(script, text);
  chmod(script.c_str(), 0755);
  std::vector<std::string> argv = {"sbatch", "--parsable", "--array=0-" + std::to_string(shards - 1),
                                   "--job-name=ppconv-regress-" + name,
                                   "--output=" + (dir / (std::to_string(submission) + "-%a.out")).string(),
                                   "--chdir=" + fs::absolute(out).string(),
                                   "--cpus-per-task=" + std::to_string(opt.cpus_per_task)};
  if (!opt.partition.empty()) argv.push_back("--partition=" + opt.partition);
  argv.insert(argv.end(), opt.sbatch_args.begin(), opt.sbatch_args.end());
  if (opt.wait) argv.push_back("--wait");
  argv.push_back(script);
  std::string o, e;
  const int rc = run_capture(argv, &o, &e);
  if (rc < 0 || rc == 127) throw std::runtime_error("cannot run sbatch (is Slurm installed and on PATH?)");
  // --parsable prints "JOBID" or "JOBID;CLUSTER" first, even with --wait
  std::string id = trim(o);
  const auto nl = id.find('\n');
  if (nl != std::string::npos) id = id.substr(0, nl);
  const auto semi = id.find(';');
  if (semi != std::string::npos) id = id.substr(0, semi);
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch failed (exit " + std::to_string(rc) + "): " + trim(e.empty() ? o : e));
  if (ended_status) *ended_status = rc;
  return id;
}

std::string slurm_task_state(const std::string& job_id, int task) {
  if (job_id.empty()) return "";
  std::string o, e;
  const int rc = run_capture({"squeue", "-h", "-r", "-j", job_id, "-o", "%i %T"}, &o, &e);
  if (rc != 0) return "";
  const std::string want = job_id + "_" + std::to_string(task);
  size_t pos = 0;
  while (pos < o.size()) {
    const size_t nl = o.find('\n', pos);
    const std::string line = o.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? o.size() : nl + 1;
    const auto sp = line.find(' ');
    if (sp != std::string::npos && line.substr(0, sp) == want) return trim(line.substr(sp + 1));
  }
  return "";
}

}  // namespace ppconv::regress
