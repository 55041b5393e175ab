// ppconv — the rendering pipelines (Fig. 9): one per deskew lane. Each classifies its sample
// through the transfer-function table (the LUT, indexed by the sample's top LUT_INDEX_W bits,
// written through the register port at 0x20000 + 2 e + half) and composites it front to back into
// its ray's base-plane pixel, a read-modify-write of the external base-plane memory: the read
// request in the cycle the sample arrives, the data two edges later, the write in that cycle.
//   t = R((2^A - acc_a) alpha, L),  acc_a += t,  acc_c += R(t c, A + L - C),
// each accumulator saturating at 1.0; R adds half an LSB before the shift (round half up) or not.
`include "ppconv_faults.vh"
module rendering_pipelines #(
  parameter integer N_P = 4,
  parameter integer SLOT_W = 10,
  parameter integer RAY_W = 8,
  parameter integer VOXEL_W = 8,
  parameter integer LUT_INDEX_W = 8,
  parameter integer LUT_W = 12,
  parameter integer ACC_A_W = 17,
  parameter integer ACC_C_W = 17,
  parameter integer BP_ADDR_W = 16,
  parameter integer ROUND_NEAREST = 1,
  parameter integer COMPOSITE = 1      // 0 in table mode: the partial sums are identifiers, not samples
) (
  input  wire        clk_i,
  input  wire        rst_ni,
  input  wire        frame_start_i,
  input  wire [7:0]  fault_i,
  input  wire [63:0] base_w_i, base_h_i,
  input  wire        reg_we_i,
  input  wire [31:0] reg_addr_i,
  input  wire [63:0] reg_wdata_i,
  input  wire [N_P*(1+3*SLOT_W+2*RAY_W+VOXEL_W)-1:0] smp_i,
  input  wire        last_i,
  output reg  [N_P*32-1:0] bp_rreq_o,                            // {valid, address}
  input  wire [N_P*(ACC_A_W+3*ACC_C_W)-1:0] bp_rdata_i,          // {a, r, g, b}
  output reg  [N_P*(1+BP_ADDR_W+ACC_A_W+3*ACC_C_W)-1:0] bp_wreq_o, // {we, address, a, r, g, b}
  output reg         frame_done_o
);

  localparam integer SMP_W = 1 + 3 * SLOT_W + 2 * RAY_W + VOXEL_W;
  localparam integer ACC_W = ACC_A_W + 3 * ACC_C_W;
  localparam integer WR_W = 1 + BP_ADDR_W + ACC_W;
  localparam integer A = ACC_A_W - 1, C = ACC_C_W - 1, L = LUT_W;
  localparam integer N = A + L - C;  // the colour products' shift
  localparam integer E = LUT_W + 1;  // a LUT channel, unsigned Q1.L

  // ---- the transfer-function table
  // memories: no toggle coverage of their words (ROM, RAM contents)
  /*verilator coverage_off*/
  reg [E-1:0] lut_r_q [0:(1<<LUT_INDEX_W)-1];
  reg [E-1:0] lut_g_q [0:(1<<LUT_INDEX_W)-1];
  reg [E-1:0] lut_b_q [0:(1<<LUT_INDEX_W)-1];
  reg [E-1:0] lut_a_q [0:(1<<LUT_INDEX_W)-1];
  /*verilator coverage_on*/
  wire [31:0] lut_off = reg_addr_i - 32'h0002_0000;
  always @(posedge clk_i) begin
    if (rst_ni && reg_we_i && reg_addr_i >= 32'h0002_0000 && lut_off < 2 * (1 << LUT_INDEX_W)) begin
      if (!lut_off[0]) begin
        lut_r_q[lut_off[LUT_INDEX_W:1]] <= reg_wdata_i[E-1:0];
        lut_g_q[lut_off[LUT_INDEX_W:1]] <= reg_wdata_i[32 +: E];
      end else begin
        lut_b_q[lut_off[LUT_INDEX_W:1]] <= reg_wdata_i[E-1:0];
        lut_a_q[lut_off[LUT_INDEX_W:1]] <= reg_wdata_i[32 +: E];
      end
    end
  end

  function [63:0] rnd;  // R(x, n)
    input [63:0] x;
    input integer n;
    input nearest;
    begin
      rnd = (n <= 0) ? x : (x + (nearest ? (64'd1 << (n - 1)) : 64'd0)) >> n;
    end
  endfunction

  // ---- the frame's configuration
  reg nearest_q;
  reg [31:0] base_w_q, base_h_q;
  wire c_nearest = frame_start_i ? ((ROUND_NEAREST != 0) != (fault_i == `FAULT_COMPOSITING_ROUNDING)) : nearest_q;
  wire [31:0] c_base_w = frame_start_i ? base_w_i[31:0] : base_w_q;
  wire [31:0] c_base_h = frame_start_i ? base_h_i[31:0] : base_h_q;

  // ---- per lane: stage 1 (the read issued), stage 2 (the read in the memory)
  reg              s1_valid_q [0:N_P-1], s2_valid_q [0:N_P-1];
  reg [BP_ADDR_W-1:0] s1_addr_q [0:N_P-1], s2_addr_q [0:N_P-1];
  reg [E-1:0]      s1_r_q [0:N_P-1], s1_g_q [0:N_P-1], s1_b_q [0:N_P-1], s1_a_q [0:N_P-1];
  reg [E-1:0]      s2_r_q [0:N_P-1], s2_g_q [0:N_P-1], s2_b_q [0:N_P-1], s2_a_q [0:N_P-1];
  reg last1_q, last2_q;

  reg [N_P*WR_W-1:0] wr_w;
  reg [N_P*32-1:0] rreq_w;
  reg              a_valid [0:N_P-1];
  reg [BP_ADDR_W-1:0] a_addr [0:N_P-1];
  reg [63:0] oa, acc_a, acc_r, acc_g, acc_b, t, na, nr, ng, nb;
  reg [SMP_W-1:0] smp;
  reg [RAY_W-1:0] su, sw;
  reg [VOXEL_W-1:0] ss;
  reg [31:0] addr;
  integer n;
  always @* begin
    wr_w = {N_P*WR_W{1'b0}};
    rreq_w = {N_P*32{1'b0}};
    oa = 0; acc_a = 0; acc_r = 0; acc_g = 0; acc_b = 0; t = 0; na = 0; nr = 0; ng = 0; nb = 0;
    smp = {SMP_W{1'b0}}; su = 0; sw = 0; ss = 0; addr = 0;
    for (n = 0; n < N_P; n = n + 1) begin
      // the last stage: the accumulator read two edges ago is here; composite it and write it back
      if (s2_valid_q[n]) begin
        acc_a = bp_rdata_i[n*ACC_W + 3*ACC_C_W +: ACC_A_W];
        acc_r = bp_rdata_i[n*ACC_W + 2*ACC_C_W +: ACC_C_W];
        acc_g = bp_rdata_i[n*ACC_W + ACC_C_W +: ACC_C_W];
        acc_b = bp_rdata_i[n*ACC_W +: ACC_C_W];
        oa = 64'd1 << A;
        t = rnd((oa - acc_a) * s2_a_q[n], L, c_nearest);
        na = acc_a + t;
        if (na > oa) na = oa;
        nr = acc_r + rnd(t * s2_r_q[n], N, c_nearest);
        ng = acc_g + rnd(t * s2_g_q[n], N, c_nearest);
        nb = acc_b + rnd(t * s2_b_q[n], N, c_nearest);
        if (nr > (64'd1 << C)) nr = 64'd1 << C;
        if (ng > (64'd1 << C)) ng = 64'd1 << C;
        if (nb > (64'd1 << C)) nb = 64'd1 << C;
        wr_w[n*WR_W +: WR_W] = {1'b1, s2_addr_q[n], na[ACC_A_W-1:0], nr[ACC_C_W-1:0], ng[ACC_C_W-1:0], nb[ACC_C_W-1:0]};
      end
      // the first stage: classify this cycle's sample and ask for its ray's accumulator
      smp = smp_i[n*SMP_W +: SMP_W];
      su = smp[VOXEL_W + RAY_W +: RAY_W];
      sw = smp[VOXEL_W +: RAY_W];
      ss = smp[VOXEL_W-1:0];
      addr = sw * c_base_w + su;
      a_valid[n] = (COMPOSITE != 0) && smp[SMP_W-1] && su < c_base_w && sw < c_base_h;
      a_addr[n] = addr[BP_ADDR_W-1:0];
      rreq_w[n*32 +: 32] = a_valid[n] ? (32'h8000_0000 | addr) : 32'd0;
    end
  end

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      for (n = 0; n < N_P; n = n + 1) begin
        s1_valid_q[n] <= 1'b0;
        s2_valid_q[n] <= 1'b0;
      end
      bp_rreq_o <= {N_P*32{1'b0}};
      bp_wreq_o <= {N_P*WR_W{1'b0}};
      last1_q <= 1'b0;
      last2_q <= 1'b0;
      frame_done_o <= 1'b0;
    end else begin
      nearest_q <= c_nearest;
      base_w_q <= c_base_w;
      base_h_q <= c_base_h;
      bp_wreq_o <= wr_w;
      bp_rreq_o <= rreq_w;
      for (n = 0; n < N_P; n = n + 1) begin
        s2_valid_q[n] <= s1_valid_q[n];
        s2_addr_q[n] <= s1_addr_q[n];
        s2_r_q[n] <= s1_r_q[n];
        s2_g_q[n] <= s1_g_q[n];
        s2_b_q[n] <= s1_b_q[n];
        s2_a_q[n] <= s1_a_q[n];
        s1_valid_q[n] <= a_valid[n];
        s1_addr_q[n] <= a_addr[n];
        s1_r_q[n] <= lut_r_q[smp_i[n*SMP_W + VOXEL_W - LUT_INDEX_W +: LUT_INDEX_W]];
        s1_g_q[n] <= lut_g_q[smp_i[n*SMP_W + VOXEL_W - LUT_INDEX_W +: LUT_INDEX_W]];
        s1_b_q[n] <= lut_b_q[smp_i[n*SMP_W + VOXEL_W - LUT_INDEX_W +: LUT_INDEX_W]];
        s1_a_q[n] <= lut_a_q[smp_i[n*SMP_W + VOXEL_W - LUT_INDEX_W +: LUT_INDEX_W]];
      end
      frame_done_o <= last2_q;
      last2_q <= last1_q;
      last1_q <= last_i;
    end
  end
endmodule
