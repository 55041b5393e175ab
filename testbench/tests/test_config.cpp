// The elaborated configuration (one configuration function for every level): V, N_p, M and the
// DDA bits as Config elaborates them, and the bad input prepare() finds.
#include "tests/scene_test_util.h"

using namespace ppconv;
using namespace ppconv::scene_test;

// ---------------------------------------------------------- bad input found by prepare()

TEST(ScenePrepare, EyeInsideTheVolumeNamesViewDistance) {
  const Scene s = parse("[volume]\nsize = [16, 16, 16]\n[view]\nprojection = \"perspective\"\ndistance = 0.2\n",
                        {});
  EXPECT_TRUE(throws_input_error([&] { prepare(s); }, "view.distance", "test.toml"));
}

TEST(ScenePrepare, AnEyeInsideTheBoxOffAnAxisNamesViewDistanceAndItsRange) {
  // yaw 30 at distance 0.4 puts the eye at (4.3, 7.5, 2.0) in a 16^3 volume: inside its box
  const Scene s =
      parse("[volume]\nsize = [16, 16, 16]\n[view]\nprojection = \"perspective\"\ndistance = 0.4\nyaw = 30\npitch = 0\n");
  EXPECT_TRUE(throws_input_error([&] { prepare(s); }, "view.distance", "test.toml"));
  try {
    prepare(s);
  } catch (const InputError& e) {
    // the eye leaves the box at D = 8 / cos 30 = 9.24 voxels from the centre: distance 0.577
    EXPECT_NE(std::string(e.what()).find("must be greater than 0.578"), std::string::npos) << e.what();
  }
  // Just outside it, the same view renders (in two parts: its rays span the x and z axes).
  const Prepared p = prepare(parse("[volume]\nsize = [16, 16, 16]\n[view]\nprojection = \"perspective\"\n"
                                   "distance = 0.6\nyaw = 30\npitch = 0\nimage = [16, 16]\n"));
  EXPECT_GE(p.parts.size(), 2u);
}

TEST(ScenePrepare, PipelinesNotDividingVNamesHardwarePipelines) {
  const Scene s = parse("[volume]\nsize = [8, 8, 8]\n[hardware]\nV = 10\npipelines = 4\nborder_slots = false\n");
  EXPECT_TRUE(throws_input_error([&] { prepare(s); }, "hardware.pipelines", "test.toml"));
}

TEST(ScenePrepare, VSmallerThanTheVolumeNamesHardwareV) {
  const Scene s = parse("[volume]\nsize = [16, 16, 16]\n[hardware]\nV = 8\n");
  EXPECT_TRUE(throws_input_error([&] { prepare(s); }, "hardware.V", "test.toml"));
}

TEST(ScenePrepare, ElaboratesVNpAndMFromTheScene) {
  const Prepared p = prepare(parse("[volume]\nsize = [10, 7, 5]\n[view]\nimage = [16, 16]\n[kernel]\nname = "
                                   "\"lagrange3\"\n[hardware]\npipelines = 4\n"));
  EXPECT_EQ(p.volume.dims, (std::array<int, 3>{10, 7, 5}));
  EXPECT_EQ(p.cfg.dims, (std::array<int, 3>{10, 7, 5}));
  EXPECT_EQ(p.cfg.V, 12);
  EXPECT_EQ(p.cfg.Np, 4);
  EXPECT_EQ(p.cfg.M, 3);
  EXPECT_EQ(p.cfg.kernel.M, 3);
  EXPECT_EQ(p.cfg.fmt.dda_frac_bits, 8 + 4 + 2 + 2);  // P + ceil log2 12 + ceil log2 3 + 2
  EXPECT_DOUBLE_EQ(p.cfg.memory_cycle_ns, 8);
}

TEST(ScenePrepare, BoxWidthIsM) {
  const Prepared p = prepare(parse("[volume]\nsize = [8, 8, 8]\n[view]\nimage = [8, 8]\n", {"kernel.name=box",
                                                                                           "kernel.width=5"}));
  EXPECT_EQ(p.cfg.M, 5);
}

TEST(ScenePrepare, AntialiasingKernelTapsFollowEquation2) {
  const Prepared p = prepare(parse("[volume]\nsize = [16, 16, 16]\n[view]\nprojection = \"perspective\"\ndistance "
                                   "= 1.2\nyaw = 0\npitch = 0\nimage = [16, 16]\n[kernel]\nname = \"aa-box\"\n"));
  EXPECT_GT(p.fz.sigma_max(), 1.0);
  EXPECT_EQ(p.cfg.M, int(std::ceil(p.fz.sigma_max())) + 1);
  EXPECT_EQ(p.cfg.M, kernel_taps(KernelKind::aa_box, 3, p.fz.sigma_max()));
}

