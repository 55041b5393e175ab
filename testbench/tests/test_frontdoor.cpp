// The front door (issue 12): a report's resolved scene reproduces the scene, the run metadata, and
// the hostile inputs the probe found (each a regression test).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "frontend/render.h"
#include "frontend/report_meta.h"
#include "frontend/version.h"
#include "golden/error.h"
#include "golden/shearwarp.h"
#include "tests/scene_test_util.h"

using namespace ppconv;
namespace fs = std::filesystem;

namespace {

// Every built-in scene, with and without overrides, survives scene -> JSON -> scene unchanged.
TEST(ResolvedScene, EveryBuiltinSceneRoundTripsThroughJson) {
  for (const auto& b : builtin_scenes()) {
    SCOPED_TRACE(b.name);
    const Scene s = load_scene(std::string("builtin:") + b.name);
    const nlohmann::json j = scene_to_json(s);
    const Scene back = parse_scene_json(j, "r.json", ".");
    EXPECT_EQ(scene_to_json(back), j);
  }
}

TEST(ResolvedScene, CarriesEveryKeyAfterSet) {
  const Scene s = load_scene("builtin:brainsmall", {"view.yaw=-60", "kernel.name=lagrange3", "format.guard_bits=5"});
  const nlohmann::json j = scene_to_json(s);
  EXPECT_EQ(j["view"]["yaw"].get<double>(), -60.0);
  EXPECT_EQ(j["kernel"]["name"], "lagrange3");
  EXPECT_EQ(j["format"]["guard_bits"], 5);
  // the keys the scene did not set are there with their defaults
  EXPECT_EQ(j["hardware"]["pipelines"], 4);
  EXPECT_EQ(j["render"]["classification"], "post");
  EXPECT_TRUE(j["view"]["distance"].is_number_float());
  // a volume file's path is absolute, so a report reruns from any folder
  EXPECT_TRUE(fs::path(j["volume"]["path"].get<std::string>()).is_absolute());
  // every section and key of a scene file is present
  for (const char* sec : {"volume", "transfer", "view", "kernel", "hardware", "format", "render"})
    EXPECT_TRUE(j.contains(sec)) << sec;
  EXPECT_EQ(j["format"].size(), 11u);
  EXPECT_EQ(j["render"].size(), 6u);
}

TEST(ResolvedScene, DoublesRoundTripBitExact) {
  const Scene s = parse_scene_toml("[view]\nyaw = 0.1\npitch = 33.333333333333336\n", "t.toml", ".");
  const Scene back = parse_scene_json(nlohmann::json::parse(scene_to_json(s).dump()), "r.json", ".");
  EXPECT_EQ(back.view.yaw, s.view.yaw);
  EXPECT_EQ(back.view.pitch, s.view.pitch);
  // and through the TOML text too
  const Scene back2 = parse_scene_toml(scene_to_toml(s), "t2.toml", ".");
  EXPECT_EQ(back2.view.yaw, s.view.yaw);
  EXPECT_EQ(back2.view.pitch, s.view.pitch);
  EXPECT_EQ(scene_to_json(back2), scene_to_json(s));
}

TEST(ResolvedScene, TomlTextOfEveryBuiltinSceneParsesBackToTheSameScene) {
  for (const auto& b : builtin_scenes()) {
    SCOPED_TRACE(b.name);
    const Scene s = load_scene(std::string("builtin:") + b.name);
    EXPECT_EQ(scene_to_json(parse_scene_toml(scene_to_toml(s), "x.toml", ".")), scene_to_json(s));
  }
}

TEST(ResolvedScene, BadJsonNamesTheReportAndTheField) {
  nlohmann::json j = scene_to_json(load_scene("builtin:fig11a"));
  j["view"]["yawn"] = 3;
  try {
    parse_scene_json(j, "r.json", ".");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "r.json");
    EXPECT_EQ(e.field(), "view.yawn");
  }
  j = scene_to_json(load_scene("builtin:fig11a"));
  j["view"]["yaw"] = nullptr;
  EXPECT_THROW(parse_scene_json(j, "r.json", "."), InputError);
}

