// ppconv — one convolution pipeline (paper sections 4.3-5.2): the i, j and k groups of M
// multiply-add stages each, fed by its own memory bank, talking only to its left and right
// neighbours on the ring (the lateral links carry voxels and partial results, Fig. 4, Fig. 5),
// with the shear DDA that gives each slot its resampling position. The direction selector takes
// the lateral input from the right neighbour, or from the left one for views traversed in
// reverse (arch.h).
#pragma once
#include <systemc>

#include <memory>

#include "modules/arch.h"
#include "modules/convolution_group.h"
#include "modules/sc_types.h"
#include "modules/shear_dda.h"

namespace ppconv::arch {

class ConvolutionPipeline : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_in<bool> frame_start{"frame_start"};
  sc_core::sc_in<uint32_t> voxel{"voxel"};           // from this pipeline's bank
  sc_core::sc_in<Lateral> from_right{"from_right"};  // ring neighbours
  sc_core::sc_in<Lateral> from_left{"from_left"};
  sc_core::sc_out<Lateral> lateral{"lateral"};
  sc_core::sc_out<Element> sample{"sample"};         // to the deskew

  ConvolutionPipeline(sc_core::sc_module_name name, int bank, const Geometry& g, const ShearDDA& shear,
                      const Formats& fmt, TableMode table = {});
  int bank() const { return n_; }
  ConvolutionGroup& group(Axis a) { return *groups_[a]; }
  const ConvolutionGroup& group(Axis a) const { return *groups_[a]; }
  int latency() const;  // voxel in -> sample out
  const Formats& formats() const { return fmt_; }

 private:
  void tick();
  const Geometry& geo_;
  Formats fmt_;
  int n_, p_;
  std::unique_ptr<ConvolutionGroup> groups_[3];
  Lateral out_;  // scratch for the lateral output
  // The shear block's stream position: the cycle of the request whose data arrive now (the
  // bank answers one cycle after the address generator asks); idle until frame_start.
  bool running_ = false;
  long read_cycles_ = 0;  // V^3/N_p
  long t_ = 0;
  int k_ = 0, row_ = 0, g_ = 0, rot_ = 0;
};

}  // namespace ppconv::arch
