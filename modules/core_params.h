// ppconv — the core's elaboration parameters: the hardware it is built as, derived by one
// function from what a scene asks of it (as cva6's build_config_pkg derives its parameters).
// Everything that changes with the scene's view is a frame register instead (register_map.h):
// a view change is a register write, not a rebuild. The SystemC model is built from these
// parameters, the Verilog core gets them as `parameter`s, and the testbench's driver and reports
// read them; ARCHITECTURE.md "Elaboration parameters" lists them.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

#include "modules/formats.h"

namespace ppconv::hw {

constexpr int kMaxTaps = 9;  // the most taps a core is built with

// What a scene asks of the hardware.
struct CoreRequest {
  int pipelines = 4;     // N_p: a power of two, 1 .. 64
  int taps = 2;          // M: 1 .. 9
  int max_side = 64;     // the largest streamed extent the core serves (a multiple of N_p, <= 1024)
  int max_base = 128;    // the largest base-plane side
  Formats formats;       // voxel_bits set; dda_frac_bits 0 = auto
  bool weight_table = false;  // per-slice weight tables (the aa- kernels, whose weights follow sigma(k))
  double max_sigma = 1;  // the largest sigma(k) the DDA scales by (a perspective eye close to a slice's plane)
};

// A request the hardware cannot be built for: the scene key it comes from and why.
class ParamError : public std::invalid_argument {
 public:
  ParamError(std::string field, const std::string& what) : std::invalid_argument(what), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

struct CoreParams {
  // ---- the request, checked
  int Np = 1, log2_Np = 0;  // pipelines (and banks, and rendering pipelines)
  int M = 1;                // taps per axis
  int V_max = 1;            // the largest streamed extent
  int base_max = 1;         // the largest base-plane side
  Formats fmt;              // resolved: dda_frac_bits filled in
  bool weight_table = false;

  // ---- the kernel's window around its slot: taps slot - below .. slot + above
  int below = 0, above = 0;  // floor((M - 1)/2), M - 1 - below

  // ---- widths (bits)
  int voxel_bits = 8;
  int weight_bits = 12;     // signed weights, W + 2
  int stage_bits = 14;      // a and b, signed
  int dda_frac_bits = 16;   // F
  int dda_bits = 32;        // the DDA registers (signed)
  int slot_bits = 12;       // a slot index (signed: border slots are negative)
  int ray_bits = 8;         // a base-plane coordinate (unsigned)
  int lut_entries = 256;    // 2^lut_index
  int acc_alpha_bits = 17, acc_color_bits = 17;  // Q1.A and Q1.C accumulators: A + 1, C + 1 bits
  int bank_addr_bits = 16;  // a bank word address
  int bp_addr_bits = 16;    // a base-plane address (w * base_w + u)

  // ---- delays (in T_m; Table 3 at V_max): the capacity each delay line is built with. A frame
  // programs the length it uses (ROW_CYCLES, SLICE_CYCLES) up to this.
  int folds = 0;                 // A = ceil((M - 1)/N_p), at least 1 for M > 1: folding delays per tap
  long j_delay_capacity = 0;     // V_max / N_p
  long k_delay_capacity = 0;     // V_max^2 / N_p
  long left_folding_capacity = 0;  // V_max / N_p
  int folding_delay = 1;         // one register

  // ---- tables
  int slice_table_depth = 1;     // per-slice DDA entries: V_max
  long weight_table_words = 0;   // the aa- kernels' weights: V_max slices x 2^P phases x ceil(M/2) words
  long bank_words = 0;           // words per bank the address space covers: V_max^3 / N_p

  int weight_words_per_phase() const { return (M + 1) / 2; }
};

// The one derivation. Throws ParamError for a request the hardware cannot serve.
CoreParams derive_core_params(const CoreRequest& r);

// The Verilog core's parameters for the same configuration, as Verilator `-G` options; table_mode
// builds the core for Tables 1 and 2 (identifier weights, 64-bit sums, no compositing).
std::string verilog_parameters(const CoreParams& p, bool table_mode = false);

}  // namespace ppconv::hw
