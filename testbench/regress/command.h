// ppconv regress — the command (README "The regression"): its options on the ppconv command line
// and what it does with them. main.cpp only registers it and calls run_regress.
#pragma once
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ppconv::regress {

struct RegressCli {
  std::string matrix, out, junit, json, collect, partition, exe;
  std::vector<std::string> sbatch_args;
  int jobs = 0, shards = 0, run_shard = -1, submission = 0, cpus_per_task = 1;
  bool slurm = false, wait = false, fresh = false, list = false, dry_run = false, quiet = false;
};

// Adds `ppconv regress` to app, its options bound to o.
CLI::App* add_regress_command(CLI::App& app, RegressCli& o);

// Runs it; returns the exit status (0 everything held, 1 a run failed or is missing). Throws
// InputError for bad input (before any run starts).
int run_regress(const RegressCli& o);

}  // namespace ppconv::regress
