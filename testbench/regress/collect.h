// ppconv regress — the summary of an output folder (local or Slurm alike): every run of its plan
// with its verdict (result.json), the runs a killed or failed shard left without one reported as
// missing with that shard's fate, the checks between runs (cycles equal to another level's); a
// table on stdout, OUT/summary.txt, OUT/junit.xml, OUT/summary.json, and the exit status.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace ppconv::regress {

struct CollectOptions {
  std::string out;         // OUT
  std::string junit;       // also write the JUnit XML here
  std::string json;        // also write the JSON summary here
  bool print = true;
};

// Returns the exit status: 0 every run held (skipped runs aside), 1 a run failed or is missing.
int collect(const CollectOptions& opt);

// Escapes text for an XML attribute or element.
std::string xml_escape(const std::string& s);

}  // namespace ppconv::regress
