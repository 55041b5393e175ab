// ppconv regress — the plan of an output folder (OUT/plan.json): the matrix's runs as expanded
// and estimated, and its submissions (local or a Slurm job array), each with the runs it ran and
// their shards; OUT/shards/SUB-K.json records what became of each shard.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "regress/matrix.h"

namespace ppconv::regress {

struct Submission {
  int number = 0;                       // 1, 2, ...
  std::string mode;                     // local | slurm
  int shards = 1;
  std::string job_id;                   // slurm
  std::map<std::string, int> shard_of;  // run id -> shard
  nlohmann::json to_json() const;
  static Submission from_json(const nlohmann::json& j);
};

struct Plan {
  std::string matrix, name, description, exe;
  std::vector<Run> runs;
  std::vector<Submission> submissions;
  nlohmann::json to_json() const;
  static Plan from_json(const nlohmann::json& j);
};

std::string plan_path(const std::string& out);
bool has_plan(const std::string& out);
Plan read_plan(const std::string& out);   // throws InputError naming OUT/plan.json
void write_plan(const std::string& out, const Plan& p);

// The shard status file of submission `sub`, shard k.
std::string shard_path(const std::string& out, int sub, int k);

// Splits runs (their ids and estimates) into `shards` by estimated time, longest first onto the
// least loaded shard; returns id -> shard.
std::map<std::string, int> assign_shards(const std::vector<const Run*>& runs, int shards);

}  // namespace ppconv::regress
