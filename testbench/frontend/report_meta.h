// ppconv — what makes a report reproduce its run: the resolved scene (every key after --set),
// the command line, the version and commit, the date, host, cores and threads, the schema
// version; and the way back: a report.json given as the scene reruns it (README "Reproducing a
// run").
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "frontend/scene.h"

namespace ppconv {

// report.json's schema: 1 the reports before the resolved scene, 2 with "resolved_scene" and "run".
constexpr int kReportSchemaVersion = 2;

// Every scene key, resolved: the defaults filled in, --set applied, a volume file's path made
// absolute. parse_scene_json(scene_to_json(s)) gives s back.
nlohmann::json scene_to_json(const Scene& s);
// The same as TOML text (one section per table, every key).
std::string scene_to_toml(const Scene& s);

// The run's circumstances: command line (argv, and one shell-quoted string), ppconv's version and
// commit, UTC date, host name, the cores, the threads asked for and used.
// `waves`: the run's waves options ({"file", "path", "scope", "window"}, null for none), which a
// rerun redoes.
nlohmann::json run_metadata(const std::vector<std::string>& argv, int threads_asked, const std::string& fault,
                            const nlohmann::json& waves = nullptr);
std::string shell_join(const std::vector<std::string>& argv);

// True when SCENE names a report (a .json file) rather than a TOML scene.
bool is_report_path(const std::string& scene);

// A report read back: its resolved scene (overrides applied on top), the level, fault and threads
// its run used. Throws InputError(path, field, ...) when it is not a ppconv report.
struct ReportRerun {
  Scene scene;
  std::string level;
  std::string fault;  // "" for none
  int threads = 0;
  // The waves the run dumped: the dump's file name (a rerun writes it into its own --out folder),
  // the scope prefixes and the window of cycles; file "" for none.
  std::string waves_file;
  std::vector<std::string> waves_scopes;
  bool waves_window = false;
  uint64_t waves_first = 0, waves_last = 0;
  int window_first = -1, window_last = -1;  // run.window_slices: --window-slices FIRST:LAST
};
ReportRerun load_report(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace ppconv
