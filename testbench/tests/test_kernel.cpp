// Kernels (ARCHITECTURE.md §1): the weights sum to 1, Lagrange reproduces polynomials, nearest picks the
// nearest voxel, the fixed-point weight generator is exact in its sum.
#include <gtest/gtest.h>

#include <cmath>

#include "golden/kernel.h"

using namespace ppconv;

namespace {

Kernel make(KernelKind k, double sigma_max = 1.0, int width = 3) {
  Kernel kr;
  kr.kind = k;
  kr.width = width;
  kr.M = kernel_taps(k, width, sigma_max);
  return kr;
}

const KernelKind kAll[] = {KernelKind::nearest, KernelKind::lagrange2, KernelKind::lagrange3,
                           KernelKind::box,     KernelKind::aa_box,    KernelKind::aa_tent};

// Sample at x taken from the slot whose cell holds it, as the renderers do.
double sample(const Kernel& kr, double x, double inv_sigma, double (*v)(double)) {
  const double slot = std::floor(x - kr.phi());
  const double f = x - kr.phi() - slot;
  double w[64];
  kr.weights(f, inv_sigma, w);
  double s = 0;
  for (int l = 0; l < kr.M; ++l) s += w[l] * v(slot + kr.first_tap_offset() + l);
  return s;
}

}  // namespace

TEST(Kernel, WeightsSumToOneForEveryDelta) {
  for (KernelKind k : kAll)
    for (double sigma : {1.0, 1.37, 2.0, 3.9}) {
      const Kernel kr = make(k, sigma);
      for (int n = 0; n < 1000; ++n) {
        const double f = n / 1000.0;  // 0 .. just below 1
        double w[64];
        kr.weights(f, 1.0 / sigma, w);
        double s = 0;
        for (int l = 0; l < kr.M; ++l) s += w[l];
        EXPECT_NEAR(s, 1.0, 1e-12) << to_string(k) << " sigma " << sigma << " f " << f;
      }
      double w[64];
      kr.weights(std::nextafter(1.0, 0.0), 1.0 / sigma, w);  // delta just below 1
      double s = 0;
      for (int l = 0; l < kr.M; ++l) s += w[l];
      EXPECT_NEAR(s, 1.0, 1e-12) << to_string(k);
    }
}

TEST(Kernel, Lagrange2ReproducesLinearDataExactly) {
  const Kernel kr = make(KernelKind::lagrange2);
  auto lin = [](double i) { return 3.0 - 0.7 * i; };
  for (double x = 2.0; x < 20.0; x += 0.0137) EXPECT_NEAR(sample(kr, x, 1.0, lin), lin(x), 1e-12) << x;
}

TEST(Kernel, Lagrange3ReproducesQuadraticDataExactly) {
  const Kernel kr = make(KernelKind::lagrange3);
  auto quad = [](double i) { return 1.5 + 0.25 * i - 0.125 * i * i; };
  for (double x = 2.0; x < 20.0; x += 0.0137) EXPECT_NEAR(sample(kr, x, 1.0, quad), quad(x), 1e-11) << x;
}

TEST(Kernel, Lagrange2DoesNotReproduceQuadraticData) {  // the two tests above can fail
  const Kernel kr = make(KernelKind::lagrange2);
  auto quad = [](double i) { return i * i; };
  EXPECT_GT(std::fabs(sample(kr, 5.5, 1.0, quad) - quad(5.5)), 0.2);
}

TEST(Kernel, NearestPicksTheNearestVoxel) {
  const Kernel kr = make(KernelKind::nearest);
  EXPECT_EQ(kr.M, 1);
  auto ident = [](double i) { return i; };
  for (double x = -0.49; x < 12.0; x += 0.031) EXPECT_EQ(sample(kr, x, 1.0, ident), std::floor(x + 0.5)) << x;
  EXPECT_EQ(sample(kr, 2.5, 1.0, ident), 3.0);  // ties go up (cell [i - 1/2, i + 1/2))
}