TEST(ScenePrepare, HardwareVIsRespected) {
  const Prepared p = prepare(parse("[volume]\nsize = [8, 8, 8]\n[view]\nimage = [8, 8]\n[hardware]\nV = 16\n"));
  EXPECT_EQ(p.cfg.V, 16);
  EXPECT_EQ(p.cfg.j_delay(), 4);
}

TEST(ScenePrepare, MemoryCycleReachesTheConfig) {
  const Prepared p =
      prepare(parse("[volume]\nsize = [8, 8, 8]\n[view]\nimage = [8, 8]\n", {"hardware.memory_cycle_ns=5.5"}));
  EXPECT_DOUBLE_EQ(p.cfg.memory_cycle_ns, 5.5);
}

// ---------------------------------------------------------------------- config elaboration

TEST(ConfigElaboration, VIsTheLargestSidePaddedToAMultipleOfNp) {
  EXPECT_EQ(elab({10, 7, 5}, 4).V, 12);
  EXPECT_EQ(elab({5, 10, 7}, 4).V, 12);
  EXPECT_EQ(elab({5, 7, 10}, 4).V, 12);
  EXPECT_EQ(elab({10, 7, 5}, 1).V, 10);
  EXPECT_EQ(elab({10, 7, 5}, 2).V, 10);
  EXPECT_EQ(elab({10, 7, 5}, 8).V, 16);
  // each side is stored padded on its own: the layout's extents
  EXPECT_EQ(elab({10, 7, 5}, 4).layout.ext, (std::array<int, 3>{12, 8, 8}));
  EXPECT_EQ(elab({16, 16, 16}, 4).V, 16);  // no padding when it divides
  EXPECT_EQ(elab({1, 1, 1}, 4).V, 4);
}

TEST(ConfigElaboration, KeepsDimsNpAndMemoryCycle) {
  const Config c = elab({10, 7, 5}, 4);
  EXPECT_EQ(c.dims, (std::array<int, 3>{10, 7, 5}));
  EXPECT_EQ(c.Np, 4);
  EXPECT_DOUBLE_EQ(c.memory_cycle_ns, 8);
}

TEST(ConfigElaboration, HardwareVIsRespected) {
  EXPECT_EQ(elab({10, 7, 5}, 4, 16).V, 16);
  EXPECT_EQ(elab({10, 7, 5}, 4, 12).V, 12);
  EXPECT_EQ(elab({4, 4, 4}, 4, 4).V, 4);
}

TEST(ConfigElaboration, NpNotDividingVNamesHardwarePipelines) {
  EXPECT_TRUE(throws_input_error([] { elab({8, 8, 8}, 4, 10); }, "hardware.pipelines", "cfg.toml"));
  EXPECT_TRUE(throws_input_error([] { elab({8, 8, 8}, 3, 8); }, "hardware.pipelines", "cfg.toml"));
}

TEST(ConfigElaboration, VSmallerThanTheVolumeNamesHardwareV) {
  EXPECT_TRUE(throws_input_error([] { elab({10, 7, 5}, 4, 8); }, "hardware.V", "cfg.toml"));
  EXPECT_TRUE(throws_input_error([] { elab({5, 7, 10}, 1, 9); }, "hardware.V", "cfg.toml"));
}

TEST(ConfigElaboration, VAbove4096NamesHardwareV) {
  EXPECT_TRUE(throws_input_error([] { elab({8, 8, 8}, 4, 4100); }, "hardware.V", "cfg.toml"));
  EXPECT_TRUE(throws_input_error([] { elab({4096, 8, 8}, 4); }, "hardware.V", "cfg.toml"));
  // the hardware's N_p is a power of two
  EXPECT_TRUE(throws_input_error([] { elab({12, 8, 8}, 3); }, "hardware.pipelines", "cfg.toml"));  // pads to 4098
}

