// Scene files (README "Scene keys"): the documented defaults, every key read into the scene,
// and --set overrides of every value type, bad override syntax included.
#include "tests/scene_test_util.h"

using namespace ppconv;
using namespace ppconv::scene_test;

// ---------------------------------------------------------------------------------- defaults
// An empty scene is valid: every key has a documented default (README "Scenes").

TEST(SceneDefaults, EmptySceneRecordsItsFileAndFolder) {
  const Scene s = parse_scene_toml("", "empty.toml", "some/dir");
  EXPECT_EQ(s.file, "empty.toml");
  EXPECT_EQ(s.dir, "some/dir");
  EXPECT_EQ(s.description, "");
}

TEST(SceneDefaults, VolumeIsABuiltin64CubedSphereWithPeriod16AndUint8) {
  const Scene s = parse("");
  EXPECT_EQ(s.volume.source, "builtin");
  EXPECT_EQ(s.volume.name, "sphere");
  EXPECT_EQ(s.volume.size, (std::array<int, 3>{64, 64, 64}));
  EXPECT_EQ(s.volume.period, 16);
  EXPECT_EQ(s.volume.type, "uint8");
  EXPECT_EQ(s.volume.path, "");
  EXPECT_EQ(s.volume.dims, (std::array<int, 3>{0, 0, 0}));
}

TEST(SceneDefaults, ViewIsParallelYaw30Pitch20Distance2Image256x256) {
  const Scene s = parse("");
  EXPECT_FALSE(s.view.perspective);
  EXPECT_DOUBLE_EQ(s.view.yaw, 30.0);
  EXPECT_DOUBLE_EQ(s.view.pitch, 20.0);
  EXPECT_DOUBLE_EQ(s.view.distance, 2.0);
  EXPECT_EQ(s.view.image_w, 256);
  EXPECT_EQ(s.view.image_h, 256);
}

TEST(SceneDefaults, KernelIsLagrange2WithWidth3) {
  const Scene s = parse("");
  EXPECT_EQ(s.kernel.kind, KernelKind::lagrange2);
  EXPECT_EQ(s.kernel.width, 3);
}

TEST(SceneDefaults, HardwareIs4PipelinesMemoryCycle8nsAndAutoV) {
  const Scene s = parse("");
  EXPECT_EQ(s.hardware.pipelines, 4);
  EXPECT_DOUBLE_EQ(s.hardware.memory_cycle_ns, 8.0);
  EXPECT_EQ(s.hardware.V, 0);
}

TEST(SceneDefaults, FormatsAreThoseOfFormatH) {
  const Formats& f = parse("").format;
  EXPECT_EQ(f.voxel_bits, 8);
  EXPECT_EQ(f.weight_frac_bits, 10);
  EXPECT_EQ(f.phase_bits, 8);
  EXPECT_EQ(f.guard_bits, 4);
  EXPECT_EQ(f.dda_frac_bits, 0);  // auto
  EXPECT_EQ(f.lut_bits, 12);
  EXPECT_EQ(f.lut_index_bits, 0);  // = voxel bits
  EXPECT_EQ(f.lut_index(), 8);
  EXPECT_EQ(f.color_bits, 16);
  EXPECT_EQ(f.alpha_bits, 16);
  EXPECT_EQ(f.rounding, Rounding::nearest);
  EXPECT_TRUE(f.saturate);
  EXPECT_EQ(f.stage_bits(), 8 + 4 + 2);
  // The scene's defaults and the struct's are the same numbers.
  const Formats d;
  EXPECT_EQ(f.weight_frac_bits, d.weight_frac_bits);
  EXPECT_EQ(f.phase_bits, d.phase_bits);
  EXPECT_EQ(f.guard_bits, d.guard_bits);
  EXPECT_EQ(f.lut_bits, d.lut_bits);
  EXPECT_EQ(f.color_bits, d.color_bits);
  EXPECT_EQ(f.alpha_bits, d.alpha_bits);
}

TEST(SceneDefaults, RenderLevelIsGoldenFloatWithPostClassification) {
  const Scene s = parse("");
  EXPECT_EQ(s.render.level, "golden-float");
  EXPECT_EQ(s.render.classification, "post");
  EXPECT_FALSE(s.render.opacity_correction);
  EXPECT_EQ(s.render.opacity_bits, 0);
  EXPECT_EQ(s.render.raycast_mipmap, 0);
  EXPECT_EQ(s.render.raycast_supersample, 1);
}

