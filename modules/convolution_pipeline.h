// ppconv — one convolution pipeline (paper sections 4.3-5.2): the i, j and k groups of M
// multiply-add stages each, fed by its own memory bank, talking only to its left and right
// neighbours on the ring (the lateral links carry voxels and partial results, Fig. 4, Fig. 5),
// with the shear DDA that gives each voxel its resampling position. The direction selector takes
// the lateral input from the right neighbour, or from the left one for views traversed in
// reverse (ORDER).
#pragma once
#include <systemc>

#include <memory>

#include "modules/convolution_group.h"
#include "modules/core_params.h"
#include "modules/port_links.h"
#include "modules/register_file.h"
#include "modules/sc_types.h"
#include "modules/shear_dda.h"
#include "modules/weight_generator.h"

namespace ppconv::hw {

class ConvolutionPipeline : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};
  sc_core::sc_in<bool> rst_ni{"rst_ni"};
  sc_core::sc_in<bool> frame_start_i{"frame_start_i"};
  sc_core::sc_in<uint32_t> voxel_i{"voxel_i"};          // from this pipeline's bank
  sc_core::sc_in<Lateral> from_right_i{"from_right_i"};  // ring neighbours
  sc_core::sc_in<Lateral> from_left_i{"from_left_i"};
  sc_core::sc_out<Lateral> lateral_o{"lateral_o"};
  sc_core::sc_out<Element> sample_o{"sample_o"};         // to the deskew

  // Pipeline `bank` of the core (wired to bank `bank`); side_band: fill the observation side band.
  ConvolutionPipeline(sc_core::sc_module_name name, int bank, const CoreParams& params, const RegisterFile& regs,
                      const WeightGenerator& weights, TableMode table, bool side_band);
  int bank() const { return n_; }
  ConvolutionGroup& group(Axis a) { return *groups_[a]; }
  const ConvolutionGroup& group(Axis a) const { return *groups_[a]; }
  const ShearDda& shear() const { return shear_; }
  int latency() const;  // voxel in -> sample out (this frame)
  bool frame_ok() const { return frame_ok_; }

 private:
  void end_of_elaboration() override;
  void tick();
  const CoreParams& params_;
  const RegisterFile& regs_;
  int n_;
  ShearDda shear_;
  std::unique_ptr<ConvolutionGroup> groups_[3];
  Lateral out_;
  bool side_band_ = true, frame_ok_ = true, reverse_ = false;  // reverse_: the lateral input from the left
  int countdown_ = 0;  // cycles from frame_start_i to the frame's first voxel: the bank's two edges
  bool running_ = false;
  // the ports' channels (port_links.h)
  InLink<bool> rst_ = nullptr, frame_start_ = nullptr;
  InLink<uint32_t> voxel_ = nullptr;
  InLink<Lateral> from_right_ = nullptr, from_left_ = nullptr;
  OutLink<Lateral> lateral_ = nullptr;
  OutLink<Element> sample_ = nullptr;
};

}  // namespace ppconv::hw
