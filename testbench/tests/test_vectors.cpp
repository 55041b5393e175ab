// Hand-derived vectors (vectors/{dda,weights,compositing}/expected.json, written by
// scripts/derive-vectors.py from the equations in exact rational arithmetic, no C++ involved)
// against both implementations of the fixed-point arithmetic: the golden reference
// (testbench/golden) and the model under test (modules/), which are separate code.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "golden/composite.h"
#include "golden/dda.h"
#include "golden/kernel.h"
#include "modules/compositing.h"
#include "modules/core_params.h"
#include "modules/register_file.h"
#include "modules/shear_dda.h"
#include "modules/weight_generator.h"

using namespace ppconv;
using nlohmann::json;

// libsystemc.so refers to sc_main (its own main() would call it). The cycle level's library
// defines it, but nothing these tests use pulls that object in: a weak stand-in, which that
// definition overrides whenever it is linked. Never called (GoogleTest's main runs the tests).
__attribute__((weak)) int sc_main(int, char**) { return 3; }

namespace {

json load_vectors(const std::string& folder) {
  const std::string path = std::string(PPCONV_SOURCE_DIR) + "/vectors/" + folder + "/expected.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + " is missing (python3 scripts/derive-vectors.py writes it)");
  return json::parse(in);
}

const json& dda_vectors() {
  static const json j = load_vectors("dda");
  return j;
}
const json& weight_vectors() {
  static const json j = load_vectors("weights");
  return j;
}
const json& compositing_vectors() {
  static const json j = load_vectors("compositing");
  return j;
}

SliceDDA golden_slice(int F, int64_t D, int64_t A) {
  SliceDDA s;
  s.F = F;
  s.D = D;
  s.A = A;
  return s;
}

// One slot vector against golden's slot_ray and the model's resolve_slot (truncated phase, and
// rounded phase as the phase-rounded fault gives it).
void check_slot(const json& v, int F, int P, int64_t T0, int n, int64_t D, int64_t A) {
  const int64_t T = v["T"].get<int64_t>();
  ASSERT_EQ(T0 + int64_t(n) * D, T) << "the vector's T is T0 + n D";
  const SlotRay g = slot_ray(golden_slice(F, D, A), T0, n, P);
  EXPECT_EQ(g.ray, v["ray"].get<int64_t>()) << "golden ray";
  EXPECT_EQ(g.enabled, v["enabled"].get<bool>()) << "golden enable";
  EXPECT_EQ(g.phase, v["phase"].get<int>()) << "golden phase";
  const hw::SlotState m = hw::resolve_slot(T, D, A, F, P, false);
  EXPECT_EQ(m.ray, v["ray"].get<int64_t>()) << "model ray";
  EXPECT_EQ(m.enabled, v["enabled"].get<bool>()) << "model enable";
  EXPECT_EQ(m.phase, v["phase"].get<int>()) << "model phase";
  const hw::SlotState r = hw::resolve_slot(T, D, A, F, P, true);
  EXPECT_EQ(r.ray, v["ray"].get<int64_t>()) << "model ray (phase rounded)";
  EXPECT_EQ(r.enabled, v["enabled"].get<bool>()) << "model enable (phase rounded)";
  EXPECT_EQ(r.phase, v["phase_rounded"].get<int>()) << "model phase rounded to nearest";
}

Kernel kernel_for(const std::string& name, int M) {
  Kernel k;
  EXPECT_TRUE(parse_kernel(name, &k.kind)) << name;
  k.width = M;
  k.M = M;
  return k;
}

Kernel interpolating_kernel(int M) { return kernel_for(M == 1 ? "nearest" : M == 2 ? "lagrange2" : "lagrange3", M); }

std::vector<int> ints(const json& a) { return a.get<std::vector<int>>(); }

// A core's weight generator, built for (M, P, W) and a data-path rounding.
struct WeightCore {
  hw::CoreParams p;
  std::unique_ptr<hw::RegisterFile> regs;
  std::unique_ptr<hw::WeightGenerator> wg;
  WeightCore(int M, int P, int W, Rounding rounding) {
    hw::CoreRequest r;
    r.taps = M;
    r.formats.phase_bits = P;
    r.formats.weight_frac_bits = W;
    r.formats.rounding = rounding;
    p = hw::derive_core_params(r);
    regs = std::make_unique<hw::RegisterFile>(p);
    wg = std::make_unique<hw::WeightGenerator>(p, *regs);
  }
  std::vector<int> weights(hw::WeightMode mode, bool truncated, int phase) {
    regs->write(hw::WEIGHT_MODE, uint64_t(mode));
    regs->write(hw::FAULT, truncated ? hw::FAULT_WEIGHTS_TRUNCATED : hw::FAULT_NONE);
    EXPECT_TRUE(wg->start_frame(false));
    const int32_t* w = wg->weights(phase, 0);
    return std::vector<int>(w, w + p.M);
  }
};

// The phases a box entry is checked at (its weights do not depend on the phase).
const std::vector<std::pair<int, int>>& box_phases() {
  static const std::vector<std::pair<int, int>> v = [] {
    std::vector<std::pair<int, int>> out;
    for (int ph = 0; ph < 16; ++ph) out.push_back({4, ph});
    for (int ph : {0, 1, 127, 128, 129, 255}) out.push_back({8, ph});
    return out;
  }();
  return v;
}

std::string entry_name(const json& e) {
  std::string s = e["kernel"].get<std::string>() + " M=" + std::to_string(e["M"].get<int>()) +
                  " W=" + std::to_string(e["W"].get<int>());
  if (e.contains("phase")) s += " P=" + std::to_string(e["P"].get<int>()) + " phase=" + std::to_string(e["phase"].get<int>());
  return s;
}

Formats compositing_formats(const json& fmt, const json& all, Rounding rounding) {
  Formats fm;
  fm.voxel_bits = all["voxel_bits"].get<int>();
  fm.lut_index_bits = all["lut_index_bits"].get<int>();
  fm.lut_bits = fmt["L"].get<int>();
  fm.alpha_bits = fmt["A"].get<int>();
  fm.color_bits = fmt["C"].get<int>();
  fm.rounding = rounding;
  return fm;
}

// The transfer function of the vectors: breakpoints with values n / 2^L (exact in double).
TransferFunction transfer_function(const json& fmt) {
  const int L = fmt["L"].get<int>();
  TransferFunction tf;
  for (const auto& p : fmt["transfer_function"]["opacity"])
    tf.opacity.push_back({p[0].get<double>(), std::ldexp(p[1].get<double>(), -L)});
  for (const auto& p : fmt["transfer_function"]["color"]) {
    const auto c = p[1].get<std::vector<double>>();
    tf.color.push_back({p[0].get<double>(), {std::ldexp(c[0], -L), std::ldexp(c[1], -L), std::ldexp(c[2], -L)}});
  }
  return tf;
}

std::map<int, std::vector<int64_t>> lut_of(const json& fmt) {
  std::map<int, std::vector<int64_t>> m;
  for (const auto& e : fmt["lut"]) m[e["index"].get<int>()] = e["rgba"].get<std::vector<int64_t>>();
  return m;
}

}  // namespace

