// ppconv — the Verilog core's parameters for one built configuration, from the one derivation the
// SystemC model is elaborated with (hw::derive_core_params, hw::verilog_parameters). Run by CMake
// at configure time (modules/rtl/CMakeLists.txt): its output is the configuration's Verilator -G
// list, so the two can never disagree. Also linked into the tests, which derive the list again
// and compare it with what the build used.
//
// Usage: ppconv_rtl_params PIPELINES TAPS MAX_SIDE MAX_BASE VOXEL_BITS FORMATS TABLE_MODE
//   FORMATS: default | narrow (modules/rtl/rtl_formats.h)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "modules/core_params.h"
#include "modules/rtl/rtl_formats.h"

int main(int argc, char** argv) {
  if (argc != 8) {
    std::fprintf(stderr, "usage: %s PIPELINES TAPS MAX_SIDE MAX_BASE VOXEL_BITS FORMATS TABLE_MODE\n", argv[0]);
    return 2;
  }
  ppconv::hw::CoreRequest r;
  r.pipelines = std::atoi(argv[1]);
  r.taps = std::atoi(argv[2]);
  r.max_side = ppconv::hw::rtl_core_side(std::atoi(argv[3]), r.taps, r.pipelines, std::atoi(argv[7]) != 0);
  r.max_base = std::atoi(argv[4]);
  if (!ppconv::hw::rtl_formats(argv[6], r.formats)) {
    std::fprintf(stderr, "%s: unknown format set '%s' (default, narrow)\n", argv[0], argv[6]);
    return 2;
  }
  r.formats.voxel_bits = std::atoi(argv[5]);
  try {
    const ppconv::hw::CoreParams p = ppconv::hw::derive_core_params(r);
    std::printf("%s\n", ppconv::hw::verilog_parameters(p, std::atoi(argv[7]) != 0).c_str());
  } catch (const ppconv::hw::ParamError& e) {
    std::fprintf(stderr, "%s: %s: %s\n", argv[0], e.field().c_str(), e.what());
    return 2;
  }
  return 0;
}
