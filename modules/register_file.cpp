#include "modules/register_file.h"

namespace ppconv::hw {

RegisterFile::RegisterFile(const CoreParams& p)
    : p_(p),
      scalar_(kScalarCount, 0),
      slices_(size_t(p.slice_table_depth)),
      lut_(size_t(p.lut_entries)),
      phases_(1 << p.fmt.phase_bits),
      words_(p.weight_words_per_phase()) {
  if (p.weight_table) wtab_.assign(size_t(p.slice_table_depth) * size_t(phases_) * size_t(2 * words_), 0);
}

bool RegisterFile::write(uint32_t addr, uint64_t data) {
  ++writes_;
  if (addr < kScalarCount) {
    scalar_[addr] = data;
    return true;
  }
  if (addr >= kSliceTable && addr < kSliceTable + 4u * uint32_t(slices_.size())) {
    SliceEntry& e = slices_[(addr - kSliceTable) / 4];
    const int64_t v = int64_t(data);
    switch ((addr - kSliceTable) % 4) {
      case SLICE_T0I: e.T0i = v; break;
      case SLICE_T0J: e.T0j = v; break;
      case SLICE_D: e.D = v; break;
      default: e.A = v; break;
    }
    return true;
  }
  if (addr >= kLut && addr < kLut + 2u * uint32_t(lut_.size())) {
    LutEntry& e = lut_[(addr - kLut) / 2];
    const uint32_t lo = uint32_t(data), hi = uint32_t(data >> 32);
    if ((addr - kLut) % 2 == 0) e.r = lo, e.g = hi;
    else e.b = lo, e.a = hi;
    return true;
  }
  if (!wtab_.empty() && addr >= kWeightTable && addr - kWeightTable < uint32_t(wtab_.size() / 2)) {
    const size_t w = size_t(addr - kWeightTable);
    wtab_[2 * w] = int32_t(uint32_t(data));
    wtab_[2 * w + 1] = int32_t(uint32_t(data >> 32));
    return true;
  }
  return false;
}

}  // namespace ppconv::hw