// ---------------------------------------------------------------- 1. the shear DDA

// The host's per-slice constants D = round(2^F / sigma), A = round(2^F sigma) and
// T0 = round(2^F (phi - B) / sigma) (round half away from zero), for a perspective view with
// k0 = -20.5 given directly as a Factorization (its sigma and B are the equations of view.h).
TEST(HandVectors, TheHostsSliceConstantsOfAPerspectiveView) {
  const json& v = dda_vectors();
  const int F = v["F"].get<int>();
  Factorization fz;
  fz.perspective = true;
  fz.k0 = v["view"]["k0"].get<double>();
  fz.ei = v["view"]["ei"].get<double>();
  fz.Ti = v["view"]["Ti"].get<double>();
  fz.ej = v["view"]["ej"].get<double>();
  fz.Tj = v["view"]["Tj"].get<double>();
  int n = 0;
  for (const auto& s : v["slices"]) {
    const int M = s["M"].get<int>(), k = s["k"].get<int>();
    SCOPED_TRACE("M=" + std::to_string(M) + " k=" + std::to_string(k));
    const SliceDDA g = slice_dda(fz, interpolating_kernel(M), F, k);
    EXPECT_EQ(g.F, F);
    EXPECT_EQ(g.D, s["D"].get<int64_t>());
    EXPECT_EQ(g.A, s["A"].get<int64_t>());
    EXPECT_EQ(g.T0i, s["T0i"].get<int64_t>());
    EXPECT_EQ(g.T0j, s["T0j"].get<int64_t>());
    ++n;
  }
  EXPECT_EQ(n, 6);
}

