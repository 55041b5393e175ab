#include "regress/command.h"

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "frontend/child_process.h"
#include "golden/error.h"
#include "regress/collect.h"
#include "regress/matrix.h"
#include "regress/plan.h"
#include "regress/runner.h"
#include "regress/slurm.h"
#include "support/atomic_file.h"

namespace ppconv::regress {

using nlohmann::json;
namespace fs = std::filesystem;

CLI::App* add_regress_command(CLI::App& app, RegressCli& o) {
  auto* c = app.add_subcommand(
      "regress",
      "Run a regression matrix (MATRIX.toml: [axes] of scenes, levels, scene keys and faults, [[exclude]], "
      "[[include]], [[expect]]): each run one ppconv render or table process in OUT/runs/ID, the slowest first; "
      "a summary table, OUT/junit.xml and OUT/summary.json; exit 0 when every run held, 1 otherwise. "
      "Into a folder that holds results of the same matrix, only the failed and missing runs run again.");
  c->add_option("MATRIX", o.matrix, "the matrix (TOML), e.g. regress/cosim.toml");
  c->add_option("--out", o.out, "the output folder (default: out/regress/NAME)");
  c->add_option("--jobs,-j", o.jobs, "runs at a time (default: the cores; with --slurm: each task's cores)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--junit", o.junit, "also write the JUnit XML here (OUT/junit.xml is always written)");
  c->add_option("--json", o.json, "also write the JSON summary here (OUT/summary.json is always written)");
  c->add_flag("--fresh", o.fresh, "rerun every run (default: keep the passed runs of an earlier run into OUT)");
  c->add_flag("--list", o.list, "print the runs with their estimates and exit, running nothing");
  c->add_flag("--quiet", o.quiet, "no line per finished run");
  c->add_option("--ppconv", o.exe, "the ppconv binary the runs use (default: this one)");
  c->add_flag("--slurm", o.slurm,
              "submit the runs as one Slurm job array (sbatch --array), a shard per task, results into OUT (a "
              "shared file system); then ppconv regress --collect OUT");
  c->add_option("--partition", o.partition, "--slurm: the partition (sbatch --partition)");
  c->add_option("--sbatch-args", o.sbatch_args,
                "--slurm: more sbatch options, one string split at spaces (repeatable), e.g. \"--time=30 --mem=2G\"");
  c->add_option("--shards", o.shards, "--slurm: array tasks (default: min(runs, 64)), runs dealt by estimated cost")
      ->check(CLI::Range(1, 100000));
  c->add_option("--cpus-per-task", o.cpus_per_task, "--slurm: cores per task, its runs at a time")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  c->add_flag("--wait", o.wait, "--slurm: wait for the array to end (sbatch --wait), then collect");
  c->add_flag("--dry-run", o.dry_run, "--slurm: write the plan and the task script, print the sbatch command, submit nothing");
  c->add_option("--collect", o.collect, "summarise the output folder DIR (after --slurm): the same table, JUnit and exit status");
  c->add_option("--run-shard", o.run_shard, "(what an array task runs) run shard K of --submission N of --out")
      ->group("");
  c->add_option("--submission", o.submission, "(with --run-shard)")->group("");
  return c;
}

namespace {

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

std::string host_name() {
  char h[256] = {0};
  gethostname(h, sizeof h - 1);
  return h;
}

void write_shard_state(const std::string& out, int sub, int k, const std::string& state, int sig, const std::string& job) {
  json j = {{"submission", sub}, {"shard", k}, {"state", state}, {"host", host_name()}, {"pid", long(getpid())},
            {"time", now_iso()}};
  if (sig) j["signal"] = signal_name(sig);
  if (!job.empty()) j["slurm_job"] = job;
  fs::create_directories(fs::path(out) / "shards");
  write_text_atomic(shard_path(out, sub, k), j.dump(1) + "\n");
}

// Runs one shard of a submission in this process; returns false when interrupted.
int run_shard(const std::string& out, int sub, int k, int jobs, bool quiet) {
  const Plan plan = read_plan(out);
  const Submission* s = nullptr;
  for (const auto& x : plan.submissions)
    if (x.number == sub) s = &x;
  if (!s) throw InputError(plan_path(out), "--submission", "no submission " + std::to_string(sub));
  if (k < 0 || k >= s->shards)
    throw InputError(plan_path(out), "--run-shard", "submission " + std::to_string(sub) + " has shards 0-" + std::to_string(s->shards - 1));
  std::vector<Run> runs;
  for (const auto& r : plan.runs) {
    auto it = s->shard_of.find(r.id);
    if (it != s->shard_of.end() && it->second == k) runs.push_back(r);
  }
  const char* job = std::getenv("SLURM_ARRAY_JOB_ID");
  const std::string job_s = job ? std::string(job) + "_" + std::to_string(k) : "";
  write_shard_state(out, sub, k, "running", 0, job_s);
  RunnerOptions ro;
  ro.exe = plan.exe;
  ro.out = out;
  ro.jobs = jobs;
  ro.progress = !quiet;
  int sig = 0;
  const bool ok = execute(runs, ro, &sig);
  write_shard_state(out, sub, k, ok ? "finished" : "killed", sig, job_s);
  return ok ? 0 : 128 + sig;
}

std::string human_bytes(double b) {
  char s[32];
  if (b >= 1e9) std::snprintf(s, sizeof s, "%.1f GB", b / 1e9);
  else std::snprintf(s, sizeof s, "%.0f MB", b / 1e6);
  return s;
}

}  // namespace

int run_regress(const RegressCli& o) {
  // ---- what an array task runs
  if (o.run_shard >= 0) {
    if (o.out.empty() || o.submission <= 0 || !o.matrix.empty())
      throw InputError("--run-shard", "--out", "--run-shard K takes --submission N and --out DIR only");
    return run_shard(o.out, o.submission, o.run_shard, o.jobs > 0 ? o.jobs : 1, o.quiet);
  }
  const bool slurm_opts = !o.partition.empty() || !o.sbatch_args.empty() || o.wait || o.dry_run || o.shards > 0;
  // ---- collect
  if (!o.collect.empty()) {
    if (!o.matrix.empty() || o.slurm || slurm_opts || o.fresh || o.list || !o.out.empty())
      throw InputError(o.collect, "--collect", "takes the folder and --junit/--json only");
    if (!has_plan(o.collect)) throw InputError(o.collect, "--collect", "holds no regression plan (plan.json)");
    CollectOptions co;
    co.out = o.collect;
    co.junit = o.junit;
    co.json = o.json;
    return collect(co);
  }
  if (o.matrix.empty()) throw InputError("regress", "MATRIX", "needs a matrix file (or --collect DIR)");
  if (slurm_opts && !o.slurm)
    throw InputError(o.matrix, o.wait ? "--wait" : o.dry_run ? "--dry-run" : o.shards ? "--shards" : !o.partition.empty() ? "--partition" : "--sbatch-args",
                     "belongs to --slurm");
  std::vector<std::string> sbatch_args;
  for (const auto& s : o.sbatch_args) {
    std::istringstream is(s);
    for (std::string w; is >> w;) sbatch_args.push_back(w);
  }
  for (const auto& a : sbatch_args)
    for (const char* own : {"--array", "--output", "--chdir", "--parsable", "--wait", "-a", "-o", "-D"})
      if (a == own || a.rfind(std::string(own) + "=", 0) == 0)
        throw InputError(a, "--sbatch-args", std::string(own) + " is ppconv regress's own (see --help)");
  if (!o.exe.empty() && access(o.exe.c_str(), X_OK) != 0) throw InputError(o.exe, "--ppconv", "is not an executable");

  // Every run is expanded, elaborated and estimated before anything is written.
  const Matrix m = load_matrix(o.matrix);
  if (o.list) {
    std::printf("%-8s %10s %12s %10s  %s\n", "est_s", "est_mem", "cycles", "limit_s", "run");
    double total = 0;
    for (const auto& r : m.runs) {
      std::printf("%-8.2f %10s %12s %10.0f  %s%s\n", r.est_time_s, human_bytes(double(r.est_memory_bytes)).c_str(),
                  r.est_cycles ? std::to_string(*r.est_cycles).c_str() : "-", r.time_limit_s(), r.id.c_str(),
                  r.skip.empty() ? "" : "  (skipped: no rtl configuration of this build serves it)");
      if (r.skip.empty()) total += r.est_time_s;
    }
    std::printf("%zu runs, estimated %.0f s of run time\n", m.runs.size(), total);
    return 0;
  }
  const std::string out = o.out.empty() ? (fs::path("out") / "regress" / m.name).string() : o.out;
  const std::string exe = o.exe.empty() ? self_exe() : fs::absolute(o.exe).string();
  std::error_code ec;
  if (fs::exists(out) && !fs::is_directory(out)) throw InputError(out, "--out", "is not a folder");
  if (fs::is_directory(out) && !fs::is_empty(out, ec) && !has_plan(out))
    throw InputError(out, "--out", "is not empty and holds no regression plan: choose an empty or new folder");

  Plan plan;
  std::vector<const Run*> todo;
  size_t kept = 0;
  if (has_plan(out) && !o.fresh) {
    const Plan old = read_plan(out);
    bool same = old.runs.size() == m.runs.size();
    for (size_t i = 0; same && i < m.runs.size(); ++i)
      same = old.runs[i].id == m.runs[i].id && old.runs[i].args() == m.runs[i].args() &&
             old.runs[i].expect.to_json() == m.runs[i].expect.to_json();
    if (!same)
      throw InputError(plan_path(out), "runs",
                       "holds the runs of another matrix (or of this one before a change): --fresh starts over, or "
                       "choose another --out");
    plan = old;
    plan.runs = m.runs;  // the same runs; this build's estimates
    for (const auto& r : plan.runs) {
      if (!r.skip.empty()) continue;
      const std::string res = (fs::path(run_dir(out, r)) / "result.json").string();
      bool pass = false;
      if (fs::is_regular_file(res)) {
        std::ifstream in(res);
        try {
          pass = json::parse(in).value("status", "") == "pass";
        } catch (const std::exception&) {
        }
      }
      if (pass) ++kept;
      else todo.push_back(&r);
    }
  } else {
    if (o.fresh)
      for (const char* sub : {"runs", "shards", "slurm", "plan.json", "summary.txt", "summary.json", "junit.xml"})
        fs::remove_all(fs::path(out) / sub, ec);
    plan.matrix = o.matrix;
    plan.name = m.name;
    plan.description = m.description;
    plan.runs = m.runs;
    for (const auto& r : plan.runs)
      if (r.skip.empty()) todo.push_back(&r);
  }
  plan.exe = exe;
  fs::create_directories(out, ec);
  if (ec || access(out.c_str(), W_OK) != 0) throw InputError(out, "--out", "cannot create or write the output folder");
  if (todo.empty()) {
    std::fprintf(stderr, "regress: every run of %s passed already (--fresh reruns them)\n", out.c_str());
    CollectOptions co;
    co.out = out;
    co.junit = o.junit;
    co.json = o.json;
    return collect(co);
  }
  if (kept)
    std::fprintf(stderr, "regress: %s: %zu passed runs kept, %zu failed or missing runs run again (--fresh reruns all)\n",
                 out.c_str(), kept, todo.size());
  for (const Run* r : todo) fs::remove_all(run_dir(out, *r), ec);  // no stale result under a rerun

  Submission s;
  s.number = int(plan.submissions.size()) + 1;
  s.mode = o.slurm ? "slurm" : "local";
  s.shards = o.slurm ? (o.shards > 0 ? std::min<int>(o.shards, int(todo.size())) : std::min<int>(64, int(todo.size()))) : 1;
  s.shard_of = assign_shards(todo, s.shards);
  plan.submissions.push_back(s);
  write_plan(out, plan);

  CollectOptions co;
  co.out = out;
  co.junit = o.junit;
  co.json = o.json;
  if (!o.slurm) {
    const int jobs = o.jobs > 0 ? o.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
    double est = 0;
    for (const Run* r : todo) est += r->est_time_s;
    std::fprintf(stderr, "regress: %s: %zu runs, %d at a time (estimated %.0f s of run time), into %s\n", m.name.c_str(),
                 todo.size(), jobs, est, out.c_str());
    write_shard_state(out, s.number, 0, "running", 0, "");
    RunnerOptions ro;
    ro.exe = exe;
    ro.out = out;
    ro.jobs = jobs;
    ro.progress = !o.quiet;
    int sig = 0;
    std::vector<Run> runs;
    for (const Run* r : todo) runs.push_back(*r);
    const bool ok = execute(runs, ro, &sig);
    write_shard_state(out, s.number, 0, ok ? "finished" : "killed", sig, "");
    const int st = collect(co);
    return ok ? st : 128 + sig;
  }
  SlurmOptions so;
  so.partition = o.partition;
  so.sbatch_args = sbatch_args;
  so.wait = o.wait;
  so.cpus_per_task = o.jobs > 0 ? o.jobs : o.cpus_per_task;
  if (o.dry_run) {
    std::printf("plan: %s (%zu runs in %d shards); submit with:\n  ppconv regress %s --slurm --out %s\n", plan_path(out).c_str(),
                todo.size(), s.shards, o.matrix.c_str(), out.c_str());
    std::printf("or run shard K anywhere that sees %s:\n  %s regress --run-shard K --submission %d --out %s\n", out.c_str(),
                exe.c_str(), s.number, fs::absolute(out).string().c_str());
    return 0;
  }
  int ended = 0;
  std::string job;
  try {
    job = slurm_submit(out, exe, m.name, s.number, s.shards, so, &ended);
  } catch (const std::exception& e) {
    // nothing was submitted: leave the folder as it was (a new one: removed again)
    plan.submissions.pop_back();
    if (plan.submissions.empty()) {
      for (const char* sub : {"plan.json", "slurm", "shards", "runs"}) fs::remove_all(fs::path(out) / sub, ec);
      if (fs::is_empty(out, ec)) fs::remove(out, ec);
    } else {
      write_plan(out, plan);
    }
    throw InputError(o.matrix, "--slurm", e.what());
  }
  plan.submissions.back().job_id = job;
  write_plan(out, plan);
  std::fprintf(stderr, "regress: submitted job %s: %zu runs in %d array tasks, into %s\n", job.c_str(), todo.size(), s.shards,
               out.c_str());
  if (!o.wait) {
    std::printf("submitted %s (%d tasks); when it has ended: ppconv regress --collect %s\n", job.c_str(), s.shards, out.c_str());
    return 0;
  }
  if (ended != 0) std::fprintf(stderr, "regress: sbatch --wait: the array ended with exit %d (a task failed or was killed)\n", ended);
  return collect(co);
}

}  // namespace ppconv::regress
