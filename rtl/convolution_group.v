// ppconv — a 1D convolution group of one pipeline (the i, j or k group of Fig. 6(a) and Fig. 9):
// M multiply-add stages. Stage 0 starts the chain of the group's own element (after the folding
// delays on it); stage s >= 1 takes stage s - 1's register through the group's delay (none for i,
// the j-delay ROW_CYCLES for j, the k-delay SLICE_CYCLES for k) and adds its tap times its weight.
// Stage s's tap is the lateral input L_s (the element that came s pipelines over the ring, from
// chain_*_i[s - 1]) through the folding delays, or through the left-folding delay and then the
// folding delays when the tap crosses the row's wrap; the folding selector picks the copy aligned
// with the chain (Fig. 8(c)). The last stage rounds the sum and fits it to the stage register
// (the k-group: to the voxel range). The weights come from the weight ROM (Lagrange up to M = 3,
// the box for any M), computed at elaboration by the functions below from the weights' exact
// fractions. The group latches its frame's configuration at start_i.
`include "ppconv_element.vh"
`include "ppconv_faults.vh"
module convolution_group #(
  parameter integer AXIS = 0,          // 0 i, 1 j, 2 k
  parameter integer N_P = 4,
  parameter integer M = 3,
  parameter integer FOLDS = 1,         // A: folding delays per tap
  parameter integer ACC_W = 32,        // partial sums
  parameter integer STAGE_W = 14,
  parameter integer VOXEL_W = 8,
  parameter integer WEIGHT_W = 12,
  parameter integer WEIGHT_FRAC = 10,
  parameter integer GUARD_W = 4,
  parameter integer PHASE_W = 8,
  parameter integer ROUND_NEAREST = 1,
  parameter integer SATURATE = 1,
  parameter integer DELAY_CAP = 1,     // the j- or k-delay's capacity (unused for i)
  parameter integer LEFT_CAP = 1,      // the left-folding delay's capacity
  parameter integer TABLE_MODE = 0,    // Tables 1 and 2: weights TABLE_BASE^l, no masks, no rounding
  parameter integer TABLE_BASE = 128
) (
  input  wire            clk_i,
  input  wire            en_i,          // out of reset: the group steps
  input  wire            start_i,       // frame start: latch the configuration, clear the state
  input  wire [31:0]     pipe_i,        // this pipeline's bank n
  input  wire            mirrored_i,    // ORDER[0]
  input  wire [31:0]     ext_i_i,       // EXT_I: where the row wraps
  input  wire [31:0]     n_axis_i,      // N_I, N_J or N_K: taps outside [0, n) read 0
  input  wire [31:0]     k_phase_i,     // K_PHASE
  input  wire [31:0]     row_i,         // ROW_CYCLES
  input  wire [31:0]     slice_i,       // SLICE_CYCLES
  input  wire [7:0]      fault_i,       // FAULT
  input  wire [1:0]      weight_mode_i, // WEIGHT_MODE: 0 Lagrange, 1 box
  input  wire [63:0]     own_v_i, own_t_i, own_s_i, own_f_i,  // this cycle's own element
  input  wire [M*64-1:0] chain_v_i, chain_t_i, chain_f_i,     // L_1 .. L_M (the neighbour's last cycle)
  output wire [63:0]     out_v_o, out_t_o, out_s_o, out_f_o,  // the output register W{M-1}-c
  output wire [63:0]     next_v_o, next_t_o, next_s_o, next_f_o  // what it takes at this edge (the step)
);

  localparam integer PH = 1 << PHASE_W;
  localparam integer BELOW = (M - 1) / 2;
  localparam integer TAPV_W = TABLE_MODE ? 64 : (AXIS == 0 ? VOXEL_W + 1 : STAGE_W);  // a tap's value
  localparam integer SHIFT = AXIS == 0 ? WEIGHT_FRAC - GUARD_W : AXIS == 1 ? WEIGHT_FRAC : WEIGHT_FRAC + GUARD_W;
  localparam integer OWN_N = 2 * FOLDS;  // the own element's folding delays, with the folding+1 fault's spare

  // ---------------------------------------------------------------- the weight ROM
  function signed [63:0] box_w;  // 1/M each, the residual to tap 0
    input integer l;
    input integer trunc;
    reg signed [63:0] one, r;
    begin
      one = 64'sd1 <<< WEIGHT_FRAC;
      r = (trunc != 0) ? one / M : (2 * one + M) / (2 * M);
      box_w = r + ((l == 0) ? one - r * M : 64'sd0);
    end
  endfunction

  localparam integer ROM_N = (TABLE_MODE != 0 || M <= 3) ? 2 * PH * M : 1;
  localparam integer WV_W = TABLE_MODE ? 64 : WEIGHT_W;  // a weight's width
  // memories: no toggle coverage of their words (ROM, RAM contents)
  /*verilator coverage_off*/
  reg signed [WV_W-1:0] rom_q [0:ROM_N-1];    // [truncated][phase][tap]
  reg signed [WV_W-1:0] box_q [0:2*M-1];      // [truncated][tap]
  /*verilator coverage_on*/
  // (rom_image is a constant function, run at elaboration: no run-time coverage to count)
  /*verilator coverage_off*/
  // Lagrange of order M - 1 (M <= 3) at phase ph, tap l, rounded half up or truncated to W
  // fraction bits, the residual to the first tap of largest |n_l| so the M weights sum to 2^W (or
  // in the table mode TABLE_BASE^l): the whole ROM from one constant-function call
  // (no nested calls): yosys 0.23 spends on each constant-function call time that grows with the
  // calls made before it, so a call per word (2 * 2^PHASE_W * M of them) is quadratic.
  function [ROM_N*WV_W-1:0] rom_image;
    input integer unused_arg;
    integer fi, fl, ft, q, big, ex;
    reg signed [63:0] w, sum, t, two, num, n_q, n_big, r_q, r_l, abs_q, abs_big;
    begin
      rom_image = 0;
      ex = (M == 1) ? 0 : (M == 2) ? PHASE_W : 2 * PHASE_W + 3;
      if (ROM_N > 1)
        for (ft = 0; ft < 2; ft = ft + 1)
          for (fi = 0; fi < PH; fi = fi + 1)
            for (fl = 0; fl < M; fl = fl + 1) begin
              if (TABLE_MODE != 0) begin
                w = 64'sd1;
                for (q = 0; q < fl; q = q + 1) w = w * TABLE_BASE;
              end else begin
                t = 2 * fi - (64'sd1 <<< PHASE_W);
                two = 64'sd1 <<< (PHASE_W + 1);
                sum = 0; big = 0; r_l = 0; n_big = 0;
                for (q = 0; q < M; q = q + 1) begin
                  if (M == 1) n_q = 64'sd1;                                   // lag_n
                  else if (M == 2) n_q = (q == 0) ? (64'sd1 <<< PHASE_W) - fi : fi;
                  else n_q = (q == 0) ? t * (t - two) : (q == 1) ? 2 * ((64'sd1 <<< (2 * PHASE_W + 2)) - t * t) : t * (t + two);
                  num = n_q <<< WEIGHT_FRAC;                                  // lag_r
                  if (ex == 0) r_q = num;
                  else if (ft != 0) r_q = num >>> ex;
                  else r_q = (num + (64'sd1 <<< (ex - 1))) >>> ex;
                  sum = sum + r_q;                                            // lag_w
                  if (q == fl) r_l = r_q;
                  abs_q = (n_q < 0) ? -n_q : n_q;
                  abs_big = (n_big < 0) ? -n_big : n_big;
                  if (q == 0) n_big = n_q;
                  else if (abs_q > abs_big) begin big = q; n_big = n_q; end
                end
                w = r_l + ((fl == big) ? (64'sd1 <<< WEIGHT_FRAC) - sum : 64'sd0);
              end
              rom_image[((ft * PH + fi) * M + fl) * WV_W +: WV_W] = w[WV_W-1:0];
            end
    end
  endfunction
  /*verilator coverage_on*/
  localparam [ROM_N*WV_W-1:0] ROM_IMAGE = rom_image(0);
  integer ri, rl, rt;
  initial begin
    for (rt = 0; rt < 2; rt = rt + 1)
      for (rl = 0; rl < M; rl = rl + 1) begin
        box_q[rt * M + rl] = box_w(rl, rt);
        if (ROM_N > 1)
          for (ri = 0; ri < PH; ri = ri + 1)
            rom_q[(rt * PH + ri) * M + rl] = ROM_IMAGE[((rt * PH + ri) * M + rl) * WV_W +: WV_W];
      end
  end

  // ---------------------------------------------------------------- the frame's configuration
  reg         neg_q;        // mirrored: taps in reverse order along i and j
  reg [31:0]  n_axis_q, k_phase_q, own_len_q, left_len_q, period_q, ext_q, pos_q;
  reg         sat_q, swap_q, box_q_sel, trunc_q;
  wire [31:0] pos_w = mirrored_i ? N_P - 1 - pipe_i : pipe_i;  // the pipeline's place in the stream's row
  always @(posedge clk_i) begin
    if (start_i) begin
      neg_q <= mirrored_i;
      n_axis_q <= n_axis_i;
      k_phase_q <= k_phase_i;
      own_len_q <= (fault_i == `FAULT_FOLDING_LONG) ? 2 * FOLDS : (fault_i == `FAULT_FOLDING_SHORT) ? 0 : FOLDS;
      left_len_q <= row_i + ((fault_i == `FAULT_LEFT_FOLDING_LONG) ? 32'd1 : 32'd0)
                          - ((fault_i == `FAULT_LEFT_FOLDING_SHORT) ? 32'd1 : 32'd0);
      if (AXIS == 1)
        period_q <= row_i + ((fault_i == `FAULT_J_DELAY_LONG) ? 32'd1 : 32'd0) - ((fault_i == `FAULT_J_DELAY_SHORT) ? 32'd1 : 32'd0);
      else if (AXIS == 2)
        period_q <= slice_i + ((fault_i == `FAULT_K_DELAY_LONG) ? 32'd1 : 32'd0) - ((fault_i == `FAULT_K_DELAY_SHORT) ? 32'd1 : 32'd0);
      else
        period_q <= 32'd0;
      ext_q <= ext_i_i;
      pos_q <= pos_w;
      sat_q <= (SATURATE != 0) && (fault_i != `FAULT_SATURATION_OFF);
      swap_q <= fault_i == `FAULT_SELECTORS_SWAPPED;
      box_q_sel <= weight_mode_i == 2'd1;
      trunc_q <= fault_i == `FAULT_WEIGHTS_TRUNCATED;
    end
  end

  // ---------------------------------------------------------------- field helpers
  function signed [15:0] f_si;  input [63:0] t; f_si = t[63:48]; endfunction
  function signed [15:0] f_sj;  input [63:0] t; f_sj = t[47:32]; endfunction
  function signed [15:0] f_k;   input [63:0] s; f_k = s[63:48]; endfunction
  function signed [15:0] f_m;   input [63:0] s; f_m = s[47:32]; endfunction
  function [15:0] f_pi;  input [63:0] s; f_pi = s[31:16]; endfunction
  function [15:0] f_pj;  input [63:0] s; f_pj = s[15:0]; endfunction
  function [7:0]  f_ts;  input [63:0] f; f_ts = f[15:8]; endfunction
  function [7:0]  f_fl;  input [63:0] f; f_fl = f[7:0]; endfunction

  // The weight of tap l for a chain (its slot along the axis, its phase): 0 outside the volume.
  function signed [WV_W-1:0] weight;
    input signed [31:0] slot;
    input [15:0] phase;
    input integer l;
    reg signed [31:0] at;
    begin
      at = slot + l - BELOW;
      if (TABLE_MODE == 0 && (at < 0 || at >= $signed(n_axis_q))) weight = {WV_W{1'b0}};
      else if (TABLE_MODE == 0 && box_q_sel) weight = box_q[(trunc_q ? M : 0) + l];
      else weight = rom_q[((trunc_q ? PH : 0) + phase[PHASE_W-1:0]) * M + l];
    end
  endfunction

  // The last stage's output: R(sum, SHIFT), fitted to the stage register (or the voxel range).
  localparam signed [ACC_W-1:0] ROUND_HALF = (ROUND_NEAREST != 0 && SHIFT > 0) ? (64'sd1 <<< (SHIFT - 1)) : 64'sd0;
  function signed [ACC_W-1:0] fit;
    input signed [ACC_W-1:0] sum;
    reg signed [ACC_W-1:0] r;
    begin
      r = (sum + ROUND_HALF) >>> SHIFT;  // both signed: an arithmetic shift
      if (TABLE_MODE != 0) fit = sum;
      else if (AXIS == 2) fit = (r < 0) ? 0 : (r > (1 << VOXEL_W) - 1) ? (1 << VOXEL_W) - 1 : r;
      else if (sat_q) fit = (r > (1 <<< (STAGE_W - 1)) - 1) ? (1 <<< (STAGE_W - 1)) - 1
                           : (r < -(1 <<< (STAGE_W - 1))) ? -(1 <<< (STAGE_W - 1)) : r;
      else fit = $signed(r[STAGE_W-1:0]);
    end
  endfunction

  // The last stage's result did not fit: saturated (or wrapped, with saturation off) in the i- and
  // j-groups, clamped to the voxel range in the k-group (functional coverage only).
  function clipped;
    input signed [ACC_W-1:0] sum;
    reg signed [ACC_W-1:0] r;
    begin
      r = (sum + ROUND_HALF) >>> SHIFT;
      clipped = (TABLE_MODE == 0) && (fit(sum) != r);
    end
  endfunction

  // ---------------------------------------------------------------- the own element's folding delays
  wire [63:0] own_d_v, own_d_t, own_d_s, own_d_f;  // W0-D: the own element after its folding delays
  generate
    if (OWN_N > 0) begin : folding_delay
      reg [63:0] v_q [1:OWN_N];
      reg [63:0] t_q [1:OWN_N];
      reg [63:0] s_q [1:OWN_N];
      reg [63:0] f_q [1:OWN_N];
      integer x;
      always @(posedge clk_i) begin
        if (start_i) begin
          for (x = 1; x <= OWN_N; x = x + 1) begin
            v_q[x] <= 64'd0; t_q[x] <= 64'd0; s_q[x] <= 64'd0; f_q[x] <= `F_RESET;
          end
        end else if (en_i) begin
          v_q[1] <= own_v_i; t_q[1] <= own_t_i; s_q[1] <= own_s_i; f_q[1] <= own_f_i;
          for (x = 2; x <= OWN_N; x = x + 1) begin
            v_q[x] <= v_q[x-1]; t_q[x] <= t_q[x-1]; s_q[x] <= s_q[x-1]; f_q[x] <= f_q[x-1];
          end
        end
      end
      wire sel0 = own_len_q == 32'd0;
      wire [31:0] at = (own_len_q > OWN_N) ? OWN_N : own_len_q;
      assign own_d_v = sel0 ? own_v_i : v_q[at[$clog2(OWN_N+1)-1:0]];
      assign own_d_t = sel0 ? own_t_i : t_q[at[$clog2(OWN_N+1)-1:0]];
      assign own_d_s = sel0 ? own_s_i : s_q[at[$clog2(OWN_N+1)-1:0]];
      assign own_d_f = sel0 ? own_f_i : f_q[at[$clog2(OWN_N+1)-1:0]];
    end else begin : no_folding_delay
      assign own_d_v = own_v_i;
      assign own_d_t = own_t_i;
      assign own_d_s = own_s_i;
      assign own_d_f = own_f_i;
    end
  endgenerate
  wire [63:0] W0_D = own_d_v;  // (the paper's name, for the waves)

  // ---------------------------------------------------------------- the stage registers W{s}-c
  wire [M*64-1:0] p_v, p_t, p_s, p_f;  // stage s's register at [s*64 +: 64]

  // stage 0: the chain of the own element's slot
  reg [63:0] c0_t, c0_s, c0_f;
  reg signed [ACC_W-1:0] c0_v;
  reg [63:0] W0_c_v_q, W0_c_t_q, W0_c_s_q, W0_c_f_q;
  reg signed [16:0] sk0;
  reg [7:0] fl0;
  reg c0_clip;
  integer l0;
  always @* begin
    c0_t = own_d_t;
    c0_s = own_d_s;
    c0_f = own_d_f;
    fl0 = f_fl(own_d_f);
    sk0 = 17'sd0;
    l0 = 0;
    if (AXIS == 1) begin
      // the j-slot (and its slice) the shear block gave the own element's row; the chain's i-slot
      // comes from the tap of the slot's own slice, real row max(sj, 0): stage ts
      c0_s[63:48] = f_k(own_d_s) + ((fl0 & `F_JNEXT) != 0 ? 16'sd1 : 16'sd0);
      l0 = ((f_sj(own_d_t) > 0) ? f_sj(own_d_t) : 0) - f_sj(own_d_t) + BELOW;
      c0_f[15:8] = neg_q ? M - 1 - l0 : l0;
      c0_f[7:0] = (fl0 & ~(`F_JNEXT | `F_EJ)) | (((fl0 & `F_EJ) != 0 && (fl0 & `F_LIVE) != 0) ? `F_EJ : 8'd0);
    end else if (AXIS == 2) begin
      // the k-slot: the chain started on slice kk serves slice kk + below
      sk0 = $signed({own_d_s[63], own_d_s[63:48]}) + BELOW;
      c0_s[63:48] = sk0[15:0];
      c0_f[7:0] = (fl0 & ~`F_EK) | (((fl0 & `F_LIVE) != 0 && sk0 >= 0 && sk0 < $signed({1'b0, n_axis_q[15:0]})) ? `F_EK : 8'd0);
    end else begin
      c0_f[7:0] = (fl0 & ~`F_EI) | (((fl0 & `F_EI) != 0 && (fl0 & `F_LIVE) != 0) ? `F_EI : 8'd0);
    end
    c0_v = weight(AXIS == 0 ? f_si(c0_t) : AXIS == 1 ? f_sj(c0_t) : f_k(c0_s),
                  AXIS == 0 ? f_pi(c0_s) : AXIS == 1 ? f_pj(c0_s) : k_phase_q[15:0],
                  (neg_q && AXIS != 2) ? M - 1 : 0)
           * $signed(own_d_v[TAPV_W-1:0]);
    c0_clip = (M == 1) && clipped(c0_v);
    if (M == 1) c0_v = fit(c0_v);
  end
`ifdef VERILATOR
  // Functional coverage (Verilator --coverage-user, the coverage configurations; Icarus and yosys
  // do not see it): a live chain whose slot is disabled (outside the slots the frame computes, or
  // in the k-group outside the volume), and a one-tap stage's result that did not fit.
  wire [7:0] c0_enable = AXIS == 0 ? `F_EI : AXIS == 1 ? `F_EJ : `F_EK;
  cover_disabled_slot: cover property (@(posedge clk_i) en_i && !start_i && (c0_f[7:0] & `F_LIVE) != 0 && (c0_f[7:0] & c0_enable) == 0);
  cover_clipped: cover property (@(posedge clk_i) en_i && !start_i && c0_clip);
`endif
  always @(posedge clk_i) begin
    if (start_i) begin
      W0_c_v_q <= 64'd0; W0_c_t_q <= 64'd0; W0_c_s_q <= 64'd0; W0_c_f_q <= `F_RESET;
    end else if (en_i) begin
      W0_c_v_q <= $signed(c0_v);
      W0_c_t_q <= c0_t;
      W0_c_s_q <= c0_s;
      W0_c_f_q <= c0_f;
    end
  end
  assign p_v[0 +: 64] = W0_c_v_q;
  assign p_t[0 +: 64] = W0_c_t_q;
  assign p_s[0 +: 64] = W0_c_s_q;
  assign p_f[0 +: 64] = W0_c_f_q;

  genvar s;
  generate
    for (s = 1; s < M; s = s + 1) begin : stage
      // -- the chain arriving: stage s - 1's register, through the group's delay
      wire [63:0] c_v, c_t, c_s, c_f;
      if (AXIS == 0) begin : no_delay
        assign c_v = p_v[(s-1)*64 +: 64];
        assign c_t = p_t[(s-1)*64 +: 64];
        assign c_s = p_s[(s-1)*64 +: 64];
        assign c_f = p_f[(s-1)*64 +: 64];
      end else if (AXIS == 1) begin : j_delay  // the row period (Table 3: V/N_p)
        // one line for the element's four words (lanes v, t, s, f), one pointer
        delay_line #(.LANES(4), .WIDTH(64), .CAP(DELAY_CAP), .RESET({`F_RESET, 64'd0, 64'd0, 64'd0})) j_line (
          .clk_i(clk_i), .en_i(en_i), .start_i(start_i), .len_i(period_q),
          .in_i({p_f[(s-1)*64 +: 64], p_s[(s-1)*64 +: 64], p_t[(s-1)*64 +: 64], p_v[(s-1)*64 +: 64]}),
          .out_o({c_f, c_s, c_t, c_v}));
      end else begin : k_delay  // the slice period (Table 3: V^2/N_p)
        delay_line #(.LANES(4), .WIDTH(64), .CAP(DELAY_CAP), .RESET({`F_RESET, 64'd0, 64'd0, 64'd0})) k_line (
          .clk_i(clk_i), .en_i(en_i), .start_i(start_i), .len_i(period_q),
          .in_i({p_f[(s-1)*64 +: 64], p_s[(s-1)*64 +: 64], p_t[(s-1)*64 +: 64], p_v[(s-1)*64 +: 64]}),
          .out_o({c_f, c_s, c_t, c_v}));
      end

      // -- the tap: L_s through the folding delays, or the left-folding delay and then them
      wire [63:0] lat_v = chain_v_i[(s-1)*64 +: 64];
      wire [63:0] lat_t = chain_t_i[(s-1)*64 +: 64];
      wire [63:0] lat_f = chain_f_i[(s-1)*64 +: 64];
      wire [63:0] left_v, left_t, left_f;
      if (1) begin : left_folding_delay  // Table 3: V/N_p (a tap's three words: lanes v, t, f)
        delay_line #(.LANES(3), .WIDTH(64), .CAP(LEFT_CAP), .RESET({`F_RESET, 64'd0, 64'd0})) left_line (
          .clk_i(clk_i), .en_i(en_i), .start_i(start_i), .len_i(left_len_q),
          .in_i({lat_f, lat_t, lat_v}), .out_o({left_f, left_t, left_v}));
      end
      // fold(x) = L_s(t - x) and left(x) = (after the left-folding delay)(t - x), x = 0 .. A
      reg [63:0] fv_q [1:FOLDS], ft_q [1:FOLDS], ff_q [1:FOLDS];
      reg [63:0] lv_q [1:FOLDS], lt_q [1:FOLDS], lf_q [1:FOLDS];
      integer x;
      always @(posedge clk_i) begin
        if (start_i) begin
          for (x = 1; x <= FOLDS; x = x + 1) begin
            fv_q[x] <= 64'd0; ft_q[x] <= 64'd0; ff_q[x] <= `F_RESET;
            lv_q[x] <= 64'd0; lt_q[x] <= 64'd0; lf_q[x] <= `F_RESET;
          end
        end else if (en_i) begin
          for (x = 1; x <= FOLDS; x = x + 1) begin
            fv_q[x] <= (x == 1) ? lat_v : fv_q[x-1];
            ft_q[x] <= (x == 1) ? lat_t : ft_q[x-1];
            ff_q[x] <= (x == 1) ? lat_f : ff_q[x-1];
            lv_q[x] <= (x == 1) ? left_v : lv_q[x-1];
            lt_q[x] <= (x == 1) ? left_t : lt_q[x-1];
            lf_q[x] <= (x == 1) ? left_f : lf_q[x-1];
          end
        end
      end
      // the folding selector: A - f folding delays, f = (p + s) / N_p folds crossed; the
      // left-folded copy when the chain's element lies past the row's wrap (m + s >= EXT_I)
      wire [31:0] folds_crossed = (pos_q + s) / N_P;
      wire [31:0] xs = FOLDS - folds_crossed;
      wire folded = folds_crossed != 32'd0;
      wire past_wrap = $signed({{16{c_s[47]}}, c_s[47:32]}) >= $signed(ext_q - s);
      wire W_sel_left = (swap_q && (past_wrap || folded)) ? !past_wrap : past_wrap;
      wire [1:0] W_sel = W_sel_left ? 2'd2 : folded ? 2'd1 : 2'd0;  // 0 direct, 1 folded, 2 left-folded
      wire [63:0] tap_v = (xs == 32'd0) ? (W_sel_left ? left_v : lat_v) : (W_sel_left ? lv_q[xs] : fv_q[xs]);
      wire [63:0] tap_t = (xs == 32'd0) ? (W_sel_left ? left_t : lat_t) : (W_sel_left ? lt_q[xs] : ft_q[xs]);
      wire [63:0] tap_f = (xs == 32'd0) ? (W_sel_left ? left_f : lat_f) : (W_sel_left ? lf_q[xs] : ff_q[xs]);

      // -- the stage: the earlier groups' slot tags from the tap of the slot's own slice, then
      // the multiply-add
      reg [63:0] n_t, n_f;
      reg signed [ACC_W-1:0] n_v;
      reg n_clip;
      always @* begin
        n_t = c_t;
        n_f = c_f;
        if (AXIS == 1 && f_ts(c_f) == s) begin
          n_t[63:48] = tap_t[63:48];  // si
          n_t[31:16] = tap_t[31:16];  // u
          n_f[7:0] = (c_f[7:0] & ~`F_EI) | (tap_f[7:0] & `F_EI);
        end else if (AXIS == 2 && s == BELOW) begin
          n_t = tap_t;                // si, sj, u, w
          n_f[7:0] = (c_f[7:0] & ~(`F_EI | `F_EJ)) | (tap_f[7:0] & (`F_EI | `F_EJ));
        end
        n_v = $signed(c_v[ACC_W-1:0])
              + weight(AXIS == 0 ? f_si(c_t) : AXIS == 1 ? f_sj(c_t) : f_k(c_s),
                       AXIS == 0 ? f_pi(c_s) : AXIS == 1 ? f_pj(c_s) : k_phase_q[15:0],
                       (neg_q && AXIS != 2) ? M - 1 - s : s)
                * $signed(tap_v[TAPV_W-1:0]);
        n_clip = (s == M - 1) && clipped(n_v);
        if (s == M - 1) n_v = fit(n_v);
      end
`ifdef VERILATOR
      // Functional coverage (--coverage-user): the folding selector's choice for a live operand
      // (folded: from the folding delays; left-folded: across the row's wrap), and the last
      // stage's result that did not fit.
      wire tap_live = (tap_f[7:0] & `F_LIVE) != 0;
      if (AXIS != 2) begin : cover_folds
        cover_folded: cover property (@(posedge clk_i) en_i && !start_i && tap_live && W_sel == 2'd1);
        cover_left_folded: cover property (@(posedge clk_i) en_i && !start_i && tap_live && W_sel == 2'd2);
      end
      cover_clipped: cover property (@(posedge clk_i) en_i && !start_i && n_clip);
`endif
      reg [63:0] W_c_v_q, W_c_t_q, W_c_s_q, W_c_f_q;  // W{s}-c
      always @(posedge clk_i) begin
        if (start_i) begin
          W_c_v_q <= 64'd0; W_c_t_q <= 64'd0; W_c_s_q <= 64'd0; W_c_f_q <= `F_RESET;
        end else if (en_i) begin
          W_c_v_q <= $signed(n_v);
          W_c_t_q <= n_t;
          W_c_s_q <= c_s;
          W_c_f_q <= n_f;
        end
      end
      assign q_v[s*64 +: 64] = $signed(n_v);
      assign q_t[s*64 +: 64] = n_t;
      assign q_s[s*64 +: 64] = c_s;
      assign q_f[s*64 +: 64] = n_f;
      assign p_v[s*64 +: 64] = W_c_v_q;
      assign p_t[s*64 +: 64] = W_c_t_q;
      assign p_s[s*64 +: 64] = W_c_s_q;
      assign p_f[s*64 +: 64] = W_c_f_q;
    end
  endgenerate

  // the step's value of the output register (at frame start the register clears, the step's value
  // still leaves on the pipeline's sample port, as in the SystemC model)
  wire [M*64-1:0] q_v, q_t, q_s, q_f;
  assign q_v[0 +: 64] = $signed(c0_v);
  assign q_t[0 +: 64] = c0_t;
  assign q_s[0 +: 64] = c0_s;
  assign q_f[0 +: 64] = c0_f;
  assign next_v_o = q_v[(M-1)*64 +: 64];
  assign next_t_o = q_t[(M-1)*64 +: 64];
  assign next_s_o = q_s[(M-1)*64 +: 64];
  assign next_f_o = q_f[(M-1)*64 +: 64];

  assign out_v_o = p_v[(M-1)*64 +: 64];
  assign out_t_o = p_t[(M-1)*64 +: 64];
  assign out_s_o = p_s[(M-1)*64 +: 64];
  assign out_f_o = p_f[(M-1)*64 +: 64];
endmodule
