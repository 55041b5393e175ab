#include "regress/plan.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "golden/error.h"
#include "support/atomic_file.h"

namespace ppconv::regress {

using nlohmann::json;
namespace fs = std::filesystem;

json Submission::to_json() const {
  return {{"number", number}, {"mode", mode}, {"shards", shards}, {"job_id", job_id}, {"shard_of", shard_of}};
}

Submission Submission::from_json(const json& j) {
  Submission s;
  s.number = j.at("number").get<int>();
  s.mode = j.at("mode").get<std::string>();
  s.shards = j.at("shards").get<int>();
  s.job_id = j.at("job_id").get<std::string>();
  s.shard_of = j.at("shard_of").get<std::map<std::string, int>>();
  return s;
}

json Plan::to_json() const {
  json r = json::array();
  for (const auto& x : runs) r.push_back(x.to_json());
  json s = json::array();
  for (const auto& x : submissions) s.push_back(x.to_json());
  return {{"schema", 1}, {"matrix", matrix}, {"name", name}, {"description", description},
          {"exe", exe},  {"runs", r},        {"submissions", s}};
}

Plan Plan::from_json(const json& j) {
  Plan p;
  p.matrix = j.at("matrix").get<std::string>();
  p.name = j.at("name").get<std::string>();
  p.description = j.at("description").get<std::string>();
  p.exe = j.at("exe").get<std::string>();
  for (const auto& r : j.at("runs")) p.runs.push_back(Run::from_json(r));
  for (const auto& s : j.at("submissions")) p.submissions.push_back(Submission::from_json(s));
  return p;
}

std::string plan_path(const std::string& out) { return (fs::path(out) / "plan.json").string(); }
bool has_plan(const std::string& out) { return fs::is_regular_file(plan_path(out)); }

Plan read_plan(const std::string& out) {
  const std::string path = plan_path(out);
  std::ifstream in(path);
  if (!in) throw InputError(path, "plan", "no regression plan here (ppconv regress MATRIX --out DIR writes one)");
  try {
    return Plan::from_json(json::parse(in));
  } catch (const std::exception& e) {
    throw InputError(path, "plan", std::string("unreadable: ") + e.what());
  }
}

void write_plan(const std::string& out, const Plan& p) { write_text_atomic(plan_path(out), p.to_json().dump(1) + "\n"); }

std::string shard_path(const std::string& out, int sub, int k) {
  return (fs::path(out) / "shards" / (std::to_string(sub) + "-" + std::to_string(k) + ".json")).string();
}

std::map<std::string, int> assign_shards(const std::vector<const Run*>& runs_in, int shards) {
  std::vector<const Run*> runs = runs_in;
  std::stable_sort(runs.begin(), runs.end(), [](const Run* a, const Run* b) {
    return a->est_time_s != b->est_time_s ? a->est_time_s > b->est_time_s : a->id < b->id;
  });
  std::vector<double> load(size_t(std::max(1, shards)), 0.0);
  std::map<std::string, int> out;
  for (const Run* r : runs) {
    const size_t k = size_t(std::min_element(load.begin(), load.end()) - load.begin());
    load[k] += std::max(0.01, r->est_time_s);
    out[r->id] = int(k);
  }
  return out;
}

}  // namespace ppconv::regress