TEST(SceneDefaults, TransferIsAWhiteRampToHalfOpacity) {
  const Scene s = parse("");
  ASSERT_EQ(s.transfer.opacity.size(), 2u);
  EXPECT_EQ(s.transfer.opacity[0], (std::pair<double, double>{0, 0.0}));
  EXPECT_EQ(s.transfer.opacity[1], (std::pair<double, double>{255, 0.5}));
  ASSERT_EQ(s.transfer.color.size(), 1u);
  EXPECT_EQ(s.transfer.color[0].first, 0);
  EXPECT_EQ(s.transfer.color[0].second, (std::array<double, 3>{1, 1, 1}));
}

TEST(SceneDefaults, PerspectiveDistanceDefaultsTo2) {
  const Scene s = parse("[view]\nprojection = \"perspective\"\n");
  EXPECT_TRUE(s.view.perspective);
  EXPECT_DOUBLE_EQ(s.view.distance, 2.0);
}

TEST(SceneDefaults, Uint16RawVolumeHas16BitVoxels) {
  const Scene s = parse("[volume]\nsource = \"raw\"\npath = \"v.raw\"\ndims = [2, 2, 2]\ntype = \"uint16\"\n");
  EXPECT_EQ(s.format.voxel_bits, 16);
  EXPECT_EQ(s.format.lut_index(), 12);  // at most 12 index bits
  EXPECT_EQ(parse("[volume]\nsource = \"raw\"\npath = \"v.raw\"\ndims = [2, 2, 2]\n").format.voxel_bits, 8);
}

// ------------------------------------------------------------------------------- every key

TEST(SceneKeys, EveryDocumentedKeyIsReadIntoTheScene) {
  const Scene s = parse(R"(
description = "all keys"
[volume]
source = "builtin"
name = "checker"
size = [8, 16, 32]
period = 4
path = "unused.raw"
dims = [1, 2, 3]
type = "uint16"
[transfer]
opacity = [[0, 0.0], [100, 0.25], [255, 1.0]]
color = [[0, [0.1, 0.2, 0.3]], [255, [0.4, 0.5, 0.6]]]
[view]
projection = "perspective"
yaw = -12.5
pitch = 7
distance = 3.25
image = [64, 48]
[kernel]
name = "box"
width = 5
[hardware]
pipelines = 8
memory_cycle_ns = 10
V = 64
[format]
weight_frac_bits = 12
phase_bits = 6
guard_bits = 3
dda_frac_bits = 20
lut_bits = 10
lut_index_bits = 6
color_bits = 14
alpha_bits = 15
rounding = "truncate"
saturation = "wrap"
[render]
level = "golden-fixed"
classification = "pre"
opacity_correction = true
opacity_bits = 8
raycast_mipmap = true
raycast_supersample = 3
)");
  EXPECT_EQ(s.description, "all keys");
  EXPECT_EQ(s.volume.name, "checker");
  EXPECT_EQ(s.volume.size, (std::array<int, 3>{8, 16, 32}));
  EXPECT_EQ(s.volume.period, 4);
  EXPECT_EQ(s.volume.path, "unused.raw");
  EXPECT_EQ(s.volume.dims, (std::array<int, 3>{1, 2, 3}));
  EXPECT_EQ(s.volume.type, "uint16");
  ASSERT_EQ(s.transfer.opacity.size(), 3u);
  EXPECT_DOUBLE_EQ(s.transfer.opacity[1].first, 100);
  EXPECT_DOUBLE_EQ(s.transfer.opacity[1].second, 0.25);
  ASSERT_EQ(s.transfer.color.size(), 2u);
  EXPECT_DOUBLE_EQ(s.transfer.color[1].second[2], 0.6);
  EXPECT_TRUE(s.view.perspective);
  EXPECT_DOUBLE_EQ(s.view.yaw, -12.5);
  EXPECT_DOUBLE_EQ(s.view.pitch, 7);
  EXPECT_DOUBLE_EQ(s.view.distance, 3.25);
  EXPECT_EQ(s.view.image_w, 64);
  EXPECT_EQ(s.view.image_h, 48);
  EXPECT_EQ(s.kernel.kind, KernelKind::box);
  EXPECT_EQ(s.kernel.width, 5);
  EXPECT_EQ(s.hardware.pipelines, 8);
  EXPECT_DOUBLE_EQ(s.hardware.memory_cycle_ns, 10);
  EXPECT_EQ(s.hardware.V, 64);
  EXPECT_EQ(s.format.weight_frac_bits, 12);
  EXPECT_EQ(s.format.phase_bits, 6);
  EXPECT_EQ(s.format.guard_bits, 3);
  EXPECT_EQ(s.format.dda_frac_bits, 20);
  EXPECT_EQ(s.format.lut_bits, 10);
  EXPECT_EQ(s.format.lut_index_bits, 6);
  EXPECT_EQ(s.format.color_bits, 14);
  EXPECT_EQ(s.format.alpha_bits, 15);
  EXPECT_EQ(s.format.rounding, Rounding::truncate);
  EXPECT_FALSE(s.format.saturate);
  EXPECT_EQ(s.render.level, "golden-fixed");
  EXPECT_EQ(s.render.classification, "pre");
  EXPECT_TRUE(s.render.opacity_correction);
  EXPECT_EQ(s.render.opacity_bits, 8);
  EXPECT_EQ(s.render.raycast_mipmap, 1);
  EXPECT_EQ(s.render.raycast_supersample, 3);
}

