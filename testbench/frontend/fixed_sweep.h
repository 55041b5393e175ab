// ppconv — `ppconv fixed-sweep`: the fixed-point error analysis (README "Fixed-point error
// analysis"). Each format parameter swept one at a time from the default on the Fig. 11 scenes
// and brainsmall, golden-fixed measured against the exact model of its own schedule (per sample
// and per base-plane pixel, beside the bounds of golden/fixed_error.h) and against golden-float
// (base plane and final image: max_abs, rmse, PSNR); the smallest formats that keep PSNR >= 50 dB
// and >= 40 dB, searched one parameter at a time and confirmed together; their hardware cost.
// Writes sweep.csv, sweep.json, results.md and one PNG per parameter (gnuplot) into --out.
#pragma once
#include <string>
#include <vector>

#include "golden/fixed_error.h"
#include "golden/image.h"
#include "levels/config.h"
#include "levels/job.h"
#include "modules/formats.h"

namespace CLI {
class App;
}

namespace ppconv {

struct FixedSweepArgs {
  std::string out;
  bool quick = false;                // the scenes at reduced sizes (the test's)
  std::vector<std::string> scenes;   // only these (builtin names of the set); empty: all
  std::vector<std::string> params;   // only these parameters; empty: all
  int threads = 2;
  bool no_search = false;            // the sweep only, no minimum-format search
  bool plot = true;
};

CLI::App* add_fixed_sweep_subcommand(CLI::App& app, FixedSweepArgs& args);
int cmd_fixed_sweep(const FixedSweepArgs& args, const std::string& cmdline);

// The cost of a format, in bits, from the elaborated core (README "Fixed-point error analysis"):
// the delay lines (Table 3's capacities x the stage width), the data path's registers per
// pipeline (per tap and group: a weight, a sum and a stage register; the DDA's registers and
// phases; one ray's accumulators) and the LUT.
struct FormatCost {
  uint64_t delay_line_bits = 0, register_bits = 0, lut_bits = 0, baseplane_word_bits = 0;
  uint64_t total() const { return delay_line_bits + register_bits + lut_bits; }
};
FormatCost format_cost(const Config& c);

// golden-fixed at configuration c (c.fmt resolved) on p's volume, view and transfer function,
// against the exact model of its own schedule (golden/fixed_error.h), at the level each format
// parameter acts on:
// - the samples (W, P, G, F, rounding): the largest |s - s*| and its bound E_s, in voxel levels;
// - classification and compositing (L, the LUT index, C, A, rounding): golden-fixed's base plane
//   against its own samples composited exactly (the transfer function itself, double), the
//   largest channel error and the largest per-pixel bound (CompositeBound with E_s = 0);
// - end to end: the base plane against the exact model's (exact samples, exact compositing),
//   with the bound that carries E_s through the transfer function (loose: it takes every
//   sample's error at its worst in one direction).
// `over` counts the channels above their bound, `e2e_over` likewise (0 when the bounds hold).
struct FixedError {
  SampleBound sb;
  double sample_err = 0;
  double bp_err = 0, bp_bound = 0, worst_pixel_ratio = 0;  // compositing
  double e2e_err = 0, e2e_bound = 0;                        // end to end
  double exact_max = 0;  // the largest unclamped exact sample (lagrange3's overshoot shows above vmax)
  uint64_t samples = 0, over = 0, e2e_over = 0;
  Image baseplane, exact_baseplane;
};
FixedError measure_fixed_error(const Prepared& p, const Config& c);

}  // namespace ppconv