TEST(ConfigElaboration, PipelinesAndMemoryCycleOutOfRangeAreInputErrors) {
  Kernel k;
  EXPECT_TRUE(throws_input_error([&] { elaborate({8, 8, 8}, 8, k, Formats{}, 0, 8, "cfg.toml"); },
                                 "hardware.pipelines", "cfg.toml"));
  EXPECT_TRUE(throws_input_error([&] { elaborate({8, 8, 8}, 8, k, Formats{}, 257, 8, "cfg.toml"); },
                                 "hardware.pipelines", "cfg.toml"));
  EXPECT_TRUE(throws_input_error([&] { elaborate({8, 8, 8}, 8, k, Formats{}, 4, 0, "cfg.toml"); },
                                 "hardware.memory_cycle_ns", "cfg.toml"));
  EXPECT_TRUE(throws_input_error([&] { elaborate({8, 8, 8}, 8, k, Formats{}, 4, std::nan(""), "cfg.toml"); },
                                 "hardware.memory_cycle_ns", "cfg.toml"));
}

TEST(ConfigElaboration, DdaFracBitsAutoIsPPlusLog2VPlusLog2MPlus2) {
  // F = P + ceil(log2 V) + ceil(log2 M) + 2 (format.h step 2).
  EXPECT_EQ(elab({16, 16, 16}, 4, 0, KernelKind::lagrange2, 2).fmt.dda_frac_bits, 8 + 4 + 1 + 2);
  EXPECT_EQ(elab({10, 7, 5}, 4, 0, KernelKind::lagrange3, 3).fmt.dda_frac_bits, 8 + 4 + 2 + 2);
  EXPECT_EQ(elab({4, 4, 4}, 4, 0, KernelKind::nearest, 1).fmt.dda_frac_bits, 8 + 2 + 0 + 2);
  EXPECT_EQ(elab({1024, 8, 8}, 4, 0, KernelKind::lagrange3, 3).fmt.dda_frac_bits, 8 + 10 + 2 + 2);
  EXPECT_EQ(elab({1000, 8, 8}, 8, 0, KernelKind::box, 5).fmt.dda_frac_bits, 8 + 10 + 3 + 2);  // V = 1000
  Formats f;
  f.phase_bits = 6;
  EXPECT_EQ(elab({64, 64, 64}, 4, 0, KernelKind::lagrange2, 2, f).fmt.dda_frac_bits, 6 + 6 + 1 + 2);
}

TEST(ConfigElaboration, DdaFracBitsGrowWithV) {
  int last = 0;
  for (int V = 4; V <= 1024; V *= 2) {
    const int F = elab({V, V, V}, 4, 0, KernelKind::lagrange2, 2).fmt.dda_frac_bits;
    EXPECT_EQ(F, last ? last + 1 : F) << "V " << V;
    last = F;
  }
}

TEST(ConfigElaboration, ExplicitDdaFracBitsAreKept) {
  Formats f;
  f.dda_frac_bits = 20;
  EXPECT_EQ(elab({16, 16, 16}, 4, 0, KernelKind::lagrange2, 2, f).fmt.dda_frac_bits, 20);
  f.dda_frac_bits = 9;
  EXPECT_EQ(elab({1024, 8, 8}, 4, 0, KernelKind::lagrange2, 2, f).fmt.dda_frac_bits, 9);
}

TEST(ConfigElaboration, AutoDdaFracBitsStayWithin30AtTheLargestConfiguration) {
  // V <= 1024 and phase_bits <= 12 (format.cpp): 12 + 10 + ceil(log2 32) + 2 = 29, and with
  // M = 33 (the largest the front door takes) 30: the auto rule never exceeds the DDA's 30 bits.
  Formats f;
  f.phase_bits = 12;
  EXPECT_EQ(elab({1024, 8, 8}, 4, 0, KernelKind::aa_box, 32, f).fmt.dda_frac_bits, 29);
  EXPECT_TRUE(throws_input_error([&] { elab({1025, 8, 8}, 1, 0, KernelKind::lagrange2, 2, f); }, "hardware.V", "cfg.toml"));
}

TEST(ConfigElaboration, CarriesKernelMAndVoxelBits) {
  Kernel k;
  k.kind = KernelKind::box;
  k.width = 5;
  k.M = 5;
  const Config c = elaborate({8, 8, 8}, 16, k, Formats{}, 4, 8, "cfg.toml");
  EXPECT_EQ(c.M, 5);
  EXPECT_EQ(c.kernel.kind, KernelKind::box);
  EXPECT_EQ(c.kernel.M, 5);
  EXPECT_EQ(c.fmt.voxel_bits, 16);
  EXPECT_EQ(c.fmt.stage_bits(), 16 + 4 + 2);
}