TEST(SceneKeys, EveryKernelNameIsAccepted) {
  const std::vector<std::pair<std::string, KernelKind>> names = {
      {"nearest", KernelKind::nearest}, {"lagrange2", KernelKind::lagrange2}, {"lagrange3", KernelKind::lagrange3},
      {"box", KernelKind::box},         {"aa-box", KernelKind::aa_box},       {"aa-tent", KernelKind::aa_tent}};
  for (const auto& [name, kind] : names)
    EXPECT_EQ(parse("[kernel]\nname = \"" + name + "\"\n").kernel.kind, kind) << name;
}

TEST(SceneKeys, EveryPhantomNameIsAccepted) {
  for (const char* name : {"cube", "checker", "sphere", "engine"})
    EXPECT_EQ(parse(std::string("[volume]\nname = \"") + name + "\"\n").volume.name, name);
}

TEST(SceneKeys, IntegersAreAcceptedWhereFloatsAreExpected) {
  const Scene s = parse("[view]\nyaw = 45\npitch = -3\ndistance = 4\n[hardware]\nmemory_cycle_ns = 5\n");
  EXPECT_DOUBLE_EQ(s.view.yaw, 45);
  EXPECT_DOUBLE_EQ(s.view.pitch, -3);
  EXPECT_DOUBLE_EQ(s.view.distance, 4);
  EXPECT_DOUBLE_EQ(s.hardware.memory_cycle_ns, 5);
}

TEST(SceneKeys, VolumeSizeMayBeASingleSideForACube) {
  // scene.cpp reads `volume.size = N` as [N, N, N] (README).
  const Scene s = parse("[volume]\nsize = 16\n");
  EXPECT_EQ(s.volume.size, (std::array<int, 3>{16, 16, 16}));
}

// ------------------------------------------------------------------------------ overrides

TEST(SceneOverrides, NumberReplacesTheFileValue) {
  const Scene s = parse("[view]\nyaw = 10\n", {"view.yaw=45"});
  EXPECT_DOUBLE_EQ(s.view.yaw, 45);
  EXPECT_DOUBLE_EQ(parse("", {"view.pitch=-12.5"}).view.pitch, -12.5);
  EXPECT_EQ(parse("", {"hardware.pipelines=8"}).hardware.pipelines, 8);
}

TEST(SceneOverrides, BareStringIsAString) {
  EXPECT_EQ(parse("", {"kernel.name=nearest"}).kernel.kind, KernelKind::nearest);
  EXPECT_EQ(parse("", {"kernel.name=aa-tent"}).kernel.kind, KernelKind::aa_tent);  // not valid TOML bare
  EXPECT_TRUE(parse("", {"view.projection=perspective"}).view.perspective);
  EXPECT_EQ(parse("", {"volume.source=raw", "volume.path=data/head.raw", "volume.dims=[2,2,2]"}).volume.path,
            "data/head.raw");
}

TEST(SceneOverrides, QuotedStringIsAString) {
  EXPECT_EQ(parse("", {"kernel.name=\"box\""}).kernel.kind, KernelKind::box);
  EXPECT_EQ(parse("", {"render.level='golden-fixed'"}).render.level, "golden-fixed");
}