// Slot n of a slice has T = T0 + n D; ray u = ceil(T / 2^F), r = u 2^F - T, enabled iff r < D,
// phase = floor(floor(r A / 2^F) / 2^(F-P)) clamped to 2^P - 1 (2^(P-1) when disabled).
TEST(HandVectors, SlotRaysEnablesAndPhasesOfAPerspectiveSlice) {
  const json& v = dda_vectors();
  const int F = v["F"].get<int>(), P = v["P"].get<int>();
  int n_checked = 0, n_enabled = 0, n_disabled = 0;
  for (const auto& s : v["slices"]) {
    const int64_t D = s["D"].get<int64_t>(), A = s["A"].get<int64_t>();
    for (const char* axis : {"i", "j"}) {
      const int64_t T0 = s[std::string("T0") + axis].get<int64_t>();
      for (const auto& slot : s[std::string("slots_") + axis]) {
        const int n = slot["n"].get<int>();
        SCOPED_TRACE("M=" + std::to_string(s["M"].get<int>()) + " k=" + std::to_string(s["k"].get<int>()) + " axis " +
                     axis + " slot " + std::to_string(n));
        check_slot(slot, F, P, T0, n, D, A);
        ++n_checked;
        (slot["enabled"].get<bool>() ? n_enabled : n_disabled)++;
      }
    }
  }
  EXPECT_EQ(n_checked, 6 * 2 * 15);
  EXPECT_GT(n_enabled, 0);
  EXPECT_GT(n_disabled, 0);
}

// A DDA value on a cell boundary (r = 0), on either side of the enable edge (r = D - 1, r = D),
// and the phase clamp at 2^P - 1 (reachable only with register values no single sigma gives).
TEST(HandVectors, SlotCornersCellBoundaryEnableEdgeAndPhaseClamp) {
  const json& v = dda_vectors();
  const int F = v["F"].get<int>(), P = v["P"].get<int>();
  int n = 0;
  for (const auto& c : v["corners"]) {
    SCOPED_TRACE(c["what"].get<std::string>());
    check_slot(c, F, P, c["T"].get<int64_t>(), 0, c["D"].get<int64_t>(), c["A"].get<int64_t>());
    ++n;
  }
  EXPECT_EQ(n, 7);
}

// ---------------------------------------------------------------- 2. the weights

// Each weight rounded half up to W fraction bits, the residual 2^W - sum to the first tap of
// largest |w|: golden's fixed_weights and the model's ROM formulas (WeightGenerator::lagrange,
// ::box).
TEST(HandVectors, RoundedWeightsOfLagrangeAndBoxKernels) {
  int n = 0;
  for (const auto& e : weight_vectors()["entries"]) {
    SCOPED_TRACE(entry_name(e));
    const std::string kind = e["kernel"].get<std::string>();
    const int M = e["M"].get<int>(), W = e["W"].get<int>();
    const std::vector<int> expected = ints(e["rounded"]);
    ASSERT_EQ(int(expected.size()), M);
    const Kernel kr = kernel_for(kind, M);
    std::vector<int> g(size_t(M) + 1, -1);
    std::vector<int32_t> m(size_t(M) + 1, -1);
    if (kind == "box") {
      for (const auto& [P, ph] : box_phases()) {
        fixed_weights(kr, ph, P, 1.0, W, g.data());
        EXPECT_EQ(std::vector<int>(g.begin(), g.begin() + M), expected) << "golden, P=" << P << " phase " << ph;
      }
      hw::WeightGenerator::box(M, W, false, m.data());
    } else {
      const int P = e["P"].get<int>(), ph = e["phase"].get<int>();
      fixed_weights(kr, ph, P, 1.0, W, g.data());
      EXPECT_EQ(std::vector<int>(g.begin(), g.begin() + M), expected) << "golden";
      hw::WeightGenerator::lagrange(M, ph, P, W, false, m.data());
    }
    EXPECT_EQ(std::vector<int>(m.begin(), m.begin() + M), expected) << "model";
    ++n;
  }
  EXPECT_EQ(n, 138);
}

// The weights-truncated fault: each weight floored, floor(w 2^W), then the same residual rule.
TEST(HandVectors, TruncatedWeightsAreWhatTheWeightsTruncatedFaultProduces) {
  int n = 0, differ = 0;
  for (const auto& e : weight_vectors()["entries"]) {
    SCOPED_TRACE(entry_name(e));
    const int M = e["M"].get<int>(), W = e["W"].get<int>();
    const std::vector<int> expected = ints(e["truncated"]);
    std::vector<int32_t> m(size_t(M), -1);
    if (e["kernel"] == "box") hw::WeightGenerator::box(M, W, true, m.data());
    else hw::WeightGenerator::lagrange(M, e["phase"].get<int>(), e["P"].get<int>(), W, true, m.data());
    EXPECT_EQ(std::vector<int>(m.begin(), m.end()), expected);
    differ += expected != ints(e["rounded"]);
    ++n;
  }
  EXPECT_EQ(n, 138);
  EXPECT_GT(differ, 0) << "the vectors tell truncation from rounding";
}

