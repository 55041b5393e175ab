// ppconv — `ppconv report --out DIR`: the paper's results as one Markdown report, DIR/report.md,
// with its images and plots: Tables 1-4 from simulation, each with its verdict against the paper
// (Table 4 also for today's memory cycle times, by the read-period model), and Fig. 11 (a)-(f) as
// images and numbers (the cycle level's images, cross-checked; the aliasing of nearest against the
// 3x3x3 box and the aa- kernels against a supersampled ray cast; the PSNR of perspective shear-warp
// against the ray caster). Each image is a `ppconv render` child process of its own (its folder
// under DIR/fig11/ holds its outputs and report.json); DIR/report.json holds every value, the
// deterministic ones under "values" (the same bits on a rerun), the timings under "timings".
#pragma once
#include <string>

namespace CLI {
class App;
}

namespace ppconv {

struct ReportArgs {
  std::string out;
  bool quick = false;  // reduced scenes (64^3, 128^2), Table 3 at one configuration, Table 4 without whole frames
  bool quiet = false;
};

CLI::App* add_report_subcommand(CLI::App& app, ReportArgs& args);

// Exit status: 0 every verdict held, 1 a verdict failed (the report is written all the same),
// 2 bad input (before any work), 3 internal error.
int cmd_report(const ReportArgs& args, const std::string& cmdline);

}  // namespace ppconv