TEST(RunMetadata, HasTheVersionCommitDateHostCoresAndThreads) {
  const nlohmann::json m = run_metadata({"ppconv", "render", "a b.toml", "--set", "view.yaw=-60"}, 3, "");
  EXPECT_EQ(m["version"], version());
  EXPECT_EQ(m["commit"], git_commit());
  EXPECT_FALSE(std::string(git_commit()).empty());
  EXPECT_EQ(m["threads"], 3);
  EXPECT_GE(m["cores"].get<int>(), 1);
  EXPECT_FALSE(m["host"].get<std::string>().empty());
  EXPECT_EQ(m["date"].get<std::string>().size(), 20u);  // 2026-12-19T19:00:00Z
  EXPECT_EQ(m["command_line"], "ppconv render 'a b.toml' --set view.yaw=-60");
  EXPECT_EQ(m["argv"].size(), 5u);
  EXPECT_TRUE(m["fault"].is_null());
  EXPECT_EQ(run_metadata({"ppconv"}, 0, "")["threads"], m["cores"]);
}

TEST(Report, NotAReportIsOneInputErrorNamingTheFile) {
  const fs::path d = fs::temp_directory_path() / ("ppconv-frontdoor-" + std::to_string(getpid()));
  fs::create_directories(d);
  const std::string bad = (d / "bad.json").string(), old = (d / "old.json").string();
  std::ofstream(bad) << "{not json";
  std::ofstream(old) << R"({"level": "golden-float", "scene": "builtin:demo"})";
  for (const auto& [path, field] : {std::pair{bad, "report"}, {old, "schema_version"}, {d.string(), "report"}}) {
    try {
      load_report(path);
      ADD_FAILURE() << path << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.field(), field);
    }
  }
  fs::remove_all(d);
}

// ---------------------------------------------------------------- hostile inputs (regressions)

// --level raycast --threads 100000 aborted: the ray caster did not cap its threads.
TEST(HostileInput, RaycastCapsItsThreadsAndGivesTheSameImage) {
  const Scene s = parse_scene_toml("[volume]\nsize = [16, 16, 16]\n[view]\nimage = [24, 20]\n", "t.toml", ".");
  const Prepared p = prepare(s);
  uint64_t n1 = 0, n2 = 0;
  const Image a = raycast(p.volume, p.fz, p.transfer, p.render, 24, 20, &n1, 1);
  const Image b = raycast(p.volume, p.fz, p.transfer, p.render, 24, 20, &n2, 100000);
  EXPECT_EQ(n1, n2);
  ASSERT_EQ(a.px.size(), b.px.size());
  EXPECT_EQ(0, std::memcmp(a.px.data(), b.px.data(), a.px.size() * sizeof(a.px[0])));
}

TEST(HostileInput, GoldenFloatWithHugeThreadCountGivesTheSameImage) {
  const Scene s = parse_scene_toml("[volume]\nsize = [16, 16, 16]\n[view]\nimage = [24, 20]\n", "t.toml", ".");
  const Prepared p = prepare(s);
  const auto a = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, p.render, 1);
  const auto b = shearwarp_float(p.volume, p.fz, p.cfg.kernel, p.transfer, p.render, 100000);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(0, std::memcmp(a.baseplane.px.data(), b.baseplane.px.data(),
                           a.baseplane.px.size() * sizeof(a.baseplane.px[0])));
}

