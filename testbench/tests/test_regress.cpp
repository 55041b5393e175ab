// ppconv regress's pieces on their own (label regress): the matrix's expansion (the product, the
// excludes, the includes, the expectations, the names), the shards dealt by estimated cost, the
// JUnit file's escaping. The command end to end is scripts/test-regress.sh and test-slurm.sh.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "golden/error.h"
#include "regress/collect.h"
#include "regress/matrix.h"
#include "regress/plan.h"

using namespace ppconv;
using namespace ppconv::regress;

namespace {

std::string write_matrix(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("ppconv-regress-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

const regress::Run& find(const Matrix& m, const std::string& id) {
  for (const auto& r : m.runs)
    if (r.id == id) return r;
  throw std::runtime_error("no run " + id);
}

}  // namespace

TEST(RegressMatrix, ProductExcludesIncludesAndExpectations) {
  const Matrix m = load_matrix(write_matrix("m.toml", R"(
name = "t"
[axes]
scene = ["builtin:fig11a"]
level = ["golden-fixed", "tlm", "cycle"]
"volume.size" = [16]
"hardware.pipelines" = [1, 2]
fault = ["none", "skew"]
[[exclude]]
level = "golden-fixed"
fault = "skew"
[[expect]]
when = { level = ["tlm", "cycle"], fault = "none" }
cycles = "estimate"
[[expect]]
psnr_min_db = 25
[[include]]
name = "extra"
scene = "builtin:fig11a"
level = "cycle"
"volume.size" = 16
expect = { psnr_min_db = 40 }
)"));
  // 1 x 3 x 1 x 2 x 2 = 12, less golden-fixed with skew (2), plus one include
  ASSERT_EQ(m.runs.size(), 11u);
  EXPECT_EQ(m.runs.front().id, "fig11a,golden-fixed,hardware.pipelines=1");  // single-valued axes are not in the name
  const regress::Run& c = find(m, "fig11a,cycle,hardware.pipelines=2");
  EXPECT_EQ(c.sets, (std::vector<std::string>{"hardware.pipelines=2", "volume.size=16"}));
  EXPECT_TRUE(c.expect.bit_exact.value_or(false));   // the default at a hardware level
  EXPECT_TRUE(c.expect.cycles_estimate);
  EXPECT_DOUBLE_EQ(c.expect.psnr_min_db.value_or(0), 25);
  ASSERT_TRUE(c.est_cycles.has_value());
  const regress::Run& f = find(m, "fig11a,tlm,hardware.pipelines=1,fault=skew");
  EXPECT_EQ(f.fault, "skew");
  EXPECT_TRUE(f.expect.fault_caught.value_or(false));  // the default with a fault
  EXPECT_FALSE(f.expect.bit_exact.has_value());
  EXPECT_FALSE(f.expect.cycles_estimate);              // the rule names fault = none
  const regress::Run& x = find(m, "extra");
  EXPECT_DOUBLE_EQ(x.expect.psnr_min_db.value_or(0), 40);  // its own expectation wins
  EXPECT_EQ(x.args(), (std::vector<std::string>{"render", "builtin:fig11a", "--level", "cycle", "--quiet", "--set",
                                                "volume.size=16"}));
  EXPECT_THROW(find(m, "fig11a,golden-fixed,hardware.pipelines=1,fault=skew"), std::runtime_error);
}

TEST(RegressMatrix, BundlesAndProducts) {
  const Matrix m = load_matrix(write_matrix("b.toml", R"(
[[matrix]]
name = "v"
[matrix.axes]
scene = ["builtin:fig11a"]
level = ["cycle"]
view = [{ name = "x", projection = "parallel", yaw = 95, pitch = 5 }, { name = "z", yaw = 20 }]
hw = [{ name = "np2", "hardware.pipelines" = 2, "kernel.name" = "lagrange2" }, { name = "own" }]
"view.image" = [[64, 64]]
)"));
  ASSERT_EQ(m.runs.size(), 4u);
  const regress::Run& r = find(m, "v/fig11a,cycle,hw=np2,view=x");
  // the axes in key order after scene and level; a bundle's keys in key order
  EXPECT_EQ(r.sets, (std::vector<std::string>{"hardware.pipelines=2", "kernel.name=lagrange2", "view.pitch=5",
                                              "view.projection=parallel", "view.yaw=95", "view.image=[ 64, 64 ]"}));
  EXPECT_TRUE(find(m, "v/fig11a,cycle,hw=own,view=z").sets.size() == 2);  // view.image, view.yaw
}

TEST(RegressMatrix, BadInputNamesTheFileAndTheField) {
  auto error_of = [](const std::string& text) {
    try {
      load_matrix(write_matrix("bad.toml", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("[axes]\nscene = [\"builtin:fig11a\"]\nlevel = [\"cycle\"]\n\"hardware.pipelines\" = 2\n")
                .find("bad.toml: axes.hardware.pipelines: expects a non-empty list"),
            std::string::npos);
  EXPECT_NE(error_of("[axes]\nscene = [\"builtin:fig11a\"]\nlevel = [\"cycle\"]\n[[expect]]\nbit_exact = 1\n")
                .find("bad.toml: expect[0].bit_exact: expects true or false"),
            std::string::npos);
  EXPECT_NE(error_of("[axes]\nscene = [\"builtin:fig11a\"]\nlevel = [\"cycle\"]\n\"kernel.name\" = [\"lanczos\"]\n")
                .find("kernel.name: unknown kernel"),
            std::string::npos);
}

TEST(RegressShards, TheLongestFirstOntoTheLeastLoaded) {
  std::vector<regress::Run> runs(5);
  const double t[] = {8, 4, 3, 3, 2};
  std::vector<const regress::Run*> ptr;
  for (int i = 0; i < 5; ++i) {
    runs[size_t(i)].id = "r" + std::to_string(i);
    runs[size_t(i)].est_time_s = t[i];
    ptr.push_back(&runs[size_t(i)]);
  }
  const auto a = assign_shards(ptr, 2);
  std::map<int, double> load;
  for (const auto& [id, k] : a) load[k] += t[id[1] - '0'];
  EXPECT_EQ(a.at("r0"), 0);
  EXPECT_DOUBLE_EQ(load[0], 10);  // 8 + 2
  EXPECT_DOUBLE_EQ(load[1], 10);  // 4 + 3 + 3
}

TEST(RegressJunit, EscapesMarkupAndControlCharacters) {
  EXPECT_EQ(xml_escape("a<b & \"c\" 'd'>\n\x01"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;&#10;?");
}

TEST(RegressMatrix, AnExitStatusOrAListOfThem) {
  const Matrix m = load_matrix(write_matrix("e.toml", R"(
[[include]]
name = "one"
table = 3
args = ["--V", "8", "--Np", "2"]
[[include]]
name = "either"
table = 3
args = ["--V", "8", "--Np", "2", "--fault", "folding+1"]
expect = { exit_status = [0, 1], table = [{ V = 8, Np = 2, folding_delay = 2 }] }
)"));
  const regress::Run& one = find(m, "one");
  EXPECT_TRUE(one.expect.exit_ok(0));
  EXPECT_FALSE(one.expect.exit_ok(1));
  const regress::Run& either = find(m, "either");
  EXPECT_TRUE(either.expect.exit_ok(0) && either.expect.exit_ok(1));
  EXPECT_FALSE(either.expect.exit_ok(2));
  EXPECT_EQ(either.expect.exit_text(), "0 or 1");
  EXPECT_EQ(either.args(), (std::vector<std::string>{"table", "3", "--json", "--V", "8", "--Np", "2", "--fault", "folding+1"}));
}
