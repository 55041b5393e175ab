// ppconv — one convolution pipeline (sections 4.3-5.2): the i, j and k groups of M multiply-add
// stages each, fed by its own memory bank, talking only to its left and right neighbours on the
// ring (the lateral links carry voxels and partial results, Fig. 4 and Fig. 5), with the shear
// block that gives each voxel its resampling position. The direction selector takes the lateral
// input from the right neighbour, or from the left one for views traversed in reverse (ORDER).
// The group boundaries are registers: k takes j's output of the last cycle, j takes i's.
`include "ppconv_element.vh"
`include "ppconv_regs.vh"
module convolution_pipeline #(
  parameter integer N_P = 4,
  parameter integer M = 3,
  parameter integer V_MAX = 64,
  parameter integer FOLDS = 1,
  parameter integer ACC_W = 32,
  parameter integer STAGE_W = 14,
  parameter integer VOXEL_W = 8,
  parameter integer WEIGHT_W = 12,
  parameter integer WEIGHT_FRAC = 10,
  parameter integer GUARD_W = 4,
  parameter integer PHASE_W = 8,
  parameter integer DDA_FRAC = 16,
  parameter integer DDA_W = 32,
  parameter integer ROUND_NEAREST = 1,
  parameter integer SATURATE = 1,
  parameter integer J_DELAY_CAP = 16,
  parameter integer K_DELAY_CAP = 1024,
  parameter integer LEFT_FOLDING_CAP = 16,
  parameter integer TABLE_MODE = 0,
  parameter integer SIDE_BAND = 1
) (
  input  wire             clk_i,
  input  wire             rst_ni,
  input  wire             frame_start_i,
  input  wire [31:0]      pipe_i,         // which pipeline this is (bank n)
  input  wire             reg_we_i,
  input  wire [31:0]      reg_addr_i,
  input  wire [63:0]      reg_wdata_i,
  input  wire [34*64-1:0] regs_i,         // the scalar registers
  input  wire [VOXEL_W-1:0] voxel_i,      // from this pipeline's bank (the word asked the cycle before)
  input  wire [3*M*64-1:0] from_right_v_i, from_right_t_i, from_right_f_i,  // the ring neighbours'
  input  wire [3*M*64-1:0] from_left_v_i, from_left_t_i, from_left_f_i,     //   lateral links
  output reg  [3*M*64-1:0] lateral_v_o, lateral_t_o, lateral_f_o,           // group a's M taps at a*M
  output reg  [63:0]      sample_v_o, sample_t_o, sample_s_o, sample_f_o    // to the deskew
);

  wire en = rst_ni;
  wire start = frame_start_i && rst_ni;
  wire [63:0] fault_r = regs_i[`REG_FAULT*64 +: 64];
  wire [7:0] fault = fault_r[7:0];
  wire [63:0] order_r = regs_i[`REG_ORDER*64 +: 64];
  wire mirrored = order_r[0];

  // ---- the frame's first voxel arrives two edges after frame start (the address generator asks
  // at that edge, the bank answers at the next)
  reg running_q, reverse_q;
  reg [1:0] countdown_q;
  wire run = running_q || countdown_q == 2'd1;
  always @(posedge clk_i) begin
    if (!rst_ni) begin
      running_q <= 1'b0;
      countdown_q <= 2'd0;
    end else if (start) begin
      running_q <= 1'b0;
      countdown_q <= 2'd2;
      reverse_q <= mirrored;
    end else begin
      if (countdown_q != 2'd0) countdown_q <= countdown_q - 2'd1;
      if (countdown_q == 2'd1) running_q <= 1'b1;
    end
  end

  // ---- the shear block: this cycle's voxel with its resampling position
  wire [63:0] sh_t, sh_s, sh_f;
  wire sh_read;
  shear_dda #(.N_P(N_P), .M(M), .V_MAX(V_MAX), .PHASE_W(PHASE_W), .DDA_FRAC(DDA_FRAC), .DDA_W(DDA_W)) shear (
    .clk_i(clk_i), .en_i(en), .start_i(start), .step_i(run), .pipe_i(pipe_i),
    .reg_we_i(reg_we_i), .reg_addr_i(reg_addr_i), .reg_wdata_i(reg_wdata_i),
    .mirrored_i(mirrored), .fault_i(fault),
    .ext_i_i(regs_i[`REG_EXT_I*64 +: 64]), .ext_j_i(regs_i[`REG_EXT_J*64 +: 64]), .ext_k_i(regs_i[`REG_EXT_K*64 +: 64]),
    .n_k_i(regs_i[`REG_N_K*64 +: 64]), .slot_lo_i(regs_i[`REG_SLOT_LO*64 +: 64]),
    .slot_hi_i_i(regs_i[`REG_SLOT_HI_I*64 +: 64]), .slot_hi_j_i(regs_i[`REG_SLOT_HI_J*64 +: 64]),
    .row_cycles_i(regs_i[`REG_ROW_CYCLES*64 +: 64]), .slice_cycles_i(regs_i[`REG_SLICE_CYCLES*64 +: 64]),
    .start_k_i(regs_i[`REG_START_K*64 +: 64]), .start_row_i(regs_i[`REG_START_ROW*64 +: 64]),
    .start_rot_i(regs_i[`REG_START_ROT*64 +: 64]), .preamble_i(regs_i[`REG_PREAMBLE*64 +: 64]),
    .addr_jump_i(regs_i[`REG_ADDR_JUMP*64 +: 64]), .base_w_i(regs_i[`REG_BASE_W*64 +: 64]),
    .base_h_i(regs_i[`REG_BASE_H*64 +: 64]),
    .t_o(sh_t), .s_o(sh_s), .f_o(sh_f), .read_o(sh_read));
  wire [63:0] own_v = (run && sh_read) ? {{(64-VOXEL_W){1'b0}}, voxel_i} : 64'd0;
  wire [63:0] own_t = run ? sh_t : 64'd0;
  wire [63:0] own_s = run ? sh_s : 64'd0;
  wire [63:0] own_f = !run ? `F_RESET : (SIDE_BAND != 0) ? sh_f : {32'hFFFF_FFFF, sh_f[31:0]};

  // ---- the direction selector
  wire [3*M*64-1:0] in_v = reverse_q ? from_left_v_i : from_right_v_i;
  wire [3*M*64-1:0] in_t = reverse_q ? from_left_t_i : from_right_t_i;
  wire [3*M*64-1:0] in_f = reverse_q ? from_left_f_i : from_right_f_i;

  // ---- the three groups
  wire [63:0] i_v, i_t, i_s, i_f, j_v, j_t, j_s, j_f, k_v, k_t, k_s, k_f;
  wire [63:0] i_nv, i_nt, i_ns, i_nf, j_nv, j_nt, j_ns, j_nf, k_nv, k_nt, k_ns, k_nf;
  wire [63:0] n_i = regs_i[`REG_N_I*64 +: 64], n_j = regs_i[`REG_N_J*64 +: 64], n_k = regs_i[`REG_N_K*64 +: 64];
  wire [63:0] ext_i = regs_i[`REG_EXT_I*64 +: 64], kph = regs_i[`REG_K_PHASE*64 +: 64];
  wire [63:0] row = regs_i[`REG_ROW_CYCLES*64 +: 64], slice = regs_i[`REG_SLICE_CYCLES*64 +: 64];
  wire [63:0] wmode = regs_i[`REG_WEIGHT_MODE*64 +: 64];
  convolution_group #(.AXIS(0), .N_P(N_P), .M(M), .FOLDS(FOLDS), .ACC_W(ACC_W), .STAGE_W(STAGE_W), .VOXEL_W(VOXEL_W),
    .WEIGHT_W(WEIGHT_W), .WEIGHT_FRAC(WEIGHT_FRAC), .GUARD_W(GUARD_W), .PHASE_W(PHASE_W),
    .ROUND_NEAREST(ROUND_NEAREST), .SATURATE(SATURATE), .DELAY_CAP(1), .LEFT_CAP(LEFT_FOLDING_CAP),
    .TABLE_MODE(TABLE_MODE)) i_group (
    .clk_i(clk_i), .en_i(en), .start_i(start), .pipe_i(pipe_i), .mirrored_i(mirrored), .ext_i_i(ext_i[31:0]),
    .n_axis_i(n_i[31:0]), .k_phase_i(kph[31:0]), .row_i(row[31:0]), .slice_i(slice[31:0]), .fault_i(fault),
    .weight_mode_i(wmode[1:0]),
    .own_v_i(own_v), .own_t_i(own_t), .own_s_i(own_s), .own_f_i(own_f),
    .chain_v_i(in_v[0 +: M*64]), .chain_t_i(in_t[0 +: M*64]), .chain_f_i(in_f[0 +: M*64]),
    .out_v_o(i_v), .out_t_o(i_t), .out_s_o(i_s), .out_f_o(i_f),
    .next_v_o(i_nv), .next_t_o(i_nt), .next_s_o(i_ns), .next_f_o(i_nf));
  convolution_group #(.AXIS(1), .N_P(N_P), .M(M), .FOLDS(FOLDS), .ACC_W(ACC_W), .STAGE_W(STAGE_W), .VOXEL_W(VOXEL_W),
    .WEIGHT_W(WEIGHT_W), .WEIGHT_FRAC(WEIGHT_FRAC), .GUARD_W(GUARD_W), .PHASE_W(PHASE_W),
    .ROUND_NEAREST(ROUND_NEAREST), .SATURATE(SATURATE), .DELAY_CAP(J_DELAY_CAP), .LEFT_CAP(LEFT_FOLDING_CAP),
    .TABLE_MODE(TABLE_MODE)) j_group (
    .clk_i(clk_i), .en_i(en), .start_i(start), .pipe_i(pipe_i), .mirrored_i(mirrored), .ext_i_i(ext_i[31:0]),
    .n_axis_i(n_j[31:0]), .k_phase_i(kph[31:0]), .row_i(row[31:0]), .slice_i(slice[31:0]), .fault_i(fault),
    .weight_mode_i(wmode[1:0]),
    .own_v_i(i_v), .own_t_i(i_t), .own_s_i(i_s), .own_f_i(i_f),
    .chain_v_i(in_v[M*64 +: M*64]), .chain_t_i(in_t[M*64 +: M*64]), .chain_f_i(in_f[M*64 +: M*64]),
    .out_v_o(j_v), .out_t_o(j_t), .out_s_o(j_s), .out_f_o(j_f),
    .next_v_o(j_nv), .next_t_o(j_nt), .next_s_o(j_ns), .next_f_o(j_nf));
  convolution_group #(.AXIS(2), .N_P(N_P), .M(M), .FOLDS(FOLDS), .ACC_W(ACC_W), .STAGE_W(STAGE_W), .VOXEL_W(VOXEL_W),
    .WEIGHT_W(WEIGHT_W), .WEIGHT_FRAC(WEIGHT_FRAC), .GUARD_W(GUARD_W), .PHASE_W(PHASE_W),
    .ROUND_NEAREST(ROUND_NEAREST), .SATURATE(SATURATE), .DELAY_CAP(K_DELAY_CAP), .LEFT_CAP(LEFT_FOLDING_CAP),
    .TABLE_MODE(TABLE_MODE)) k_group (
    .clk_i(clk_i), .en_i(en), .start_i(start), .pipe_i(pipe_i), .mirrored_i(mirrored), .ext_i_i(ext_i[31:0]),
    .n_axis_i(n_k[31:0]), .k_phase_i(kph[31:0]), .row_i(row[31:0]), .slice_i(slice[31:0]), .fault_i(fault),
    .weight_mode_i(wmode[1:0]),
    .own_v_i(j_v), .own_t_i(j_t), .own_s_i(j_s), .own_f_i(j_f),
    .chain_v_i(in_v[2*M*64 +: M*64]), .chain_t_i(in_t[2*M*64 +: M*64]), .chain_f_i(in_f[2*M*64 +: M*64]),
    .out_v_o(k_v), .out_t_o(k_t), .out_s_o(k_s), .out_f_o(k_f),
    .next_v_o(k_nv), .next_t_o(k_nt), .next_s_o(k_ns), .next_f_o(k_nf));

  // ---- what this pipeline passes its left neighbour for the next cycle, per group: its own
  // element, then L_1 .. L_{M-1}
  reg [3*M*64-1:0] pub_v, pub_t, pub_f;
  integer a, e;
  always @* begin
    pub_v = {3*M*64{1'b0}};
    pub_t = {3*M*64{1'b0}};
    pub_f = {3*M*64{1'b0}};
    pub_v[0 +: 64] = own_v;        pub_t[0 +: 64] = own_t;        pub_f[0 +: 64] = own_f;
    pub_v[M*64 +: 64] = i_v;       pub_t[M*64 +: 64] = i_t;       pub_f[M*64 +: 64] = i_f;
    pub_v[2*M*64 +: 64] = j_v;     pub_t[2*M*64 +: 64] = j_t;     pub_f[2*M*64 +: 64] = j_f;
    for (a = 0; a < 3; a = a + 1)
      for (e = 1; e < M; e = e + 1) begin
        pub_v[(a*M + e)*64 +: 64] = in_v[(a*M + e - 1)*64 +: 64];
        pub_t[(a*M + e)*64 +: 64] = in_t[(a*M + e - 1)*64 +: 64];
        pub_f[(a*M + e)*64 +: 64] = in_f[(a*M + e - 1)*64 +: 64];
      end
  end

  integer x;
  initial begin
    lateral_v_o = {3*M*64{1'b0}};
    lateral_t_o = {3*M*64{1'b0}};
    for (x = 0; x < 3 * M; x = x + 1) lateral_f_o[x*64 +: 64] = `F_RESET;
    sample_v_o = 64'd0;
    sample_t_o = 64'd0;
    sample_s_o = 64'd0;
    sample_f_o = `F_RESET;
  end
  always @(posedge clk_i) begin
    if (en) begin
      lateral_v_o <= pub_v;
      lateral_t_o <= pub_t;
      lateral_f_o <= pub_f;
      sample_v_o <= k_nv;  // the k-group's output register as this edge sets it (cleared at frame
      sample_t_o <= k_nt;  // start, when the port still takes the step's value)
      sample_s_o <= k_ns;
      sample_f_o <= k_nf;
    end
  end
endmodule
