#include <verilated.h>
#include <verilated_cov.h>
#include <verilated_syms.h>

#include "modules/rtl/rtl_configs.h"

#include <stdexcept>

namespace ppconv::hw {

bool rtl_coverage_write(const std::string& path) {
  bool any = false;
  for (const auto& c : rtl_configs()) any = any || c.coverage;
  if (!any) return false;
#if VM_COVERAGE  // (a build with no coverage configuration links no coverage runtime)
  Verilated::threadContextp()->coveragep()->write(path.c_str());
  return true;
#else
  (void)path;
  return false;
#endif
}

bool rtl_peek(const std::string& scope, const std::string& var, uint64_t* value) {
  const VerilatedScope* sc = Verilated::threadContextp()->scopeFind(scope.c_str());
  if (!sc) return false;
  VerilatedVar* v = sc->varFind(var.c_str());
  if (!v) return false;
  const uint32_t bytes = v->entSize();
  const void* d = v->datap();
  if (bytes == 1) *value = *static_cast<const CData*>(d);
  else if (bytes == 2) *value = *static_cast<const SData*>(d);
  else if (bytes == 4) *value = *static_cast<const IData*>(d);
  else if (bytes == 8) *value = *static_cast<const QData*>(d);
  else return false;
  return true;
}

RtlSignal::RtlSignal(const std::string& scope, const std::string& var) {
  const VerilatedScope* sc = Verilated::threadContextp()->scopeFind(scope.c_str());
  VerilatedVar* v = sc ? sc->varFind(var.c_str()) : nullptr;
  if (!v || v->entSize() > 8)
    throw std::runtime_error("rtl: no readable signal " + scope + "." + var +
                             " in the verilated core (rtl/ppconv_observe.vlt names those kept readable)");
  data_ = v->datap();
  bytes_ = v->entSize();
}

uint64_t RtlSignal::get() const {
  switch (bytes_) {
    case 1: return *static_cast<const CData*>(data_);
    case 2: return *static_cast<const SData*>(data_);
    case 4: return *static_cast<const IData*>(data_);
    default: return *static_cast<const QData*>(data_);
  }
}

std::string rtl_scopes() {
  std::string s;
  const VerilatedScopeNameMap* m = Verilated::threadContextp()->scopeNameMap();
  if (m)
    for (const auto& kv : *m) s += std::string(kv.first) + "\n";
  return s;
}

void rtl_trace_ever_on() { Verilated::traceEverOn(true); }

}  // namespace ppconv::hw
