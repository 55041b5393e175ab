// ppconv — ppconv_core: everything between the voxel banks and the base-plane memory (Fig. 9):
// the register file, the address generator, the N_P convolution pipelines on their ring (each with
// its shear block, its i, j and k groups, delay lines and folding selectors), the deskew and the
// N_P rendering pipelines. The banks and the base-plane memory stay outside, as external SDRAM
// would. The ports are the SystemC core's (modules/core.h), signal for signal; a per-lane port is
// one packed port of N_P lanes, lane n at [n W +: W] (ARCHITECTURE.md "Ports"). The parameters are
// the elaboration parameters of modules/core_params.h (hw::verilog_parameters gives them as -G
// options); everything that changes with the view is a register.
`include "ppconv_regs.vh"
module ppconv_core #(
  parameter integer N_P = 4,
  parameter integer LOG2_N_P = 2,
  parameter integer M = 3,
  parameter integer V_MAX = 64,
  parameter integer BASE_MAX = 128,
  parameter integer VOXEL_W = 8,
  parameter integer WEIGHT_W = 12,
  parameter integer WEIGHT_FRAC = 10,
  parameter integer PHASE_W = 8,
  parameter integer GUARD_W = 4,
  parameter integer STAGE_W = 14,
  parameter integer DDA_FRAC = 18,
  parameter integer DDA_W = 28,
  parameter integer SLOT_W = 9,
  parameter integer RAY_W = 8,
  parameter integer LUT_INDEX_W = 8,
  parameter integer LUT_W = 12,
  parameter integer ACC_A_W = 17,
  parameter integer ACC_C_W = 17,
  parameter integer BANK_ADDR_W = 16,
  parameter integer BP_ADDR_W = 14,
  parameter integer FOLDS = 1,
  parameter integer J_DELAY_CAP = 16,
  parameter integer K_DELAY_CAP = 1024,
  parameter integer LEFT_FOLDING_CAP = 16,
  parameter integer ROUND_NEAREST = 1,
  parameter integer SATURATE = 1,
  parameter integer WEIGHT_TABLE = 0,  // the aa- kernels' weight table: not in the Verilog core (0 only)
  parameter integer TABLE_MODE = 0,    // Tables 1 and 2: identifier weights, no masks, no rounding
  parameter integer SIDE_BAND = 1      // carry the observation side band (the read tags)
) (
  input  wire        clk_i,
  input  wire        rst_ni,           // synchronous, active low
  input  wire        reg_we_i,         // the register port: one write a cycle
  input  wire [31:0] reg_addr_i,
  input  wire [63:0] reg_wdata_i,
  input  wire        frame_start_i,    // one cycle: run a frame from the registers
  output wire        frame_done_o,     // one cycle: the frame's last sample is written
  output wire [N_P*32-1:0] bank_req_o,                     // per bank {valid, word}
  input  wire [N_P*VOXEL_W-1:0] bank_rdata_i,              // the word asked the cycle before
  output wire [N_P*32-1:0] bp_rreq_o,                      // per rendering pipeline {valid, address}
  input  wire [N_P*(ACC_A_W+3*ACC_C_W)-1:0] bp_rdata_i,    // {a, r, g, b}: the accumulator asked the cycle before
  output wire [N_P*(1+BP_ADDR_W+ACC_A_W+3*ACC_C_W)-1:0] bp_wreq_o,  // {we, address, a, r, g, b}
  output wire [N_P*(1+3*SLOT_W+2*RAY_W+VOXEL_W)-1:0] smp_o          // {valid, i, j, k, u, w, s}: the sample trace
);

  localparam integer SUM_W = ((STAGE_W > VOXEL_W + 1) ? STAGE_W : VOXEL_W + 1) + WEIGHT_W + $clog2(M + 1) + 2;
  localparam integer ACC_W = TABLE_MODE ? 64 : SUM_W;  // partial sums
  localparam integer LANE_W = 3 * M * 64;              // a pipeline's lateral link, one word

  // ---- the register file
  wire [34*64-1:0] regs;
  register_file registers (.clk_i(clk_i), .rst_ni(rst_ni), .reg_we_i(reg_we_i), .reg_addr_i(reg_addr_i),
                           .reg_wdata_i(reg_wdata_i), .regs_o(regs));
  wire [63:0] fault_r = regs[`REG_FAULT*64 +: 64];
  wire [63:0] order_r = regs[`REG_ORDER*64 +: 64];

  // ---- the address generator
  address_generator #(.N_P(N_P), .BANK_ADDR_W(BANK_ADDR_W)) address_gen (
    .clk_i(clk_i), .rst_ni(rst_ni), .frame_start_i(frame_start_i), .fault_i(fault_r[7:0]), .mirrored_i(order_r[0]),
    .ext_i_i(regs[`REG_EXT_I*64 +: 64]), .ext_j_i(regs[`REG_EXT_J*64 +: 64]), .ext_k_i(regs[`REG_EXT_K*64 +: 64]),
    .row_cycles_i(regs[`REG_ROW_CYCLES*64 +: 64]), .slice_cycles_i(regs[`REG_SLICE_CYCLES*64 +: 64]),
    .preamble_i(regs[`REG_PREAMBLE*64 +: 64]), .skew_mod_i(regs[`REG_SKEW_MOD*64 +: 64]),
    .addr_ci_i(regs[`REG_ADDR_CI*64 +: 64]), .addr_ci_wrap_i(regs[`REG_ADDR_CI_WRAP*64 +: 64]),
    .addr_ms_wrap_i(regs[`REG_ADDR_MS_WRAP*64 +: 64]), .addr_row_base_i(regs[`REG_ADDR_ROW_BASE*64 +: 64]),
    .addr_slice_base_i(regs[`REG_ADDR_SLICE_BASE*64 +: 64]), .addr_slice_ci_i(regs[`REG_ADDR_SLICE_CI*64 +: 64]),
    .addr_slice_ms_i(regs[`REG_ADDR_SLICE_MS*64 +: 64]), .addr_jump_i(regs[`REG_ADDR_JUMP*64 +: 64]),
    .addr_vi0_i(regs[`REG_ADDR_VI0*64 +: 64]), .addr_ci0_i(regs[`REG_ADDR_CI0*64 +: 64]),
    .addr_ms0_i(regs[`REG_ADDR_MS0*64 +: 64]), .addr_base0_i(regs[`REG_ADDR_BASE0*64 +: 64]),
    .bank_req_o(bank_req_o));

  // ---- the convolution pipelines on their ring: pipeline n takes its right neighbour's link
  // (n + 1) and its left neighbour's (n - 1)
  wire [N_P*LANE_W-1:0] lat_v, lat_t, lat_f;
  wire [N_P*LANE_W-1:0] right_v, right_t, right_f, left_v, left_t, left_f;
  wire [N_P*64-1:0] smp_v, smp_t, smp_s, smp_f;
  wire [N_P*32-1:0] index;
  genvar n;
  generate
    for (n = 0; n < N_P; n = n + 1) begin : ring
      assign index[n*32 +: 32] = n;
      assign right_v[n*LANE_W +: LANE_W] = lat_v[((n + 1) % N_P)*LANE_W +: LANE_W];
      assign right_t[n*LANE_W +: LANE_W] = lat_t[((n + 1) % N_P)*LANE_W +: LANE_W];
      assign right_f[n*LANE_W +: LANE_W] = lat_f[((n + 1) % N_P)*LANE_W +: LANE_W];
      assign left_v[n*LANE_W +: LANE_W] = lat_v[((n + N_P - 1) % N_P)*LANE_W +: LANE_W];
      assign left_t[n*LANE_W +: LANE_W] = lat_t[((n + N_P - 1) % N_P)*LANE_W +: LANE_W];
      assign left_f[n*LANE_W +: LANE_W] = lat_f[((n + N_P - 1) % N_P)*LANE_W +: LANE_W];
    end
  endgenerate
  convolution_pipeline #(.N_P(N_P), .M(M), .V_MAX(V_MAX), .FOLDS(FOLDS), .ACC_W(ACC_W), .STAGE_W(STAGE_W),
    .VOXEL_W(VOXEL_W), .WEIGHT_W(WEIGHT_W), .WEIGHT_FRAC(WEIGHT_FRAC), .GUARD_W(GUARD_W), .PHASE_W(PHASE_W),
    .DDA_FRAC(DDA_FRAC), .DDA_W(DDA_W), .ROUND_NEAREST(ROUND_NEAREST), .SATURATE(SATURATE),
    .J_DELAY_CAP(J_DELAY_CAP), .K_DELAY_CAP(K_DELAY_CAP), .LEFT_FOLDING_CAP(LEFT_FOLDING_CAP),
    .TABLE_MODE(TABLE_MODE), .SIDE_BAND(SIDE_BAND)) pipe [N_P-1:0] (
    .clk_i(clk_i), .rst_ni(rst_ni), .frame_start_i(frame_start_i), .pipe_i(index),
    .reg_we_i(reg_we_i), .reg_addr_i(reg_addr_i), .reg_wdata_i(reg_wdata_i), .regs_i(regs),
    .voxel_i(bank_rdata_i),
    .from_right_v_i(right_v), .from_right_t_i(right_t), .from_right_f_i(right_f),
    .from_left_v_i(left_v), .from_left_t_i(left_t), .from_left_f_i(left_f),
    .lateral_v_o(lat_v), .lateral_t_o(lat_t), .lateral_f_o(lat_f),
    .sample_v_o(smp_v), .sample_t_o(smp_t), .sample_s_o(smp_s), .sample_f_o(smp_f));

  // ---- the deskew and the rendering pipelines
  wire last;
  deskew #(.N_P(N_P), .SLOT_W(SLOT_W), .RAY_W(RAY_W), .VOXEL_W(VOXEL_W)) deskew (
    .clk_i(clk_i), .rst_ni(rst_ni), .frame_start_i(frame_start_i), .fault_i(fault_r[7:0]),
    .sample_v_i(smp_v), .sample_t_i(smp_t), .sample_s_i(smp_s), .sample_f_i(smp_f),
    .smp_o(smp_o), .last_o(last));
  rendering_pipelines #(.N_P(N_P), .SLOT_W(SLOT_W), .RAY_W(RAY_W), .VOXEL_W(VOXEL_W), .LUT_INDEX_W(LUT_INDEX_W),
    .LUT_W(LUT_W), .ACC_A_W(ACC_A_W), .ACC_C_W(ACC_C_W), .BP_ADDR_W(BP_ADDR_W), .ROUND_NEAREST(ROUND_NEAREST),
    .COMPOSITE(TABLE_MODE == 0)) rendering (
    .clk_i(clk_i), .rst_ni(rst_ni), .frame_start_i(frame_start_i), .fault_i(fault_r[7:0]),
    .base_w_i(regs[`REG_BASE_W*64 +: 64]), .base_h_i(regs[`REG_BASE_H*64 +: 64]),
    .reg_we_i(reg_we_i), .reg_addr_i(reg_addr_i), .reg_wdata_i(reg_wdata_i),
    .smp_i(smp_o), .last_i(last), .bp_rreq_o(bp_rreq_o), .bp_rdata_i(bp_rdata_i), .bp_wreq_o(bp_wreq_o),
    .frame_done_o(frame_done_o));
endmodule
