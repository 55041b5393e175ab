// ppconv — the host's driver for ppconv_core: it programs the hardware as a device driver would.
// From the view's factorisation it computes the frame registers and tables of the register map
// (modules/register_map.h), each with the integer formula ARCHITECTURE.md "Register map" gives;
// and it knows the skewed memory's layout, to load a volume into the banks.
//
// Only integers leave the driver. The per-slice DDA constants, the transfer-function table and the
// aa- kernels' weight tables are the frame's inputs, computed with the golden model's host-side
// functions (golden/dda.h slice_dda, golden/composite.h fixed_lut, golden/kernel.h fixed_weights),
// which golden-fixed takes too; the core's per-cycle arithmetic is its own.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "golden/kernel.h"
#include "golden/transfer.h"
#include "golden/view.h"
#include "golden/volume.h"
#include "modules/core_params.h"
#include "modules/register_map.h"

namespace ppconv {

// The skewed memory's layout (equations 10-12 for a volume stored with extents X_p, Y_p, Z_p,
// each a multiple of N_p): voxel (x, y, z) lives in bank (x + y + z) mod N_p at word
// floor(m_s / N_p) + y X_p/N_p + z X_p Y_p/N_p with m_s = (x + y + z) mod X_p. A cube of side V
// stores by the paper's equation 11.
struct Layout {
  std::array<int, 3> ext{1, 1, 1};  // X_p, Y_p, Z_p
  int Np = 1;
  int bank(int x, int y, int z) const { return int((long(x) + y + z) % Np); }
  long word(int x, int y, int z) const {
    const long ms = (long(x) + y + z) % ext[0];
    return ms / Np + long(y) * (ext[0] / Np) + long(z) * (long(ext[0]) * ext[1] / Np);
  }
  long bank_words() const { return long(ext[0]) * ext[1] * ext[2] / Np; }
  // The extents a volume of `dims` is stored with: each side padded up to a multiple of N_p, with
  // room for the border slots (M - 1 more) when they are served.
  static Layout for_volume(const std::array<int, 3>& dims, int Np, int M, bool border);
};

// Loads a volume into banks (bank n's words at banks[n]); the padding is 0.
void load_banks(const Volume& vol, const Layout& L, std::vector<uint16_t*>& banks);

// A frame's programming: the register writes, in the order the host sends them, and the scalar
// values decoded (for reports and the testbench).
struct FrameProgram {
  std::vector<std::pair<uint32_t, uint64_t>> writes;
  std::array<int64_t, hw::kScalarCount> reg{};
  int64_t get(hw::Reg r) const { return reg[r]; }
  long read_cycles() const { return long(reg[hw::EXT_K]) * long(reg[hw::SLICE_CYCLES]); }
  // The first slice streamed (sheared k): 0, or for a part of a view that starts past the eye
  // (Factorization::k_first > 0) the first slice its k-taps read. The stream is then the
  // sub-volume of the slices from it on: the core counts its slices from 0 there, so the sample
  // it reports on its slice k' is the frame's slice first_slice + k'.
  int first_slice = 0;
  // A window of slices (FrameSpec::window): the frame's slices it composites, first .. last
  // (sheared k; -1: every slice), and the slices it streams, first_slice .. first_slice + N_K - 1.
  int window_first = -1, window_last = -1;
};

// The first sheared slice a frame streams: 0, or for a part of a view that starts past the eye
// (Factorization::k_first > 0) the first slice its k-taps read; the frame streams N_k minus it.
inline int first_streamed_slice(const Factorization& fz, const Kernel& kernel) {
  return std::max(0, fz.k_first + kernel.first_tap_offset());
}

// What the frame needs: the core it runs on, the volume's layout, the view.
struct FrameSpec {
  const hw::CoreParams* core = nullptr;
  Layout layout;
  const Factorization* fz = nullptr;
  Kernel kernel;
  const TransferFunction* transfer = nullptr;
  bool border = false;         // serve the border slots (every sample whose taps touch the volume)
  hw::Fault fault = hw::FAULT_NONE;
  // A window of slices (--window-slices FIRST:LAST, sheared k of the frame; -1: the whole frame):
  // the stream is the sub-volume of the slices the window's k-taps read, and the streamed slices
  // outside the window are convolved but not composited (ARCHITECTURE.md "A window of slices").
  int window_first = -1, window_last = -1;
};

// A frame the core cannot run: the scene key it comes from and why.
class DriverError : public std::invalid_argument {
 public:
  DriverError(std::string field, const std::string& what) : std::invalid_argument(what), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

FrameProgram program_frame(const FrameSpec& f);

}  // namespace ppconv
