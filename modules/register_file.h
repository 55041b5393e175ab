// ppconv — the core's register file: the frame registers and tables of register_map.h, written
// one 64-bit word a cycle through the register port. The blocks read their registers from here;
// none of them holds a copy of the host's view.
#pragma once
#include <cstdint>
#include <vector>

#include "modules/core_params.h"
#include "modules/register_map.h"

namespace ppconv::hw {

struct LutEntry {  // unsigned Q1.L
  uint32_t r = 0, g = 0, b = 0, a = 0;
};

struct SliceEntry {
  int64_t T0i = 0, T0j = 0, D = 0, A = 0;
};

class RegisterFile {
 public:
  explicit RegisterFile(const CoreParams& p);
  // One write; false for an address outside the map or the core's tables.
  bool write(uint32_t addr, uint64_t data);
  // scalars
  int64_t get(Reg r) const { return int64_t(scalar_[r]); }
  Fault fault() const { return Fault(scalar_[FAULT]); }
  bool mirrored() const { return scalar_[ORDER] & 1; }
  int d() const { return mirrored() ? -1 : 1; }
  // tables
  const SliceEntry& slice(int k) const { return slices_[size_t(k)]; }  // k in [0, depth)
  int clamp_slice(int k) const {
    const int n = int(get(N_K));
    return k < 0 ? 0 : (k >= n ? (n > 0 ? n - 1 : 0) : k);
  }
  const LutEntry& lut(int e) const { return lut_[size_t(e)]; }
  const int32_t* weights(int k, int phase) const {  // the weight table's M weights (aa- kernels)
    return &wtab_[(size_t(k) * size_t(phases_) + size_t(phase)) * size_t(words_ * 2)];
  }
  uint64_t writes() const { return writes_; }

 private:
  const CoreParams& p_;
  std::vector<uint64_t> scalar_;
  std::vector<SliceEntry> slices_;
  std::vector<LutEntry> lut_;
  std::vector<int32_t> wtab_;
  int phases_ = 1, words_ = 1;
  uint64_t writes_ = 0;
};

}  // namespace ppconv::hw
