// Volume files: raw and VolPack .den paths relative to the scene, byte orders, sizes that do
// not match, truncated and malformed files.
#include "tests/scene_test_util.h"

using namespace ppconv;
using namespace ppconv::scene_test;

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