// The weights do not depend on the data path's rounding (format.rounding): a core built with
// either gives the same ROM (WEIGHT_LAGRANGE) and box weights (WEIGHT_BOX), and with the
// weights-truncated fault (FAULT register) the truncated column.
TEST(HandVectors, TheWeightRomIsTheSameForEitherDataPathRounding) {
  std::map<std::tuple<int, int, int, int>, std::unique_ptr<WeightCore>> cores;
  int n = 0;
  for (Rounding rounding : {Rounding::nearest, Rounding::truncate}) {
    for (const auto& e : weight_vectors()["entries"]) {
      SCOPED_TRACE(entry_name(e) + " format.rounding=" + to_string(rounding));
      const bool box = e["kernel"] == "box";
      const int M = e["M"].get<int>(), W = e["W"].get<int>();
      const std::vector<std::pair<int, int>> phases =
          box ? box_phases() : std::vector<std::pair<int, int>>{{e["P"].get<int>(), e["phase"].get<int>()}};
      for (const auto& [P, ph] : phases) {
        auto& core = cores[{M, P, W, int(rounding)}];
        if (!core) core = std::make_unique<WeightCore>(M, P, W, rounding);
        const hw::WeightMode mode = box ? hw::WEIGHT_BOX : hw::WEIGHT_LAGRANGE;
        EXPECT_EQ(core->weights(mode, false, ph), ints(e["rounded"])) << "P=" << P << " phase " << ph;
        EXPECT_EQ(core->weights(mode, true, ph), ints(e["truncated"])) << "P=" << P << " phase " << ph << ", truncated";
        ++n;
      }
    }
  }
  EXPECT_GT(n, 2 * 138);
}

// Bias over all 256 phases (P = 8): the mean error, in LSBs of 2^-W, of the taps that do not take
// the residual (that tap absorbs the others' errors, so it is left out). Rounding half up errs by
// [-1/2, 1/2) with a mean of at most 1/(2k) for fractions in steps of 1/k (k >= 2^(P-W) for
// lagrange2, and the exact means derived are 1/128 .. 13/256): |mean| < 0.1. Truncation errs by
// (-1, 0], mean -1/2 + 1/(2k) (the exact means are -63/128 .. -99/256): mean < -0.3.
TEST(HandVectors, RoundedWeightsAreUnbiasedAndTruncatedOnesHalfAnLsbLow) {
  int rows = 0;
  for (const auto& b : weight_vectors()["bias"]) {
    const int M = b["M"].get<int>(), P = b["P"].get<int>(), W = b["W"].get<int>();
    SCOPED_TRACE(b["kernel"].get<std::string>() + " W=" + std::to_string(W));
    const Kernel kr = interpolating_kernel(M);
    double err_g = 0, err_r = 0, err_t = 0;
    int n = 0;
    for (int ph = 0; ph < (1 << P); ++ph) {
      double w[3];  // exact: dyadic, few bits
      const double f = std::ldexp(double(ph), -P);
      if (M == 2) {
        w[0] = 1 - f;
        w[1] = f;
      } else {
        const double t = f - 0.5;
        w[0] = t * (t - 1) / 2;
        w[1] = 1 - t * t;
        w[2] = t * (t + 1) / 2;
      }
      int big = 0;
      for (int l = 1; l < M; ++l)
        if (std::fabs(w[l]) > std::fabs(w[big])) big = l;
      int g[3];
      int32_t r[3], t[3];
      fixed_weights(kr, ph, P, 1.0, W, g);
      hw::WeightGenerator::lagrange(M, ph, P, W, false, r);
      hw::WeightGenerator::lagrange(M, ph, P, W, true, t);
      for (int l = 0; l < M; ++l) {
        if (l == big) continue;
        const double x = std::ldexp(w[l], W);
        err_g += g[l] - x;
        err_r += r[l] - x;
        err_t += t[l] - x;
        ++n;
      }
    }
    ASSERT_EQ(n, b["taps_counted"].get<int>());
    const double mg = err_g / n, mr = err_r / n, mt = err_t / n;
    EXPECT_NEAR(mg, b["mean_error_rounded"].get<double>(), 1e-12) << "golden, rounded";
    EXPECT_NEAR(mr, b["mean_error_rounded"].get<double>(), 1e-12) << "model, rounded";
    EXPECT_NEAR(mt, b["mean_error_truncated"].get<double>(), 1e-12) << "model, truncated";
    EXPECT_LT(std::fabs(mg), 0.1) << "golden's rounded weights are unbiased";
    EXPECT_LT(std::fabs(mr), 0.1) << "the model's rounded weights are unbiased";
    EXPECT_LT(mt, -0.3) << "truncated weights are half an LSB low";
    ++rows;
  }
  EXPECT_EQ(rows, 6);
}

