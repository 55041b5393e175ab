// ppconv — `ppconv bench`: the speed-for-accuracy trade. A set of scenes through every level
// (golden-float and its fast variants, golden-fixed, tlm, cycle, and rtl where a verilated
// configuration serves the scene), each run a `ppconv render` child process of its own (SystemC
// elaborates once per process; the peak RSS is the run's), one row per scene and level with its
// speed, its error against golden-float and, for tlm, its cycle estimate against the measured
// count. Written as a text table, JSON, Markdown and a speed-against-error plot (gnuplot).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace CLI {
class App;
}

namespace ppconv {

struct BenchArgs {
  bool quick = false;
  std::string json, markdown, plot;
  int threads = 1;                   // the golden levels' threads
  std::vector<std::string> scenes;   // only these scenes of the set (by name); empty: all
  std::vector<std::string> levels;   // only these levels; empty: all
  bool list = false;                 // print the set and exit
};

// Registers `bench` and its options on app; returns the subcommand.
CLI::App* add_bench_subcommand(CLI::App& app, BenchArgs& args);

// Runs the benchmark (argv0: this binary, for the children). Exit status: 0, 1 when a run's
// cross-check failed, 2 bad input (InputError thrown before any run), 3 internal error.
int cmd_bench(const BenchArgs& args, const std::string& cmdline);

// The set's scenes, each: name, base scene, --set overrides, in --quick or not.
struct BenchScene {
  std::string name, base;
  std::vector<std::string> sets;
  bool quick;
};
const std::vector<BenchScene>& bench_scenes();

// The levels a row can be: the model levels, and golden-float's fast variants.
struct BenchLevel {
  std::string name;                // the row's level
  std::string level;               // the `render --level`
  std::vector<std::string> sets;   // extra --set overrides
  std::string gives_up;            // what it gives up for its speed
};
const std::vector<BenchLevel>& bench_levels();

// The Markdown table of a bench JSON (rows, scenes), exactly the columns plus gives_up.
std::string bench_markdown(const nlohmann::json& result);

}  // namespace ppconv
