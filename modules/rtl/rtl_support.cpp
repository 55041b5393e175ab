#include <verilated.h>
#include <verilated_cov.h>

#include "modules/rtl/rtl_configs.h"

namespace ppconv::hw {

bool rtl_coverage_write(const std::string& path) {
  bool any = false;
  for (const auto& c : rtl_configs()) any = any || c.coverage;
  if (!any) return false;
  Verilated::threadContextp()->coveragep()->write(path.c_str());
  return true;
}

void rtl_trace_ever_on() { Verilated::traceEverOn(true); }

}  // namespace ppconv::hw
