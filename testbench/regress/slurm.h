// ppconv regress — Slurm: a submission as one job array (`sbatch --array=0-(S-1)`), each task
// running one shard (`ppconv regress --run-shard K --submission N --out OUT`) on a shared file
// system; and what squeue says of a task.
#pragma once
#include <string>
#include <vector>

namespace ppconv::regress {

struct SlurmOptions {
  std::string partition;
  std::vector<std::string> sbatch_args;  // passed to sbatch as they are
  bool wait = false;                     // sbatch --wait: return when the array has ended
  int cpus_per_task = 1;                 // each task's --jobs
};

// Writes OUT/slurm/shard-N.sh and submits it; returns the job id. Throws std::runtime_error with
// sbatch's message when it fails. `*ended_status` gets sbatch's exit status with --wait.
std::string slurm_submit(const std::string& out, const std::string& exe, const std::string& name, int submission,
                         int shards, const SlurmOptions& opt, int* ended_status);

// "RUNNING", "PENDING", ... while squeue lists the task; "" when it does not (ended, or no squeue).
std::string slurm_task_state(const std::string& job_id, int task);

// Runs argv (no shell), returns its exit status (-1: could not run), its stdout and stderr.
int run_capture(const std::vector<std::string>& argv, std::string* out, std::string* err);

}  // namespace ppconv::regress