// The DDA phase against the exact offset r A / 2^(2F) (in phase LSBs) over the enabled slots
// 0 .. 255 of slices k = 1 .. 19 (F = 16, P = 8, both M): with the offsets spread evenly modulo
// one phase step, the truncated phase errs by (-1, 0] (mean -1/2) and the rounded one by
// [-1/2, 1/2) (mean 0, up to the +2^-(F-P+1) of half up and about as much from the inner floor).
// Derived: -0.49976 and -0.00043 over 6763 slots; asserted: truncated in (-0.55, -0.45), rounded
// |mean| < 0.05.
TEST(HandVectors, RoundedDdaPhasesAreUnbiasedAndTruncatedOnesHalfAnLsbLow) {
  const json& b = dda_vectors()["phase_bias"];
  const json& view = dda_vectors()["view"];
  const int F = b["F"].get<int>(), P = b["P"].get<int>();
  Factorization fz;
  fz.perspective = true;
  fz.k0 = view["k0"].get<double>();
  fz.ei = view["ei"].get<double>();
  fz.Ti = view["Ti"].get<double>();
  fz.ej = view["ej"].get<double>();
  fz.Tj = view["Tj"].get<double>();
  double err_g = 0, err_t = 0, err_r = 0;
  int n = 0;
  for (const auto& s : b["slices"]) {
    const int M = s["M"].get<int>(), k = s["k"].get<int>();
    const int64_t D = s["D"].get<int64_t>(), A = s["A"].get<int64_t>(), T0 = s["T0"].get<int64_t>();
    SCOPED_TRACE("M=" + std::to_string(M) + " k=" + std::to_string(k));
    const SliceDDA host = slice_dda(fz, interpolating_kernel(M), F, k);
    EXPECT_EQ(host.D, D);
    EXPECT_EQ(host.A, A);
    EXPECT_EQ(host.T0i, T0);
    for (int slot = b["slots"][0].get<int>(); slot <= b["slots"][1].get<int>(); ++slot) {
      const SlotRay g = slot_ray(golden_slice(F, D, A), T0, slot, P);
      const int64_t T = T0 + slot * D;
      const hw::SlotState t = hw::resolve_slot(T, D, A, F, P, false), r = hw::resolve_slot(T, D, A, F, P, true);
      ASSERT_EQ(g.enabled, t.enabled);
      ASSERT_EQ(g.enabled, r.enabled);
      if (!g.enabled) continue;
      const int64_t rem = (g.ray << F) - T;
      const double exact = std::ldexp(double(rem * A), P - 2 * F);  // exact: < 2^34
      err_g += g.phase - exact;
      err_t += t.phase - exact;
      err_r += r.phase - exact;
      ++n;
    }
  }
  ASSERT_EQ(n, b["enabled_count"].get<int>());
  const double mg = err_g / n, mt = err_t / n, mr = err_r / n;
  EXPECT_NEAR(mg, b["mean_error_truncated"].get<double>(), 1e-12) << "golden";
  EXPECT_NEAR(mt, b["mean_error_truncated"].get<double>(), 1e-12) << "model, truncated";
  EXPECT_NEAR(mr, b["mean_error_rounded"].get<double>(), 1e-12) << "model, rounded (phase-rounded fault)";
  EXPECT_GT(mg, -0.55);
  EXPECT_LT(mg, -0.45) << "golden's truncated phase is half an LSB low";
  EXPECT_GT(mt, -0.55);
  EXPECT_LT(mt, -0.45) << "the model's truncated phase is half an LSB low";
  EXPECT_LT(std::fabs(mr), 0.05) << "the rounded phase is unbiased";
}

// ---------------------------------------------------------------- 3. compositing

