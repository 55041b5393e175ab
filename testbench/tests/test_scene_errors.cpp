// Bad scene values (README "Bad input"): every one an InputError naming the file and the field,
// on one line.
#include "tests/scene_test_util.h"

using namespace ppconv;
using namespace ppconv::scene_test;

// ---------------------------------------------------------------------- bad scene values

struct BadScene {
  const char* name;
  const char* toml;
  const char* field;
};

class BadValue : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadValue, NamesTheFileAndTheField) {
  const BadScene& c = GetParam();
  EXPECT_TRUE(throws_input_error([&] { parse_scene_toml(c.toml, "bad-scene.toml", "."); }, c.field, "bad-scene.toml"));
}

INSTANTIATE_TEST_SUITE_P(
    SceneInputError, BadValue,
    ::testing::Values(
        BadScene{"MalformedToml", "[volume\nsource = \"builtin\"\n", "toml"},
        BadScene{"MalformedValue", "[view]\nyaw = = 3\n", "toml"},
        BadScene{"UnknownSection", "[viewx]\nyaw = 1\n", "viewx"},
        BadScene{"UnknownKey", "[view]\nyawn = 1\n", "view.yawn"},
        BadScene{"UnknownKeyInFormat", "[format]\nguard = 1\n", "format.guard"},
        BadScene{"SectionNotATable", "view = 3\n", "view"},
        BadScene{"DescriptionNotAString", "description = 3\n", "description"},
        BadScene{"VolumeSourceUnknown", "[volume]\nsource = \"png\"\n", "volume.source"},
        BadScene{"VolumeTypeUnknown", "[volume]\ntype = \"float32\"\n", "volume.type"},
        BadScene{"VolumeSizeTwoEntries", "[volume]\nsize = [8, 8]\n", "volume.size"},
        BadScene{"VolumeSizeZero", "[volume]\nsize = [0, 8, 8]\n", "volume.size"},
        BadScene{"VolumeSizeTooLarge", "[volume]\nsize = [8, 8, 5000]\n", "volume.size"},
        BadScene{"VolumeSizeNotIntegers", "[volume]\nsize = [8.5, 8, 8]\n", "volume.size"},
        BadScene{"VolumePeriodZero", "[volume]\nperiod = 0\n", "volume.period"},
        BadScene{"VolumeNameUnknown", "[volume]\nname = \"torus\"\n", "volume.name"},
        BadScene{"RawWithoutPath", "[volume]\nsource = \"raw\"\ndims = [2, 2, 2]\n", "volume.path"},
        BadScene{"RawWithoutDims", "[volume]\nsource = \"raw\"\npath = \"v.raw\"\n", "volume.dims"},
        BadScene{"RawDimsNotIntegers", "[volume]\nsource = \"raw\"\npath = \"v.raw\"\ndims = [2.5, 2, 2]\n",
                 "volume.dims"},
        BadScene{"DenWithoutPath", "[volume]\nsource = \"den\"\n", "volume.path"},
        BadScene{"OpacityEmpty", "[transfer]\nopacity = []\n", "transfer.opacity"},
        BadScene{"OpacityNotPairs", "[transfer]\nopacity = [[0, 0.0, 1.0]]\n", "transfer.opacity"},
        BadScene{"OpacityAlphaAboveOne", "[transfer]\nopacity = [[0, 1.5]]\n", "transfer.opacity"},
        BadScene{"OpacityScalarsDescend", "[transfer]\nopacity = [[10, 0.0], [5, 1.0]]\n", "transfer.opacity"},
        BadScene{"OpacityNaN", "[transfer]\nopacity = [[0, nan]]\n", "transfer.opacity"},
        BadScene{"ColorNotRgb", "[transfer]\ncolor = [[0, [1.0, 1.0]]]\n", "transfer.color"},
        BadScene{"ColorComponentAboveOne", "[transfer]\ncolor = [[0, [1.0, 2.0, 1.0]]]\n", "transfer.color"},
        BadScene{"ColorScalarInfinite", "[transfer]\ncolor = [[inf, [1.0, 1.0, 1.0]]]\n", "transfer.color"},
        BadScene{"ColorScalarsRepeat", "[transfer]\ncolor = [[9, [1.0, 1.0, 1.0]], [9, [0.0, 0.0, 0.0]]]\n",
                 "transfer.color"},
        BadScene{"ProjectionUnknown", "[view]\nprojection = \"orthographic\"\n", "view.projection"},
        BadScene{"YawNaN", "[view]\nyaw = nan\n", "view.yaw"},
        BadScene{"YawInfinite", "[view]\nyaw = inf\n", "view.yaw"},
        BadScene{"PitchMinusInfinite", "[view]\npitch = -inf\n", "view.pitch"},
        BadScene{"DistanceNaN", "[view]\ndistance = nan\n", "view.distance"},
        BadScene{"YawNotANumber", "[view]\nyaw = \"thirty\"\n", "view.yaw"},
        BadScene{"PerspectiveDistanceZero", "[view]\nprojection = \"perspective\"\ndistance = 0\n", "view.distance"},
        BadScene{"PerspectiveDistanceNegative", "[view]\nprojection = \"perspective\"\ndistance = -2\n",
                 "view.distance"},
        BadScene{"ImageOneEntry", "[view]\nimage = [256]\n", "view.image"},
        BadScene{"ImageZeroWidth", "[view]\nimage = [0, 256]\n", "view.image"},
        BadScene{"ImageTooLarge", "[view]\nimage = [20000, 16]\n", "view.image"},
        BadScene{"KernelNameUnknown", "[kernel]\nname = \"gaussian\"\n", "kernel.name"},
        BadScene{"KernelNameNotAString", "[kernel]\nname = 2\n", "kernel.name"},
        BadScene{"KernelWidthZero", "[kernel]\nwidth = 0\n", "kernel.width"},
        BadScene{"KernelWidthTooLarge", "[kernel]\nwidth = 17\n", "kernel.width"},
        BadScene{"KernelWidthNotAnInteger", "[kernel]\nwidth = 2.5\n", "kernel.width"},
        BadScene{"PipelinesZero", "[hardware]\npipelines = 0\n", "hardware.pipelines"},
        BadScene{"PipelinesTooMany", "[hardware]\npipelines = 257\n", "hardware.pipelines"},
        BadScene{"PipelinesInfinite", "[hardware]\npipelines = inf\n", "hardware.pipelines"},
        BadScene{"MemoryCycleZero", "[hardware]\nmemory_cycle_ns = 0\n", "hardware.memory_cycle_ns"},
        BadScene{"MemoryCycleNaN", "[hardware]\nmemory_cycle_ns = nan\n", "hardware.memory_cycle_ns"},
        BadScene{"VNegative", "[hardware]\nV = -4\n", "hardware.V"},
        BadScene{"VHugeInteger", "[hardware]\nV = 10000000000\n", "hardware.V"},
        BadScene{"WeightFracBitsTooFew", "[format]\nweight_frac_bits = 1\n", "format.weight_frac_bits"},
        BadScene{"PhaseBitsZero", "[format]\nphase_bits = 0\n", "format.phase_bits"},
        BadScene{"GuardBitsAboveWeightFracBits", "[format]\nguard_bits = 11\nweight_frac_bits = 10\n",
                 "format.guard_bits"},
        BadScene{"DdaFracBitsBelowPhaseBits", "[format]\ndda_frac_bits = 4\n", "format.dda_frac_bits"},
        BadScene{"DdaFracBitsAbove30", "[format]\ndda_frac_bits = 31\n", "format.dda_frac_bits"},
        BadScene{"LutBitsTooMany", "[format]\nlut_bits = 17\n", "format.lut_bits"},
        BadScene{"LutIndexBitsAboveVoxelBits", "[format]\nlut_index_bits = 9\n", "format.lut_index_bits"},
        BadScene{"ColorBitsTooFew", "[format]\ncolor_bits = 3\n", "format.color_bits"},
        BadScene{"AlphaBitsTooMany", "[format]\nalpha_bits = 25\n", "format.alpha_bits"},
        BadScene{"ColorBitsAboveAlphaPlusLutBits", "[format]\ncolor_bits = 24\nalpha_bits = 4\nlut_bits = 12\n",
                 "format.color_bits"},
        BadScene{"RoundingUnknown", "[format]\nrounding = \"stochastic\"\n", "format.rounding"},
        BadScene{"SaturationUnknown", "[format]\nsaturation = \"clip\"\n", "format.saturation"},
        BadScene{"ClassificationUnknown", "[render]\nclassification = \"mid\"\n", "render.classification"},
        BadScene{"OpacityBitsTooMany", "[render]\nopacity_bits = 17\n", "render.opacity_bits"},
        BadScene{"SupersampleZero", "[render]\nraycast_supersample = 0\n", "render.raycast_supersample"},
        BadScene{"OpacityCorrectionNotABool", "[render]\nopacity_correction = \"yes\"\n",
                 "render.opacity_correction"}),
    [](const ::testing::TestParamInfo<BadScene>& i) { return std::string(i.param.name); });

TEST(SceneInputErrors, MalformedTomlGivesTheLine) {
  try {
    parse_scene_toml("[view]\nyaw = 3\n[volume\n", "syntax.toml", ".");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "toml");
    EXPECT_NE(std::string(e.what()).find("syntax.toml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

TEST(SceneInputErrors, UnknownBuiltinSceneNamesTheScene) {
  EXPECT_TRUE(throws_input_error([] { load_scene("builtin:no-such-scene"); }, "scene", "builtin:no-such-scene"));
}

TEST(SceneInputErrors, MissingSceneFileNamesTheFile) {
  EXPECT_TRUE(throws_input_error([] { load_scene("/nonexistent/dir/scene.toml"); }, "scene", "/nonexistent/dir/scene.toml"));
}

TEST(SceneInputErrors, ErrorMessageIsFileColonFieldColonWhat) {
  try {
    parse_scene_toml("[kernel]\nname = \"foo\"\n", "scene.toml", ".");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scene.toml");
    EXPECT_EQ(std::string(e.what()).rfind("scene.toml: kernel.name: ", 0), 0u) << e.what();
  }
}
