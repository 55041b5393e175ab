// ppconv — the base-plane memory, outside the core as external SDRAM: one accumulator word per
// base-plane pixel, a read and a write port per rendering pipeline. At each clock edge it takes
// the writes, then answers the reads (so a read sees a write of the same edge); the data leave one
// cycle after the request. The host clears it before a frame and reads the image after it.
#pragma once
#include <systemc>

#include <vector>

#include "modules/port_links.h"
#include "modules/sc_types.h"

namespace ppconv::hw {

class BaseplaneMemory : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};
  sc_core::sc_vector<sc_core::sc_in<uint32_t>> rreq_i{"rreq_i"};
  sc_core::sc_vector<sc_core::sc_out<Accum>> rdata_o{"rdata_o"};
  sc_core::sc_vector<sc_core::sc_in<BaseWrite>> wreq_i{"wreq_i"};

  BaseplaneMemory(sc_core::sc_module_name name, int ports, size_t words);
  // The host's side: clear for a frame of w x h pixels, or load it with w x h words (a frame that
  // continues a base plane: a window of slices), read a pixel.
  void clear(int w, int h);
  void load(int w, int h, const std::vector<Accum>& words);
  const Accum& at(int u, int w) const { return mem_[size_t(w) * size_t(w_) + size_t(u)]; }
  int width() const { return w_; }
  int height() const { return h_; }
  uint64_t writes() const { return writes_; }

 private:
  void end_of_elaboration() override;
  void tick();
  std::vector<Accum> mem_;
  int w_ = 0, h_ = 0;
  uint64_t writes_ = 0;
  // the ports' channels (port_links.h)
  std::vector<InLink<uint32_t>> rreq_;
  std::vector<OutLink<Accum>> rdata_;
  std::vector<InLink<BaseWrite>> wreq_;
};

}  // namespace ppconv::hw
