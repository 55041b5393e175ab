// Volumes: raw 8/16-bit and VolPack .den loaders, the built-in phantoms, mip-maps.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "golden/error.h"
#include "golden/volume.h"

using namespace ppconv;

namespace {

std::string temp_file(const std::string& name, const std::vector<uint8_t>& bytes) {
  const auto p = std::filesystem::temp_directory_path() / ("ppconv_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return p.string();
}

const char* kBrain = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";

}  // namespace

TEST(RawVolume, Reads8BitXFastest) {
  std::vector<uint8_t> b(2 * 3 * 4);
  for (size_t i = 0; i < b.size(); ++i) b[i] = uint8_t(i * 7);
  const auto path = temp_file("a.raw", b);
  const Volume v = load_raw(path, {2, 3, 4}, 8, "scene.toml");
  EXPECT_EQ(v.at(1, 0, 0), 7);
  EXPECT_EQ(v.at(0, 1, 0), 14);
  EXPECT_EQ(v.at(1, 2, 3), uint8_t(23 * 7));
  std::filesystem::remove(path);
}

TEST(RawVolume, Reads16BitLittleEndian) {
  std::vector<uint8_t> b = {0x34, 0x12, 0xff, 0xff};
  const auto path = temp_file("b.raw", b);
  const Volume v = load_raw(path, {2, 1, 1}, 16, "scene.toml");
  EXPECT_EQ(v.at(0, 0, 0), 0x1234);
  EXPECT_EQ(v.at(1, 0, 0), 0xffff);
  EXPECT_EQ(v.max_value(), 65535);
  std::filesystem::remove(path);
}

TEST(RawVolume, SizeThatDoesNotMatchTheDimsIsAnErrorNamingTheField) {
  const auto path = temp_file("c.raw", std::vector<uint8_t>(23));
  try {
    load_raw(path, {2, 3, 4}, 8, "scene.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "volume.dims");
    EXPECT_NE(std::string(e.what()).find("scene.toml"), std::string::npos);
  }
  std::filesystem::remove(path);
}

TEST(DenVolume, ReadsVolpacksBrainsmall) {
  const Volume v = load_den(kBrain, "s");
  EXPECT_EQ(v.dims, (std::array<int, 3>{128, 128, 84}));
  // The data follow the 62-byte header, x fastest.
  std::ifstream in(kBrain, std::ios::binary);
  in.seekg(62 + (10 * 128 + 64) * 128 + 70);
  EXPECT_EQ(v.at(70, 64, 10), uint8_t(in.get()));
  long sum = 0;
  for (auto x : v.data) sum += x;
  EXPECT_GT(sum, 1000000);  // an MRI head, not zeros
}

TEST(DenVolume, TruncatedOrForeignFilesAreErrors) {
  std::ifstream in(kBrain, std::ios::binary);
  std::vector<uint8_t> head(1000);
  in.read(reinterpret_cast<char*>(head.data()), 1000);
  const auto cut = temp_file("cut.den", head);
  EXPECT_THROW(load_den(cut, "s"), InputError);
  head[0] = 7;
  const auto bad = temp_file("bad.den", head);
  EXPECT_THROW(load_den(bad, "s"), InputError);
  std::filesystem::remove(cut);
  std::filesystem::remove(bad);
}

TEST(Phantoms, OpaqueCubeHasAnEmptyBorder) {
  const Volume v = make_phantom("cube", {8, 8, 8}, 0);
  EXPECT_EQ(v.at(0, 4, 4), 0);
  EXPECT_EQ(v.at(7, 4, 4), 0);
  EXPECT_EQ(v.at(1, 1, 1), 255);
  EXPECT_EQ(v.at(6, 6, 6), 255);
}

TEST(Phantoms, CheckerboardHasItsPeriod) {
  const Volume v = make_phantom("checker", {16, 16, 16}, 4);
  EXPECT_EQ(v.at(0, 0, 0), 255);
  EXPECT_EQ(v.at(1, 0, 0), 255);
  EXPECT_EQ(v.at(2, 0, 0), 0);
  EXPECT_EQ(v.at(4, 0, 0), 255);
  EXPECT_EQ(v.at(2, 2, 0), 255);
  EXPECT_EQ(v.at(2, 2, 2), 0);
  const Volume p2 = make_phantom("checker", {4, 4, 4}, 2);  // Fig. 11(b): alternating voxels
  EXPECT_NE(p2.at(0, 0, 0), p2.at(1, 0, 0));
}

TEST(Phantoms, SphereRampsRadiallyFromTheCentre) {
  const Volume v = make_phantom("sphere", {33, 33, 33}, 0);
  EXPECT_EQ(v.at(16, 16, 16), 255);
  EXPECT_GT(v.at(16, 16, 16), v.at(20, 16, 16));
  EXPECT_EQ(v.at(20, 16, 16), v.at(16, 12, 16));
  EXPECT_EQ(v.at(0, 0, 0), 0);
}

TEST(Phantoms, EngineHasWallsAndBoresOfDifferentDensities) {
  const Volume v = make_phantom("engine", {64, 64, 64}, 0);
  std::set<int> values(v.data.begin(), v.data.end());
  EXPECT_GE(values.size(), 5u);
  EXPECT_TRUE(values.count(0) && values.count(200) && values.count(110) && values.count(60));
}

TEST(Phantoms, MipMapsHalveAndAverage) {
  Volume v(4, 4, 4, 8);
  v.at(0, 0, 0) = 80;
  const auto m = build_mipmaps(v, 3);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[1].dims, (std::array<int, 3>{2, 2, 2}));
  EXPECT_EQ(m[1].at(0, 0, 0), 10);
  EXPECT_EQ(m[2].dims, (std::array<int, 3>{1, 1, 1}));
}
