// Scenes (README "Scene keys") and the elaborated configuration (PRACTICES 1): the documented
// defaults, --set overrides of every value type, every bad input as an InputError naming the
// file and the field (README "Bad input"), the built-in scenes, and V / N_p / M / Table 3 / DDA
// bits as Config elaborates them.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "golden/error.h"
#include "golden/format.h"
#include "golden/kernel.h"
#include "frontend/render.h"
#include "levels/config.h"
#include "frontend/scene.h"

using namespace ppconv;
namespace fs = std::filesystem;

namespace {

Scene parse(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  return parse_scene_toml(toml, "test.toml", ".", overrides);
}

// Runs `body`, expecting an InputError; returns it (or fails the test with what happened).
template <class F>
::testing::AssertionResult throws_input_error(F body, const std::string& field, const std::string& file) {
  try {
    body();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (e.field() != field)
      return ::testing::AssertionFailure() << "field is '" << e.field() << "', expected '" << field << "' (" << what
                                           << ")";
    if (what.find(file) == std::string::npos)
      return ::testing::AssertionFailure() << "message does not name the file '" << file << "': " << what;
    if (what.find(field) == std::string::npos)
      return ::testing::AssertionFailure() << "message does not name the field '" << field << "': " << what;
    if (what.find('\n') != std::string::npos)
      return ::testing::AssertionFailure() << "message is more than one line: " << what;
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "no error was thrown (expected one naming " << field << ")";
}

// A scratch folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("ppconv_test_scene_") + std::to_string(::getpid()) + "_" +
                       (info ? std::string(info->test_suite_name()) + "_" + info->name() : "x");
    for (char& c : name)
      if (c == '/') c = '_';
    path_ = fs::temp_directory_path() / name;
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path operator/(const std::string& n) const { return path_ / n; }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write_bytes(const fs::path& p, const std::vector<uint8_t>& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void write_text(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

// A VolPack .den file: 62-byte header (int16 version and 27 int16 min/max/len fields, int16
// map_warps, int32 map_length), then the uint8 voxels, x fastest.
std::vector<uint8_t> den_bytes(int X, int Y, int Z, bool big_endian = false, long data_bytes = -1) {
  std::vector<uint8_t> h(62, 0);
  auto put16 = [&](int off, int v) {
    if (big_endian) {
      h[off] = uint8_t(v >> 8);
      h[off + 1] = uint8_t(v);
    } else {
      h[off] = uint8_t(v);
      h[off + 1] = uint8_t(v >> 8);
    }
  };
  put16(0, 1);
  const int lens[3] = {X, Y, Z};
  for (int i = 0; i < 3; ++i) put16(2 + 2 * (24 + i), lens[i]);  // map_len
  const uint32_t n = uint32_t(X) * Y * Z;
  for (int b = 0; b < 4; ++b) h[58 + b] = uint8_t(big_endian ? n >> (8 * (3 - b)) : n >> (8 * b));
  const long count = data_bytes < 0 ? long(n) : data_bytes;
  for (long i = 0; i < count; ++i) h.push_back(uint8_t(i * 7 + 1));
  return h;
}

Config elab(std::array<int, 3> dims, int pipelines, int V = 0, KernelKind kind = KernelKind::lagrange2, int M = 2,
            Formats fmt = {}) {
  Kernel k;
  k.kind = kind;
  k.M = M;
  return elaborate(dims, 8, k, fmt, pipelines, 8.0, "cfg.toml", V);
}

}  // namespace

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

// -------------------------------------------------------------------------- volume files

TEST(SceneVolumeFiles, RawPathIsRelativeToTheSceneFile) {
  TempDir d;
  fs::create_directories(d / "data");
  write_bytes(d / "data" / "v.raw", {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24});
  write_text(d / "scene.toml", "[volume]\nsource = \"raw\"\npath = \"data/v.raw\"\ndims = [4, 3, 2]\n");
  const Scene s = load_scene((d / "scene.toml").string());
  EXPECT_EQ(fs::path(s.dir), d.path());
  const Volume v = load_scene_volume(s);
  EXPECT_EQ(v.dims, (std::array<int, 3>{4, 3, 2}));
  EXPECT_EQ(v.bits, 8);
  EXPECT_EQ(v.at(0, 0, 0), 1);
  EXPECT_EQ(v.at(1, 0, 0), 2);   // x fastest
  EXPECT_EQ(v.at(0, 1, 0), 5);
  EXPECT_EQ(v.at(0, 0, 1), 13);
  EXPECT_EQ(v.at(3, 2, 1), 24);
}

TEST(SceneVolumeFiles, Uint16RawIsLittleEndian) {
  TempDir d;
  write_bytes(d / "v.raw", {0x34, 0x12, 0xff, 0xff});
  write_text(d / "s.toml", "[volume]\nsource = \"raw\"\npath = \"v.raw\"\ndims = [2, 1, 1]\ntype = \"uint16\"\n");
  const Volume v = load_scene_volume(load_scene((d / "s.toml").string()));
  EXPECT_EQ(v.bits, 16);
  EXPECT_EQ(v.at(0, 0, 0), 0x1234);
  EXPECT_EQ(v.at(1, 0, 0), 0xffff);
}

TEST(SceneVolumeFiles, RawSizeNotMatchingDimsNamesVolumeDims) {
  TempDir d;
  write_bytes(d / "v.raw", std::vector<uint8_t>(23, 1));
  const std::string scene = (d / "s.toml").string();
  write_text(scene, "[volume]\nsource = \"raw\"\npath = \"v.raw\"\ndims = [4, 3, 2]\n");
  EXPECT_TRUE(throws_input_error([&] { load_scene_volume(load_scene(scene)); }, "volume.dims", scene));
  // 24 bytes are right for uint8 but half of what uint16 needs.
  write_bytes(d / "v.raw", std::vector<uint8_t>(24, 1));
  EXPECT_NO_THROW(load_scene_volume(load_scene(scene)));
  EXPECT_TRUE(throws_input_error([&] { load_scene_volume(load_scene(scene, {"volume.type=uint16"})); }, "volume.dims",
                                 scene));
}

TEST(SceneVolumeFiles, MissingRawFileNamesVolumePath) {
  TempDir d;
  const std::string scene = (d / "s.toml").string();
  write_text(scene, "[volume]\nsource = \"raw\"\npath = \"absent.raw\"\ndims = [4, 3, 2]\n");
  EXPECT_TRUE(throws_input_error([&] { load_scene_volume(load_scene(scene)); }, "volume.path", scene));
}

TEST(SceneVolumeFiles, DenLoadsInBothByteOrders) {
  TempDir d;
  const std::string scene = (d / "s.toml").string();
  write_text(scene, "[volume]\nsource = \"den\"\npath = \"v.den\"\n");
  for (bool big : {false, true}) {
    write_bytes(d / "v.den", den_bytes(3, 2, 2, big));
    const Volume v = load_scene_volume(load_scene(scene));
    EXPECT_EQ(v.dims, (std::array<int, 3>{3, 2, 2})) << (big ? "big-endian" : "little-endian");
    EXPECT_EQ(v.at(0, 0, 0), 1);
    EXPECT_EQ(v.at(1, 0, 0), 8);
    EXPECT_EQ(v.at(2, 1, 1), uint8_t(11 * 7 + 1));
  }
}

TEST(SceneVolumeFiles, TruncatedDenNamesVolumePath) {
  TempDir d;
  const std::string scene = (d / "s.toml").string();
  write_text(scene, "[volume]\nsource = \"den\"\npath = \"v.den\"\n");
  write_bytes(d / "v.den", den_bytes(3, 2, 2, false, 11));  // one data byte short
  EXPECT_TRUE(throws_input_error([&] { load_scene_volume(load_scene(scene)); }, "volume.path", scene));
  const auto whole = den_bytes(3, 2, 2);
  write_bytes(d / "v.den", std::vector<uint8_t>(whole.begin(), whole.begin() + 40));  // not even a header
  EXPECT_TRUE(throws_input_error([&] { load_scene_volume(load_scene(scene)); }, "volume.path", scene));
}

TEST(SceneVolumeFiles, DenWithABadHeaderNamesVolumePath) {
  TempDir d;
  const std::string scene = (d / "s.toml").string();
  write_text(scene, "[volume]\nsource = \"den\"\npath = \"v.den\"\n");
  auto bytes = den_bytes(3, 2, 2);
  bytes[0] = 7;  // bad version
  write_bytes(d / "v.den", bytes);
  EXPECT_TRUE(throws_input_error([&] { load_scene_volume(load_scene(scene)); }, "volume.path", scene));
  bytes = den_bytes(3, 2, 2);
  bytes[58] = 13;  // map_length disagrees with the dimensions
  write_bytes(d / "v.den", bytes);
  EXPECT_TRUE(throws_input_error([&] { load_scene_volume(load_scene(scene)); }, "volume.path", scene));
  bytes = den_bytes(3, 2, 2);
  bytes[50] = 0;  // a zero dimension
  bytes[51] = 0;
  write_bytes(d / "v.den", bytes);
  EXPECT_TRUE(throws_input_error([&] { load_scene_volume(load_scene(scene)); }, "volume.path", scene));
}

TEST(SceneVolumeFiles, BuiltinVolumeHasTheSceneSize) {
  const Volume v = load_scene_volume(parse("[volume]\nname = \"cube\"\nsize = [6, 5, 4]\n"));
  EXPECT_EQ(v.dims, (std::array<int, 3>{6, 5, 4}));
  EXPECT_EQ(v.at(0, 0, 0), 0);    // the empty border
  EXPECT_EQ(v.at(2, 2, 2), 255);  // the opaque inside
}

// ---------------------------------------------------------- bad input found by prepare()

TEST(ScenePrepare, EyeInsideTheVolumeNamesViewDistance) {
  const Scene s = parse("[volume]\nsize = [16, 16, 16]\n[view]\nprojection = \"perspective\"\ndistance = 0.2\n",
                        {});
  EXPECT_TRUE(throws_input_error([&] { prepare(s); }, "view.distance", "test.toml"));
}

TEST(ScenePrepare, EyeTooCloseToTheVolumeNamesViewDistance) {
  const Scene s =
      parse("[volume]\nsize = [16, 16, 16]\n[view]\nprojection = \"perspective\"\ndistance = 0.9\nyaw = 30\n");
  EXPECT_TRUE(throws_input_error([&] { prepare(s); }, "view.distance", "test.toml"));
  // Far enough, the same view is fine.
  EXPECT_NO_THROW(prepare(parse("[volume]\nsize = [16, 16, 16]\n[view]\nprojection = \"perspective\"\n"
                                "distance = 3\nyaw = 30\nimage = [16, 16]\n")));
}

TEST(ScenePrepare, PipelinesNotDividingVNamesHardwarePipelines) {
  const Scene s = parse("[volume]\nsize = [8, 8, 8]\n[hardware]\nV = 10\npipelines = 4\n");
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

// ----------------------------------------------------------------------------- builtins

namespace {

const BuiltinScene* find_builtin(const std::string& name) {
  for (const auto& b : builtin_scenes())
    if (name == b.name) return &b;
  return nullptr;
}

}  // namespace

TEST(SceneBuiltins, IncludeTheDemoTheFig11SetAndBrainsmall) {
  for (const char* n : {"demo", "fig11a", "fig11b", "fig11c", "fig11d", "fig11e", "fig11f", "brainsmall"})
    EXPECT_NE(find_builtin(n), nullptr) << n;
}

TEST(SceneBuiltins, HaveUniqueNamesAndOneLineDescriptions) {
  std::set<std::string> names;
  for (const auto& b : builtin_scenes()) {
    EXPECT_TRUE(names.insert(b.name).second) << "duplicate " << b.name;
    const std::string desc = builtin_description(b);
    EXPECT_FALSE(desc.empty()) << b.name;
    EXPECT_EQ(desc.find('\n'), std::string::npos) << b.name;
    EXPECT_EQ(std::string(b.name).find(' '), std::string::npos) << b.name;
  }
}

TEST(SceneBuiltins, EveryOneParses) {
  for (const auto& b : builtin_scenes()) {
    SCOPED_TRACE(b.name);
    Scene s;
    ASSERT_NO_THROW(s = load_scene(std::string("builtin:") + b.name));
    EXPECT_EQ(s.file, std::string("builtin:") + b.name);
    EXPECT_FALSE(s.description.empty());  // every scene file says what it is
  }
}

TEST(SceneBuiltins, SmallOnesPrepare) {
  int prepared = 0;
  for (const auto& b : builtin_scenes()) {
    SCOPED_TRACE(b.name);
    const Scene s = load_scene(std::string("builtin:") + b.name);
    if (s.volume.source == "builtin") {
      const auto& z = s.volume.size;
      if (uint64_t(z[0]) * z[1] * z[2] > uint64_t(128) * 128 * 128) continue;  // the 256^3 ones: parsed only
    } else if (!fs::exists(s.volume.path)) {
      continue;  // brainsmall without libvolpack1-dev: see SceneBuiltins.BrainsmallLoadsTheVolPackMri
    }
    Prepared p;
    ASSERT_NO_THROW(p = prepare(s));
    const int side = std::max({p.volume.dims[0], p.volume.dims[1], p.volume.dims[2]});
    EXPECT_GE(p.cfg.V, side);
    EXPECT_LT(p.cfg.V, side + p.cfg.Np);
    EXPECT_EQ(p.cfg.V % p.cfg.Np, 0);
    EXPECT_GE(p.cfg.M, 1);
    ++prepared;
  }
  EXPECT_GE(prepared, 8);
}

TEST(SceneBuiltins, BrainsmallLoadsTheVolPackMri) {
  const Scene s = load_scene("builtin:brainsmall");
  EXPECT_EQ(s.volume.source, "den");
  if (!fs::exists(s.volume.path)) GTEST_SKIP() << s.volume.path << " is not installed (libvolpack1-dev)";
  const Volume v = load_scene_volume(s);
  EXPECT_EQ(v.dims, (std::array<int, 3>{128, 128, 84}));
}

TEST(SceneBuiltins, Fig11MatchesThePaper) {
  // the paper's results: (a) opaque 64^3 cube, perspective, lagrange2; (b)/(c) opaque 128^3
  // checkerboard, perspective, nearest vs 3x3x3 box; (d)/(e) 256^3 engine, perspective and
  // parallel, lagrange3; (f) the ray caster on the view of (d).
  const Scene a = load_scene("builtin:fig11a");
  EXPECT_EQ(a.volume.name, "cube");
  EXPECT_EQ(a.volume.size, (std::array<int, 3>{64, 64, 64}));
  EXPECT_TRUE(a.view.perspective);
  EXPECT_EQ(a.kernel.kind, KernelKind::lagrange2);
  for (const char* n : {"fig11b", "fig11c"}) {
    const Scene s = load_scene(std::string("builtin:") + n);
    EXPECT_EQ(s.volume.name, "checker") << n;
    EXPECT_EQ(s.volume.size, (std::array<int, 3>{128, 128, 128})) << n;
    EXPECT_TRUE(s.view.perspective) << n;
  }
  EXPECT_EQ(load_scene("builtin:fig11b").kernel.kind, KernelKind::nearest);
  const Scene c = load_scene("builtin:fig11c");
  EXPECT_EQ(c.kernel.kind, KernelKind::box);
  EXPECT_EQ(c.kernel.width, 3);
  const Scene d = load_scene("builtin:fig11d"), e = load_scene("builtin:fig11e"), f = load_scene("builtin:fig11f");
  for (const Scene* s : {&d, &e, &f}) {
    EXPECT_EQ(s->volume.name, "engine") << s->file;
    EXPECT_EQ(s->volume.size, (std::array<int, 3>{256, 256, 256})) << s->file;
  }
  EXPECT_TRUE(d.view.perspective);
  EXPECT_FALSE(e.view.perspective);
  EXPECT_EQ(d.kernel.kind, KernelKind::lagrange3);
  EXPECT_EQ(e.kernel.kind, KernelKind::lagrange3);
  EXPECT_EQ(f.render.level, "raycast");
  EXPECT_TRUE(f.render.raycast_mipmap);
  EXPECT_EQ(f.view.perspective, d.view.perspective);
  EXPECT_DOUBLE_EQ(f.view.yaw, d.view.yaw);
  EXPECT_DOUBLE_EQ(f.view.pitch, d.view.pitch);
  EXPECT_DOUBLE_EQ(f.view.distance, d.view.distance);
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
