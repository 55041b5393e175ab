// The long runs (CTest label `slow`, not in the default suite: `ctest -L slow`): every built-in
// scene at its full size at the cycle level, cross-checked bit-exact with golden-fixed sample by
// sample and write by write, and the 256^3 scenes again with more pipelines.
#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "arch_common.h"
#include "frontend/scene.h"

using namespace ppconv;
using namespace ppconv::test;
using nlohmann::json;

namespace {

void expect_full_frame_bit_exact(const std::string& scene, const std::vector<std::string>& sets) {
  const json o = cycle_run(scene, sets);
  EXPECT_FALSE(o["mismatch"].get<bool>()) << scene << ": " << o["message"];
  EXPECT_GT(o["samples"].get<uint64_t>(), 0u) << scene;
  EXPECT_EQ(o["samples"], o["golden_samples"]) << scene;
  EXPECT_EQ(o["hash"], o["golden_hash"]) << scene << ": the base plane";
  EXPECT_EQ(o["errors"], 0u) << scene;
  EXPECT_EQ(o["reads"].get<long>() * o["Np"].get<long>(), o["voxels"].get<long>()) << scene << ": each voxel read once";
  EXPECT_EQ(o["stream_cycles"], o["stream_formula"]) << scene;
  std::cout << scene << " " << testing::PrintToString(sets) << ": " << o["samples"] << " samples bit-exact in "
            << o["cycles"] << " cycles\n";
}

std::vector<std::string> builtin_names() {
  std::vector<std::string> n;
  for (const auto& b : builtin_scenes()) n.push_back(b.name);
  return n;
}

}  // namespace

class EveryBuiltinAtFullSize : public testing::TestWithParam<std::string> {};

TEST_P(EveryBuiltinAtFullSize, CycleLevelIsBitExactWithGoldenFixed) {
  expect_full_frame_bit_exact("builtin:" + GetParam(), {});
}

INSTANTIATE_TEST_SUITE_P(Slow, EveryBuiltinAtFullSize, testing::ValuesIn(builtin_names()),
                         [](const testing::TestParamInfo<std::string>& i) {
                           std::string s = i.param;
                           for (char& c : s)
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

// The 256^3 frames with 8 and 16 pipelines: the same samples, N_p times fewer reads a pipeline.
TEST(Slow, Fig11dAndSphere256With8And16Pipelines) {
  for (const char* np : {"8", "16"}) {
    expect_full_frame_bit_exact("builtin:fig11d", {std::string("hardware.pipelines=") + np});
    expect_full_frame_bit_exact("builtin:sphere256", {std::string("hardware.pipelines=") + np});
  }
}