// fixed_lut from the vectors' piecewise-linear transfer function: entry = llround(value 2^L) at
// the breakpoints and between them (scalar 93, 130).
TEST(HandVectors, TheGoldenTransferTableHoldsTheChosenEntries) {
  const json& all = compositing_vectors();
  int n = 0;
  for (const auto& fmt : all["formats"]) {
    SCOPED_TRACE("L=" + std::to_string(fmt["L"].get<int>()));
    const auto lut = fixed_lut(compositing_formats(fmt, all, Rounding::nearest), transfer_function(fmt));
    for (const auto& [idx, rgba] : lut_of(fmt)) {
      ASSERT_LT(size_t(idx), lut.size());
      EXPECT_EQ(std::vector<int64_t>(lut[size_t(idx)].begin(), lut[size_t(idx)].end()), rgba) << "entry " << idx;
      ++n;
    }
  }
  EXPECT_EQ(n, 20);
}

// Front to back, per sample with entry (r, g, b, a): t = R((2^A - acc_a) a, L),
// acc_a = min(acc_a + t, 2^A), acc_c = min(acc_c + R(t c, A + L - C), 2^C); R rounds half up
// (nearest) or floors (truncate). Golden's FixedCompositor on a 1x1 base plane, its LUT from the
// vectors' transfer function; the accumulator after every sample.
TEST(HandVectors, FrontToBackCompositingOfTheGoldenReference) {
  const json& all = compositing_vectors();
  int steps = 0;
  for (const auto& fmt : all["formats"]) {
    for (Rounding rounding : {Rounding::nearest, Rounding::truncate}) {
      const Formats fm = compositing_formats(fmt, all, rounding);
      const TransferFunction tf = transfer_function(fmt);
      for (const auto& sq : fmt["sequences"]) {
        SCOPED_TRACE("(L, A, C) = (" + std::to_string(fm.lut_bits) + ", " + std::to_string(fm.alpha_bits) + ", " +
                     std::to_string(fm.color_bits) + ") " + to_string(rounding) + ": " + sq["what"].get<std::string>());
        FixedCompositor fc(fm, tf, 1, 1);
        int i = 0;
        for (const auto& st : sq[to_string(rounding)]) {
          fc.composite(0, 0, st["sample"].get<int>());
          EXPECT_EQ(fc.alpha_acc(0, 0), st["a"].get<int64_t>()) << "alpha after sample " << i;
          const auto c = fc.color_acc(0, 0);
          EXPECT_EQ(std::vector<int64_t>(c.begin(), c.end()), st["rgb"].get<std::vector<int64_t>>())
              << "colour after sample " << i;
          ++i;
          ++steps;
        }
      }
    }
  }
  EXPECT_EQ(steps, 80);
}

// The same sequences through the model's compositing (modules/compositing.h) with the entries
// given directly.
TEST(HandVectors, FrontToBackCompositingOfTheModel) {
  const json& all = compositing_vectors();
  int steps = 0;
  for (const auto& fmt : all["formats"]) {
    const auto lut = lut_of(fmt);
    for (bool nearest : {true, false}) {
      const hw::Compositing comp{fmt["L"].get<int>(), fmt["A"].get<int>(), fmt["C"].get<int>(), nearest};
      for (const auto& sq : fmt["sequences"]) {
        SCOPED_TRACE("(L, A, C) = (" + std::to_string(comp.L) + ", " + std::to_string(comp.A) + ", " +
                     std::to_string(comp.C) + ") " + (nearest ? "nearest" : "truncate") + ": " +
                     sq["what"].get<std::string>());
        hw::Accum acc;
        int i = 0;
        for (const auto& st : sq[nearest ? "nearest" : "truncate"]) {
          const auto& e = lut.at(st["sample"].get<int>());
          hw::LutEntry entry;
          entry.r = uint32_t(e[0]);
          entry.g = uint32_t(e[1]);
          entry.b = uint32_t(e[2]);
          entry.a = uint32_t(e[3]);
          acc = comp.composite(acc, entry);
          const auto rgb = st["rgb"].get<std::vector<uint32_t>>();
          EXPECT_EQ(acc.a, st["a"].get<uint32_t>()) << "alpha after sample " << i;
          EXPECT_EQ(acc.r, rgb[0]) << "red after sample " << i;
          EXPECT_EQ(acc.g, rgb[1]) << "green after sample " << i;
          EXPECT_EQ(acc.b, rgb[2]) << "blue after sample " << i;
          ++i;
          ++steps;
        }
      }
    }
  }
  EXPECT_EQ(steps, 80);
}
