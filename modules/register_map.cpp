#include "modules/register_map.h"

namespace ppconv::hw {

const std::vector<FaultInfo>& fault_catalogue() {
  static const std::vector<FaultInfo> faults = {
      {FAULT_J_DELAY_LONG, "j-delay+1", "the j-delay one cycle longer than the row period", false},
      {FAULT_J_DELAY_SHORT, "j-delay-1", "the j-delay one cycle shorter than the row period", false},
      {FAULT_K_DELAY_LONG, "k-delay+1", "the k-delay one cycle longer than the slice period", false},
      {FAULT_K_DELAY_SHORT, "k-delay-1", "the k-delay one cycle shorter than the slice period", false},
      {FAULT_LEFT_FOLDING_LONG, "left-folding+1", "the left-folding delay one cycle longer than the row period", false},
      {FAULT_LEFT_FOLDING_SHORT, "left-folding-1", "the left-folding delay one cycle shorter than the row period",
       false},
      {FAULT_FOLDING_LONG, "folding+1", "the folding delay 2 cycles instead of 1", false},
      {FAULT_FOLDING_SHORT, "folding-1", "the folding delay 0 cycles instead of 1", false},
      {FAULT_SKEW, "skew", "the address generator's rotation one step off (every read from the wrong word)", true},
      {FAULT_SELECTORS_SWAPPED, "selectors-swapped",
       "the folding selectors swapped: the left-folded path where the folded one is due, and back", false},
      {FAULT_ENABLE_INVERTED, "enable-inverted", "the i-enable flag of every slot inverted", true},
      {FAULT_PHASE_ROUNDED, "phase-rounded", "the weight phase rounded to nearest instead of truncated", true},
      {FAULT_WEIGHTS_TRUNCATED, "weights-truncated", "the weight generator truncates its weights instead of rounding",
       true},
      {FAULT_DDA_INCREMENT, "dda-increment+1", "the shear DDA's step one LSB too large", true},
      {FAULT_DESKEW_LANE, "deskew-lane+1", "the deskew routes each sample one rendering pipeline over", false},
      {FAULT_COMPOSITING_ROUNDING, "compositing-rounding",
       "the compositing rounds the other way (truncates where the format rounds, and back)", true},
      {FAULT_SATURATION_OFF, "saturation-off", "the stage registers wrap instead of saturating", true},
  };
  return faults;
}

bool find_fault(const std::string& name, Fault* out) {
  for (const auto& f : fault_catalogue())
    if (name == f.name) {
      *out = f.fault;
      return true;
    }
  return false;
}

const char* fault_name(Fault f) {
  for (const auto& x : fault_catalogue())
    if (x.fault == f) return x.name;
  return "none";
}

}  // namespace ppconv::hw