TEST(SceneOverrides, ArrayIsAnArray) {
  const Scene s = parse("", {"view.image=[64, 48]", "volume.size=[8,16,32]"});
  EXPECT_EQ(s.view.image_w, 64);
  EXPECT_EQ(s.view.image_h, 48);
  EXPECT_EQ(s.volume.size, (std::array<int, 3>{8, 16, 32}));
  const Scene t = parse("", {"transfer.opacity=[[0, 0.0], [128, 1.0]]"});
  ASSERT_EQ(t.transfer.opacity.size(), 2u);
  EXPECT_DOUBLE_EQ(t.transfer.opacity[1].first, 128);
  EXPECT_DOUBLE_EQ(t.transfer.opacity[1].second, 1.0);
}

TEST(SceneOverrides, BoolIsABool) {
  const Scene s = parse("[render]\nopacity_correction = false\n", {"render.opacity_correction=true",
                                                                    "render.raycast_mipmap=true"});
  EXPECT_TRUE(s.render.opacity_correction);
  EXPECT_EQ(s.render.raycast_mipmap, 1);
  EXPECT_FALSE(parse("[render]\nopacity_correction = true\n", {"render.opacity_correction=false"})
                   .render.opacity_correction);
}

TEST(SceneOverrides, CreateAMissingSection) {
  const Scene s = parse("[view]\nyaw = 1\n", {"format.guard_bits=2"});
  EXPECT_EQ(s.format.guard_bits, 2);
  EXPECT_DOUBLE_EQ(s.view.yaw, 1);
}

TEST(SceneOverrides, ApplyInOrderSoTheLastWins) {
  EXPECT_DOUBLE_EQ(parse("", {"view.yaw=1", "view.yaw=2"}).view.yaw, 2);
}

TEST(SceneOverrides, LeaveOtherKeysOfTheSectionAlone) {
  const Scene s = parse("[view]\nyaw = 11\npitch = 12\n", {"view.yaw=40"});
  EXPECT_DOUBLE_EQ(s.view.yaw, 40);
  EXPECT_DOUBLE_EQ(s.view.pitch, 12);
}

TEST(SceneOverrides, ApplyToBuiltinScenes) {
  const Scene s = load_scene("builtin:fig11a", {"kernel.name=nearest", "view.image=[32, 32]"});
  EXPECT_EQ(s.kernel.kind, KernelKind::nearest);
  EXPECT_EQ(s.view.image_w, 32);
  EXPECT_EQ(s.volume.name, "cube");  // the rest of the builtin is kept
}

TEST(SceneOverrides, AreValidatedLikeFileValues) {
  EXPECT_TRUE(throws_input_error([] { parse("", {"kernel.name=gaussian"}); }, "kernel.name", "test.toml"));
  EXPECT_TRUE(throws_input_error([] { parse("", {"kernel.width=three"}); }, "kernel.width", "test.toml"));
  EXPECT_TRUE(throws_input_error([] { parse("", {"view.yaw=nan"}); }, "view.yaw", "test.toml"));
  EXPECT_TRUE(throws_input_error([] { parse("", {"view.distance=inf"}); }, "view.distance", "test.toml"));
  EXPECT_TRUE(throws_input_error([] { parse("", {"view.pitch=-inf"}); }, "view.pitch", "test.toml"));
  EXPECT_TRUE(throws_input_error([] { parse("", {"view.yawn=3"}); }, "view.yawn", "test.toml"));
  EXPECT_TRUE(throws_input_error([] { parse("", {"viewx.yaw=3"}); }, "viewx", "test.toml"));
}

struct BadSet {
  const char* name;
  const char* set;
  const char* field;
};

class BadSyntax : public ::testing::TestWithParam<BadSet> {};

TEST_P(BadSyntax, IsAnInputErrorNamingTheFileAndTheArgument) {
  const BadSet& c = GetParam();
  EXPECT_TRUE(throws_input_error([&] { parse("", {c.set}); }, c.field, "test.toml"));
  try {
    parse("", {c.set});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("section.key=value"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(SceneOverrides, BadSyntax,
                         ::testing::Values(BadSet{"NoEquals", "view.yaw", "view.yaw"},
                                           BadSet{"NoKeyBeforeEquals", "=3", "=3"},
                                           BadSet{"NoSection", "yaw=3", "yaw"},
                                           BadSet{"EmptySection", ".yaw=3", ".yaw"},
                                           BadSet{"EmptyKey", "view.=3", "view."}),
                         [](const ::testing::TestParamInfo<BadSet>& i) { return std::string(i.param.name); });