TEST(Kernel, Lagrange3UsesTheRoundedCentreAndCanOvershoot) {
  const Kernel kr = make(KernelKind::lagrange3);
  double w[3];
  kr.weights(0.5, 1.0, w);  // x on the voxel: (0, 1, 0)
  EXPECT_DOUBLE_EQ(w[0], 0);
  EXPECT_DOUBLE_EQ(w[1], 1);
  EXPECT_DOUBLE_EQ(w[2], 0);
  kr.weights(0.0, 1.0, w);  // tau = -1/2: (3/8, 3/4, -1/8)
  EXPECT_DOUBLE_EQ(w[0], 0.375);
  EXPECT_DOUBLE_EQ(w[1], 0.75);
  EXPECT_DOUBLE_EQ(w[2], -0.125);
  auto step = [](double i) { return i >= 5 ? 255.0 : 0.0; };
  EXPECT_GT(sample(kr, 5.2, 1.0, step), 255.0);  // overshoot above the voxel range
  EXPECT_LT(sample(kr, 3.8, 1.0, step), 0.0);    // and below it: clamping is needed
}

TEST(Kernel, BoxHasAFixedWeightWhateverThePhase) {
  const Kernel kr = make(KernelKind::box, 1.0, 5);
  EXPECT_EQ(kr.M, 5);
  double w[5];
  for (double f : {0.0, 0.3, 0.99}) {
    kr.weights(f, 1.0, w);
    for (double x : w) EXPECT_DOUBLE_EQ(x, 0.2);
  }
}

TEST(Kernel, TapCountFollowsEquation2ForTheAntialiasingKernels) {
  // M = 1 - k_max/k_0 = sigma_max (equation 2), plus one for a closed footprint.
  EXPECT_EQ(kernel_taps(KernelKind::aa_box, 3, 1.0), 2);
  EXPECT_EQ(kernel_taps(KernelKind::aa_box, 3, 2.0), 3);
  EXPECT_EQ(kernel_taps(KernelKind::aa_box, 3, 2.01), 4);
  EXPECT_EQ(kernel_taps(KernelKind::aa_tent, 3, 1.0), 3);
  EXPECT_EQ(kernel_taps(KernelKind::aa_tent, 3, 1.6), 5);
  EXPECT_EQ(kernel_taps(KernelKind::lagrange3, 3, 7.0), 3);  // interpolating kernels do not grow
}

TEST(Kernel, AntialiasingFootprintCoversSigmaVoxels) {
  // The box of width sigma around the sample must fall inside the M taps for every phase.
  for (double sigma : {1.0, 1.5, 2.0, 2.7, 3.0}) {
    const Kernel kr = make(KernelKind::aa_box, sigma);
    for (int n = 0; n < 200; ++n) {
      const double f = (n + 0.5) / 200.0;  // off the ties, where rounding decides either way
      double w[64];
      kr.weights(f, 1.0 / sigma, w);
      int nonzero = 0;
      for (int l = 0; l < kr.M; ++l) nonzero += w[l] > 0;
      const double x = kr.phi() + f;  // slot 0
      int inside = 0;                 // integers in [x - sigma/2, x + sigma/2)
      for (int i = -10; i <= 10; ++i) inside += (i >= x - sigma / 2 && i < x + sigma / 2);
      EXPECT_EQ(nonzero, inside) << "sigma " << sigma << " f " << f;
    }
  }
}

TEST(FixedWeights, SumToExactlyOneAndStayWithinOneStepPlusResidual) {
  for (KernelKind k : kAll)
    for (int W : {6, 8, 10, 12}) {
      const Kernel kr = make(k, 2.3);
      const int P = 8;
      for (int phase = 0; phase < (1 << P); ++phase) {
        int w[64];
        double wf[64];
        fixed_weights(kr, phase, P, 1 / 2.3, W, w);
        kr.weights(phase / 256.0, 1 / 2.3, wf);
        long sum = 0;
        for (int l = 0; l < kr.M; ++l) {
          sum += w[l];
          EXPECT_LE(std::fabs(w[l] - wf[l] * (1 << W)), 0.5 * kr.M + 1e-9) << to_string(k) << " W " << W;
        }
        EXPECT_EQ(sum, 1L << W) << to_string(k) << " phase " << phase;
      }
    }
}