TEST(HostileInput, AFolderAsTheSceneIsRefused) {
  const fs::path d = fs::temp_directory_path() / ("ppconv-dirscene-" + std::to_string(getpid()));
  fs::create_directories(d);
  try {
    load_scene(d.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scene");
  }
  fs::remove_all(d);
}

TEST(HostileInput, AFifoAsTheVolumeIsRefusedWithoutBlocking) {
  const fs::path d = fs::temp_directory_path() / ("ppconv-fifo-" + std::to_string(getpid()));
  fs::create_directories(d);
  ASSERT_EQ(0, mkfifo((d / "v.raw").c_str(), 0600));
  ASSERT_EQ(0, mkfifo((d / "v.den").c_str(), 0600));
  const Scene raw = parse_scene_toml("[volume]\nsource = \"raw\"\npath = \"v.raw\"\ndims = [4, 4, 4]\n", "f.toml",
                                     d.string());
  const Scene den = parse_scene_toml("[volume]\nsource = \"den\"\npath = \"v.den\"\n", "f.toml", d.string());
  for (const Scene* s : {&raw, &den}) {
    try {
      load_scene_volume(*s);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "volume.path");
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
  fs::remove_all(d);
}

}  // namespace

namespace {

// Every numeric scene field has a range that makes sense for it (a value outside is one
// InputError naming the field, before any work).
struct OutOfRange {
  const char* name;
  const char* set;
  const char* field;
};
class SceneRange : public ::testing::TestWithParam<OutOfRange> {};
TEST_P(SceneRange, IsRefusedNamingTheField) {
  const OutOfRange& c = GetParam();
  try {
    const Scene s = parse_scene_toml("[volume]\nsize = [16, 16, 16]\n[view]\nimage = [32, 32]\n", "r.toml", ".", {c.set});
    prepare(s);
    ADD_FAILURE() << c.set << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "r.toml");
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}
INSTANTIATE_TEST_SUITE_P(
    HostileInput, SceneRange,
    ::testing::Values(OutOfRange{"YawHuge", "view.yaw=1e308", "view.yaw"},
                      OutOfRange{"YawMinusHuge", "view.yaw=-1e308", "view.yaw"},
                      OutOfRange{"Yaw361", "view.yaw=361", "view.yaw"},
                      OutOfRange{"PitchHuge", "view.pitch=1e300", "view.pitch"},
                      OutOfRange{"DistanceFar", "view.distance=1e17", "view.distance"},
                      OutOfRange{"MemoryCycleBelowAPicosecond", "hardware.memory_cycle_ns=0.0001", "hardware.memory_cycle_ns"},
                      OutOfRange{"MemoryCycleFractionOfAPicosecond", "hardware.memory_cycle_ns=8.0005", "hardware.memory_cycle_ns"},
                      OutOfRange{"MemoryCycleHuge", "hardware.memory_cycle_ns=1e300", "hardware.memory_cycle_ns"},
                      OutOfRange{"VTooLarge", "hardware.V=4096", "hardware.V"},
                      OutOfRange{"PeriodHuge", "volume.period=100000", "volume.period"},
                      OutOfRange{"OpacityScalarHuge", "transfer.opacity=[[0, 0.0], [1e300, 1.0]]", "transfer.opacity"},
                      OutOfRange{"OpacityScalarNegative", "transfer.opacity=[[-5, 0.0], [255, 1.0]]", "transfer.opacity"},
                      OutOfRange{"ColorScalarHuge", "transfer.color=[[0, [1, 1, 1]], [70000, [1, 0, 0]]]", "transfer.color"}),
    [](const ::testing::TestParamInfo<OutOfRange>& i) { return std::string(i.param.name); });

TEST(HostileInput, PerspectiveFarAwayButInRangeRenders) {
  const Scene s = parse_scene_toml(
      "[volume]\nsize = [16, 16, 16]\n[view]\nprojection = \"perspective\"\ndistance = 10000\nimage = [32, 32]\n", "r.toml",
      ".");
  const Prepared p = prepare(s);
  EXPECT_GT(p.fz.base_w, 0);
  EXPECT_GT(p.fz.base_h, 0);
}

TEST(HostileInput, AWholePicosecondMemoryCycleIsAccepted) {
  EXPECT_NO_THROW(parse_scene_toml("[hardware]\nmemory_cycle_ns = 0.001\n", "r.toml", "."));
  EXPECT_NO_THROW(parse_scene_toml("[hardware]\nmemory_cycle_ns = 7.125\n", "r.toml", "."));
}

}  // namespace

#include "frontend/data_dir.h"
#include "frontend/table_verdict.h"

namespace {

nlohmann::json expected_of(const std::string& table) {
  const std::string dir = find_data_dir("vectors");
  std::ifstream in(dir + "/" + table + "/expected.json");
  return nlohmann::json::parse(in);
}

// The verdict can fail: the paper's own cells match, one changed cell is a mismatch naming it.
TEST(TableVerdict, Table1MatchesThePapersCellsAndNamesAChangedOne) {
  nlohmann::json rows = expected_of("table1");
  EXPECT_EQ(table_verdict(1, rows, 8.0)["result"], "match");
  rows[5]["value"][0] = "v999";
  const nlohmann::json v = table_verdict(1, rows, 8.0);
  EXPECT_EQ(v["result"], "mismatch");
  EXPECT_EQ(v["mismatch_count"], 1);
  EXPECT_NE(v["mismatches"][0].get<std::string>().find("v999"), std::string::npos);
  rows.erase(rows.size() - 1);
  EXPECT_EQ(table_verdict(1, rows, 8.0)["result"], "mismatch");  // a missing cell
}

TEST(TableVerdict, Table4IsJudgedOnTheReadPeriodModelAtThePapersMemoryCycle) {
  nlohmann::json rows = expected_of("table4");
  EXPECT_EQ(table_verdict(4, rows, 8.0)["result"], "match");
  EXPECT_EQ(table_verdict(4, rows, 10.0)["result"], "not compared");
  rows[0]["Vmax"] = rows[0]["Vmax"].get<int>() + 1;
  EXPECT_EQ(table_verdict(4, rows, 8.0)["result"], "mismatch");
}

TEST(TableVerdict, Table3IsJudgedOnThePapersFormulas) {
  nlohmann::json row = {{"V", 16}, {"Np", 4}, {"j_delay", 4}, {"k_delay", 64}, {"left_folding_delay", 4},
                        {"folding_delay", 1}, {"tap_paths_consistent", true},
                        {"formula", {{"j_delay", 4}, {"k_delay", 64}, {"left_folding_delay", 4}, {"folding_delay", 1}}}};
  EXPECT_EQ(table_verdict(3, nlohmann::json::array({row}), 8.0)["result"], "match");
  row["k_delay"] = 65;
  EXPECT_EQ(table_verdict(3, nlohmann::json::array({row}), 8.0)["result"], "mismatch");
  // at the rtl level a row no built configuration serves is not measured: not judged either
  const nlohmann::json unserved = {{"V", 256}, {"Np", 16}, {"level", "rtl"}, {"not_measured", "no configuration"}};
  row["k_delay"] = 64;
  const nlohmann::json v = table_verdict(3, nlohmann::json::array({row, unserved}), 8.0);
  EXPECT_EQ(v["result"], "match");
  EXPECT_EQ(v["compared"], 4);
  EXPECT_EQ(table_verdict(3, nlohmann::json::array({unserved}), 8.0)["result"], "not compared");
}

TEST(DataDir, FindsTheVectorsAndHonoursPpconvDataDir) {
  EXPECT_FALSE(find_data_dir("vectors").empty());
  const fs::path d = fs::temp_directory_path() / ("ppconv-data-" + std::to_string(getpid()));
  fs::create_directories(d / "vectors");
  setenv("PPCONV_DATA_DIR", d.c_str(), 1);
  EXPECT_EQ(find_data_dir("vectors"), (d / "vectors").string());
  unsetenv("PPCONV_DATA_DIR");
  fs::remove_all(d);
}

}  // namespace
