#include "regress/collect.h"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "regress/plan.h"
#include "regress/runner.h"
#include "regress/slurm.h"
#include "support/atomic_file.h"

namespace ppconv::regress {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

std::string host_name() {
  char h[256] = {0};
  gethostname(h, sizeof h - 1);
  return h;
}

std::string fixed(double v, int p) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", p, v);
  return b;
}

// Why a run of submission `s`, shard k has no result.
std::string missing_reason(const std::string& out, const Submission& s, int k) {
  const json st = read_json(shard_path(out, s.number, k));
  std::string who = s.mode == "local" ? "the local run (submission " + std::to_string(s.number) + ")"
                                      : "shard " + std::to_string(k) + " of submission " + std::to_string(s.number);
  std::string log;
  if (s.mode == "slurm" && !s.job_id.empty()) {
    who += " (slurm job " + s.job_id + "_" + std::to_string(k) + ")";
    log = "; its log: " + (fs::path(out) / "slurm" / (std::to_string(s.number) + "-" + std::to_string(k) + ".out")).string();
  }
  const std::string alive = s.mode == "slurm" ? slurm_task_state(s.job_id, k) : "";
  if (st.is_null()) {
    if (!alive.empty()) return who + " has not started yet (slurm: " + alive + ")";
    return who + " never started or died before it began" + log;
  }
  const std::string state = st.value("state", "");
  if (state == "killed")
    return who + " was killed by " + st.value("signal", std::string("a signal")) + " on " + st.value("host", "?") +
           " before this run finished" + log;
  if (state == "finished") return who + " finished without a result for this run" + log;
  // "running": alive, or gone without recording its end
  if (!alive.empty()) return who + " is still running (slurm: " + alive + ")";
  if (s.mode == "local" && st.value("host", "") == host_name() && st.contains("pid") &&
      kill(pid_t(st["pid"].get<long>()), 0) == 0)
    return who + " is still running (pid " + std::to_string(st["pid"].get<long>()) + ")";
  return who + " stopped before this run finished without recording why (killed with SIGKILL, out of memory or its node "
               "failed; host " + st.value("host", "?") + ")" + log;
}

std::string axes_key_without_level(const Run& r) {
  std::string k = r.kind;
  for (const auto& [a, v] : r.axes)
    if (a != "level") k += "\n" + a + "=" + v;
  return k;
}

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string o;
  for (unsigned char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      case '\n': o += "&#10;"; break;
      case '\r': o += "&#13;"; break;
      case '\t': o += "&#9;"; break;
      default:
        if (c < 0x20) o += "?";  // not allowed in XML 1.0
        else o += char(c);
    }
  }
  return o;
}

