// ppconv_bench_arch — the model levels' speed (a benchmark, not a test): simulated cycles per
// second and samples per second of the tlm and cycle levels on 64^3, 128^3 and 256^3 scenes at
// N_p = 4 and 8, beside golden-fixed, in one run. Each simulation runs in a child process of its
// own (SystemC elaborates once per process).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <thread>

#include "frontend/render.h"
#include "levels/child.h"

using nlohmann::json;
using namespace ppconv;

int main(int argc, char** argv) {
  CLI::App app{"ppconv_bench_arch: speed of the tlm and cycle levels beside golden-fixed"};
  std::vector<int> sizes = {64, 128, 256}, pipes = {4, 8};
  std::string json_out;
  app.add_option("--sizes", sizes, "volume sides")->capture_default_str();
  app.add_option("--pipelines", pipes, "N_p values")->capture_default_str();
  app.add_option("--json", json_out, "also write the results as JSON to this file");
  CLI11_PARSE(app, argc, argv);

  std::string cmd;
  for (int i = 0; i < argc; ++i) cmd += (i ? " " : "") + std::string(argv[i]);
  std::printf("ppconv_bench_arch: %s\nmachine: %u hardware threads\n", cmd.c_str(), std::thread::hardware_concurrency());
  std::printf("scene: builtin:sphere256 (sphere, radial ramp) at size^3, yaw 30, lagrange2, parallel\n"
              "sim s: the simulation alone (sc_start) for tlm and cycle, the render for golden-fixed; the rates and the\n"
              "first ratio use it. wall s: the whole level (elaboration, bank loading and, for cycle, the cross-check's\n"
              "golden-fixed run included); the second ratio uses it.\n\n");
  std::printf("%5s %4s %-13s %12s %9s %9s %10s %11s %10s %10s\n", "size", "N_p", "level", "cycles", "sim s", "wall s",
              "Mcycles/s", "Msamples/s", "vs cycle", "(wall)");
  json rows = json::array();
  for (int size : sizes)
    for (int np : pipes) {
      const std::vector<std::string> sets = {"volume.size=" + std::to_string(size), "hardware.pipelines=" + std::to_string(np)};
      double cycle_s = 0, cycle_wall = 0;
      for (const char* level : {"golden-fixed", "cycle", "tlm"}) {
        const json r = in_child([&] {
          const Prepared p = prepare(load_scene("builtin:sphere256", sets));
          const RenderRun run = render_level(p, level, false, 1);
          const double sim = run.extra.contains("simulation_s") ? run.extra["simulation_s"].get<double>() : run.wall_s;
          return json{{"size", size}, {"Np", np}, {"level", level}, {"cycles", run.cycles ? json(*run.cycles) : json(nullptr)},
                      {"time_s", sim}, {"wall_s", run.wall_s}, {"samples", run.samples}};
        });
        const double t = r["time_s"], wall = r["wall_s"];
        if (std::string(level) == "cycle") cycle_s = t, cycle_wall = wall;
        const bool tlm = std::string(level) == "tlm";
        const bool has_cycles = !r["cycles"].is_null();
        const double cycles = has_cycles ? r["cycles"].get<double>() : 0;
        char ratio[32] = "", ratio_wall[32] = "";
        if (tlm && t > 0 && wall > 0) {
          std::snprintf(ratio, sizeof ratio, "%.1fx", cycle_s / t);
          std::snprintf(ratio_wall, sizeof ratio_wall, "%.1fx", cycle_wall / wall);
        }
        std::printf("%5d %4d %-13s %12s %9.4f %9.4f %10s %11.2f %10s %10s\n", size, np, level,
                    has_cycles ? std::to_string(long(cycles)).c_str() : "-", t, wall,
                    has_cycles ? std::to_string(cycles / t / 1e6).substr(0, 6).c_str() : "-",
                    r["samples"].get<double>() / t / 1e6, ratio, ratio_wall);
        std::fflush(stdout);
        rows.push_back(r);
      }
    }
  if (!json_out.empty()) {
    const std::string tmp = json_out + ".tmp";
    FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) return 2;
    std::fprintf(f, "%s\n", json{{"command", cmd}, {"rows", rows}}.dump(1).c_str());
    std::fclose(f);
    std::rename(tmp.c_str(), json_out.c_str());
  }
  return 0;
}
