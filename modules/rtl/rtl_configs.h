// ppconv — the Verilog core's configurations this build verilated (modules/rtl/CMakeLists.txt):
// each with the request it was derived from, the -G list Verilator was given, and a factory for
// its hw::RtlCore. The rtl level picks the one that serves a scene.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "modules/core_ports.h"
#include "modules/system.h"

namespace ppconv::hw {

// What the testbench asks of a verilated core beyond its ports: Verilator's own wave dump of it.
class RtlModel {
 public:
  virtual ~RtlModel() = default;
  // Opens an FST dump of the core's signals below `scope` (a hierarchical name under the model's,
  // empty: all), `levels` deep (0: all); call during the simulation (after sc_start began).
  virtual void trace_open(const std::string& path, const std::string& scope, int levels) = 0;
  virtual void trace_close() = 0;
};

// Writes the line and toggle coverage of every coverage-built core in this process (Verilator's
// coverage.dat format, for verilator_coverage); false when none was built with coverage.
bool rtl_coverage_write(const std::string& path);
// The value of a signal of a verilated core built with --public-flat-rw (the table
// configuration): `scope` is Verilator's scope name (the SystemC hierarchy, then the Verilog's,
// generate blocks as name[n], e.g. top.core.rtl.ppconv_core.pipe[0].i_group), `var` the signal, at most 64 bits; false if either is
// not found. The tables read the table configuration's registers through it.
bool rtl_peek(const std::string& scope, const std::string& var, uint64_t* value);
// A signal of a verilated core found once and read every cycle (the signals rtl/ppconv_observe.vlt
// makes readable in every configuration, or any in the table configuration): scope and var as
// for rtl_peek; throws std::runtime_error naming the signal when it is not there.
class RtlSignal {
 public:
  RtlSignal() = default;
  RtlSignal(const std::string& scope, const std::string& var);
  uint64_t get() const;
  explicit operator bool() const { return data_ != nullptr; }

 private:
  const void* data_ = nullptr;
  uint32_t bytes_ = 0;
};
// Every public scope's name, one a line (to find a name for rtl_peek).
std::string rtl_scopes();
// Lets the verilated cores trace (before they are built, if a run dumps waves).
void rtl_trace_ever_on();

struct RtlConfig {
  const char* name;
  int pipelines, taps, max_side, max_base, voxel_bits;
  const char* formats;  // modules/rtl/rtl_formats.h
  bool table_mode;      // built for Tables 1 and 2
  bool coverage;        // built with Verilator's line and toggle coverage
  const char* gparams;  // the -G list it was verilated with
  System::CoreFactory make;
};

const std::vector<RtlConfig>& rtl_configs();

}  // namespace ppconv::hw
