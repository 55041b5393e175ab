// ppconv — the address generator (Fig. 9 "Address Gen", Fig. 3, equation 8): from frame_start_i
// it waits PREAMBLE cycles (the chains of the first slots start there, with no reads), then
// steps i by N_p, then j, then k over EXT_I x EXT_J x EXT_K voxels, sending each bank every cycle
// the word its pipeline reads (equations 10-12 generalised to the volume's extents):
//
//   voxel (x, y, z) of a volume stored with extents X_p, Y_p, Z_p (multiples of N_p) lives in
//   bank (x + y + z) mod N_p at word floor(m_s / N_p) + y X_p/N_p + z X_p Y_p/N_p, with
//   m_s = (x + y + z) mod X_p (for a cube of side V: equation 11).
//
// In cycle g of a row, pipeline p reads the voxel at skew position m = g N_p + p of the row,
// virtual i = (m - rot) mod EXT_I, which lies in bank p (or N_p - 1 - p mirrored). The word is
// formed by adds only: per pipeline the skew index m_s (mod X_p) and the i term ADDR_CI * (real i)
// step by N_p a cycle (and by the wrap constants where virtual i wraps round the row), and the
// row term steps once a row and once a slice; the rotation moves by 1 a row and ADDR_JUMP a slice.
#pragma once
#include <systemc>

#include <vector>

#include "modules/address_unit.h"
#include "modules/core_params.h"
#include "modules/port_links.h"
#include "modules/register_file.h"

namespace ppconv::hw {

class AddressGenerator : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};
  sc_core::sc_in<bool> rst_ni{"rst_ni"};
  sc_core::sc_in<bool> frame_start_i{"frame_start_i"};
  sc_core::sc_vector<sc_core::sc_out<uint32_t>> bank_req_o{"bank_req_o"};  // by bank: sc_types.h bank_req

  AddressGenerator(sc_core::sc_module_name name, const CoreParams& params, const RegisterFile& regs);
  // The stream cycle of the next request (-PREAMBLE at frame start); reads so far this frame.
  long cycle() const { return t_; }
  uint64_t reads() const { return reads_done_; }
  int slice() const { return k_; }
  int row() const { return r_; }
  int g() const { return g_; }

 private:
  void end_of_elaboration() override;
  void tick();
  void start_frame();
  const CoreParams& P_;
  const RegisterFile& regs_;
  AddressUnit unit_;
  bool running_ = false;
  long t_ = 0, reads_ = 0;
  uint64_t reads_done_ = 0;
  int ext_j_ = 1, row_cycles_ = 1;
  int k_ = 0, r_ = 0, g_ = 0;
  std::vector<int> bank_of_pipe_;
  // the ports' channels (port_links.h)
  InLink<bool> rst_ = nullptr, frame_start_ = nullptr;
  std::vector<OutLink<uint32_t>> bank_req_;
};

}  // namespace ppconv::hw