int collect(const CollectOptions& opt) {
  const Plan plan = read_plan(opt.out);
  // the latest submission each run was part of
  std::map<std::string, const Submission*> sub_of;
  for (const auto& s : plan.submissions)
    for (const auto& [id, k] : s.shard_of) sub_of[id] = &s;
  std::vector<json> results;
  std::map<std::string, std::map<std::string, size_t>> by_axes;  // axes without level -> level -> index
  for (const auto& r : plan.runs) {
    json res;
    if (!r.skip.empty()) {
      res = {{"id", r.id}, {"status", "skipped"}, {"reason", r.skip}, {"checks", json::array()}};
    } else {
      res = read_json((fs::path(run_dir(opt.out, r)) / "result.json").string());
      if (!res.is_object()) {
        std::string why = "never submitted";
        auto it = sub_of.find(r.id);
        if (it != sub_of.end()) why = missing_reason(opt.out, *it->second, it->second->shard_of.at(r.id));
        res = {{"id", r.id}, {"status", "missing"}, {"reason", "no result: " + why}, {"checks", json::array()}};
      }
    }
    res["estimate_s"] = r.est_time_s;
    res["command"] = r.args();
    if (r.kind == "render") res["level"] = r.level;
    res["axes"] = r.axes;
    results.push_back(res);
    if (r.kind == "render") by_axes[axes_key_without_level(r)][r.level] = results.size() - 1;
  }
  // checks between runs: cycles equal to another level's
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    const Run& r = plan.runs[i];
    json& res = results[i];
    if (!r.expect.cycles_equal_level || res["status"] != "pass") continue;
    const std::string& lv = *r.expect.cycles_equal_level;
    const auto& peers = by_axes[axes_key_without_level(r)];
    auto it = peers.find(lv);
    std::string detail;
    bool ok = false;
    if (it == peers.end()) {
      detail = "the matrix has no run at level " + lv + " with the same other axes";
    } else {
      const json& o = results[it->second];
      const json mine = res.value("cycles", json(nullptr)), theirs = o.value("cycles", json(nullptr));
      if (!theirs.is_number_integer()) {
        detail = "run " + o["id"].get<std::string>() + " has no cycle count (" + o["status"].get<std::string>() + ")";
      } else {
        ok = mine == theirs;
        detail = mine.dump() + (ok ? " = " : " != ") + theirs.dump() + " (" + o["id"].get<std::string>() + ")";
      }
    }
    res["checks"].push_back({{"check", "cycles = " + lv + "'s"}, {"ok", ok}, {"detail", detail}});
    if (!ok) {
      res["status"] = "fail";
      res["reason"] = "cycles = " + lv + "'s: " + detail;
    }
  }
  int passed = 0, failed = 0, missing = 0, skipped = 0;
  double wall = 0;
  for (const auto& r : results) {
    const std::string s = r["status"];
    passed += s == "pass";
    failed += s == "fail";
    missing += s == "missing";
    skipped += s == "skipped";
    if (r.contains("wall_s") && r["wall_s"].is_number()) wall += r["wall_s"].get<double>();
  }
  const int status = failed || missing ? 1 : 0;

  // the table
  std::ostringstream tx;
  tx << "regress " << plan.name << " (" << plan.matrix << "): " << results.size() << " runs\n";
  size_t w = 3;
  for (const auto& r : results) w = std::max(w, r["id"].get<std::string>().size());
  w = std::min<size_t>(w, 72);
  char line[512];
  std::snprintf(line, sizeof line, "%-7s %8s %8s  %-*s  %s\n", "status", "time_s", "est_s", int(w), "run", "reason");
  tx << line;
  for (const auto& r : results) {
    const std::string s = r["status"];
    const std::string st = s == "pass" ? "pass" : s == "fail" ? "FAIL" : s == "missing" ? "MISSING" : "skip";
    const std::string t = r.contains("wall_s") && r["wall_s"].is_number() ? fixed(r["wall_s"].get<double>(), 2) : "-";
    std::string reason = r.value("reason", "");
    for (auto& c : reason)
      if (c == '\n') c = ' ';
    std::snprintf(line, sizeof line, "%-7s %8s %8s  %-*s  ", st.c_str(), t.c_str(), fixed(r["estimate_s"].get<double>(), 2).c_str(),
                  int(w), r["id"].get<std::string>().c_str());
    tx << line << reason << "\n";
  }
  tx << results.size() << " runs: " << passed << " passed, " << failed << " failed, " << missing << " missing, " << skipped
     << " skipped; the runs' time " << fixed(wall, 1) << " s; " << (status ? "FAILED" : "PASSED") << "\n";
  const std::string text = tx.str();

  // JSON
  json summary = {{"schema", 1},
                  {"matrix", plan.matrix},
                  {"name", plan.name},
                  {"totals", {{"runs", results.size()}, {"passed", passed}, {"failed", failed}, {"missing", missing}, {"skipped", skipped}}},
                  {"runs_time_s", wall},
                  {"status", status ? "fail" : "pass"},
                  {"runs", results}};
  // JUnit XML: one testsuite for the matrix, one testcase per run
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"ppconv regress\" tests=\"" << results.size() << "\" failures=\"" << failed << "\" errors=\""
    << missing << "\" skipped=\"" << skipped << "\" time=\"" << fixed(wall, 3) << "\">\n";
  x << "  <testsuite name=\"" << xml_escape(plan.name) << "\" tests=\"" << results.size() << "\" failures=\"" << failed
    << "\" errors=\"" << missing << "\" skipped=\"" << skipped << "\" time=\"" << fixed(wall, 3) << "\">\n";
  for (const auto& r : results) {
    const std::string s = r["status"];
    const std::string cls = "ppconv.regress." + plan.name + (r.contains("level") ? "." + r["level"].get<std::string>() : ".table");
    const double t = r.contains("wall_s") && r["wall_s"].is_number() ? r["wall_s"].get<double>() : 0.0;
    x << "    <testcase classname=\"" << xml_escape(cls) << "\" name=\"" << xml_escape(r["id"]) << "\" time=\"" << fixed(t, 3)
      << "\"";
    std::string cmd = "ppconv";
    for (const auto& a : r["command"]) cmd += " " + a.get<std::string>();
    std::string detail = "command: " + cmd + "\nfolder: " + (fs::path(opt.out) / "runs" / r["id"].get<std::string>()).string();
    for (const auto& c : r["checks"])
      detail += std::string("\n") + (c["ok"].get<bool>() ? "ok   " : "FAIL ") + c["check"].get<std::string>() + ": " +
                c["detail"].get<std::string>();
    if (s == "pass") {
      x << "/>\n";
    } else if (s == "skipped") {
      x << ">\n      <skipped message=\"" << xml_escape(r.value("reason", "")) << "\"/>\n    </testcase>\n";
    } else {
      const char* tag = s == "missing" ? "error" : "failure";
      x << ">\n      <" << tag << " message=\"" << xml_escape(r.value("reason", "")) << "\" type=\"" << s << "\">"
        << xml_escape(detail) << "</" << tag << ">\n    </testcase>\n";
    }
  }
  x << "  </testsuite>\n</testsuites>\n";

  write_text_atomic((fs::path(opt.out) / "summary.txt").string(), text);
  write_text_atomic((fs::path(opt.out) / "summary.json").string(), summary.dump(1) + "\n");
  write_text_atomic((fs::path(opt.out) / "junit.xml").string(), x.str());
  if (!opt.junit.empty()) write_text_atomic(opt.junit, x.str());
  if (!opt.json.empty()) write_text_atomic(opt.json, summary.dump(1) + "\n");
  if (opt.print) std::printf("%s", text.c_str());
  std::fflush(stdout);
  return status;
}

}  // namespace ppconv::regress
