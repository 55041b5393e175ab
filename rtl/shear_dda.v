// ppconv — the shear block (section 5.2) of one convolution pipeline: it follows the stream
// (slice k, row r, cycle g in the row, the row's rotation rot) and gives the voxel the pipeline
// reads each cycle its resampling position: the i-slot of the chain it starts in the i-group and
// the j-slot of the chain its i-group result starts in the j-group, each with its base-plane ray,
// weight phase and enable flag (Fig. 7).
//
// The DDAs step by adds, in F-bit fixed point, from the per-slice registers T0 (the cell boundary
// of slot 0), D = 1/sigma(k) and A = sigma(k): along a row the i-DDA adds d N_p D a cycle; at each
// row it steps back by d D; a slot that wraps round the row (the ring of EXT_I slots, represented
// in [SLOT_LO, SLOT_LO + EXT_I)) moves by EXT_I D. At a slice's first row the DDAs load
// T0 + slot D (one multiply a slice). The j-DDA steps once a row.
//
// From a DDA value T: the ray u = ceil(T / 2^F), the remainder r = u 2^F - T, enabled iff r < D,
// the phase (r A) >> F truncated to its top P bits (clamped to 2^P - 1), or the cell centre
// 2^(P-1) when disabled. A slot is enabled when its DDA says so, it lies in [SLOT_LO, SLOT_HI]
// and its ray on the base plane.
//
// The block keeps its own copy of the per-slice table, written through the register port (the
// register map's 0x10000 + 4 k + field), so that each pipeline reads it without sharing a port.
`include "ppconv_element.vh"
`include "ppconv_faults.vh"
module shear_dda #(
  parameter integer N_P = 4,
  parameter integer M = 3,
  parameter integer V_MAX = 64,
  parameter integer PHASE_W = 8,
  parameter integer DDA_FRAC = 16,
  parameter integer DDA_W = 32
) (
  input  wire        clk_i,
  input  wire        en_i,       // out of reset
  input  wire        start_i,    // frame start: the stream's first position from the registers
  input  wire        step_i,     // the pipeline runs: this cycle's voxel takes the position, then one step
  input  wire [31:0] pipe_i,     // bank n
  // the register port (the slice table's copy)
  input  wire        reg_we_i,
  input  wire [31:0] reg_addr_i,
  input  wire [63:0] reg_wdata_i,
  // the frame registers
  input  wire        mirrored_i,
  input  wire [7:0]  fault_i,
  input  wire [63:0] ext_i_i, ext_j_i, ext_k_i, n_k_i, slot_lo_i, slot_hi_i_i, slot_hi_j_i,
  input  wire [63:0] row_cycles_i, slice_cycles_i, start_k_i, start_row_i, start_rot_i, preamble_i,
  input  wire [63:0] addr_jump_i, base_w_i, base_h_i,
  // this cycle's element (before the step)
  output wire [63:0] t_o,        // {si, sj, u, w}
  output wire [63:0] s_o,        // {k, m, pi, pj}
  output wire [63:0] f_o,        // {id, ts = 0, flags}
  output wire        read_o      // the voxel comes from a read (not the preamble or the drain)
);

  localparam integer BELOW = (M - 1) / 2;
  localparam integer ABOVE = M - 1 - BELOW;
  localparam integer LOG2_N_P = $clog2(N_P);

  // ---------------------------------------------------------------- the slice table's copy
  // memories: no toggle coverage of their words (ROM, RAM contents)
  /*verilator coverage_off*/
  reg signed [DDA_W-1:0] t0i_q [0:V_MAX-1];
  reg signed [DDA_W-1:0] t0j_q [0:V_MAX-1];
  reg signed [DDA_W-1:0] d_q   [0:V_MAX-1];
  reg signed [DDA_W-1:0] a_q   [0:V_MAX-1];
  /*verilator coverage_on*/
  wire [31:0] slice_off = reg_addr_i - 32'h0001_0000;
  always @(posedge clk_i) begin
    if (en_i && reg_we_i && reg_addr_i >= 32'h0001_0000 && slice_off < 4 * V_MAX) begin
      case (slice_off[1:0])
        2'd0: t0i_q[slice_off[31:2]] <= reg_wdata_i[DDA_W-1:0];
        2'd1: t0j_q[slice_off[31:2]] <= reg_wdata_i[DDA_W-1:0];
        2'd2: d_q[slice_off[31:2]] <= reg_wdata_i[DDA_W-1:0];
        default: a_q[slice_off[31:2]] <= reg_wdata_i[DDA_W-1:0];
      endcase
    end
  end
  function integer clamp_slice;  // [0, N_K)
    input signed [31:0] k;
    input [63:0] n_k;
    begin
      clamp_slice = (k < 0) ? 0 : (k >= $signed(n_k[31:0])) ? ((n_k[31:0] > 0) ? n_k[31:0] - 1 : 0) : k;
    end
  endfunction

  // ---------------------------------------------------------------- slot resolution
  function [DDA_W+17:0] resolve;  // {phase (16), enabled (1), ray (DDA_W + 1)}
    input signed [63:0] t;
    input signed [63:0] d;
    input signed [63:0] sigma;
    input round;
    reg signed [63:0] one, ray, rem, fr, ph;
    reg enabled;
    begin
      one = 64'sd1 <<< DDA_FRAC;
      ray = (t + one - 1) >>> DDA_FRAC;  // ceil(T / 2^F)
      rem = (ray <<< DDA_FRAC) - t;      // in [0, 2^F)
      enabled = rem < d;
      if (enabled) begin
        fr = (rem * sigma) >>> DDA_FRAC;     // the offset in the cell, voxel units, F fraction bits
        if (DDA_FRAC - PHASE_W <= 0) ph = fr;
        else if (round) ph = (fr + (64'sd1 <<< (DDA_FRAC - PHASE_W - 1))) >>> (DDA_FRAC - PHASE_W);
        else ph = fr >>> (DDA_FRAC - PHASE_W);
        if (ph > (64'sd1 <<< PHASE_W) - 1) ph = (64'sd1 <<< PHASE_W) - 1;
      end else begin
        ph = 64'sd1 <<< (PHASE_W - 1);
      end
      resolve = {ph[15:0], enabled, ray[DDA_W:0]};
    end
  endfunction

  // ---------------------------------------------------------------- the frame's configuration
  reg        neg_q, round_q, invert_q, dda_fault_q;
  reg signed [31:0] p_q, ext_i_q, ext_j_q, row_cycles_q, slot_lo_q, hi_i_q, hi_j_q, base_w_q, base_h_q;
  reg signed [63:0] reads_q;
  // ---------------------------------------------------------------- the stream
  reg signed [63:0] t_q;
  reg signed [31:0] k_q, r_q, g_q, rot_q;
  reg signed [31:0] si_q, si0_q, sj_q;
  reg signed [DDA_W-1:0] ti_q, ti0_q, di_q, ai_q, step_q, wrap_q, tj_q, dj_q, aj_q;
  reg jnext_q;
  reg signed [DDA_W:0] jray_q;
  reg [15:0] jphase_q;
  reg [7:0] row_flags_q;  // what the row's j-slot gives each element of the row: live, ej, jnext

  // ---------------------------------------------------------------- this cycle's element
  wire [DDA_W+17:0] ires = resolve(ti_q, di_q, ai_q, round_q);
  wire signed [DDA_W:0] iray = ires[DDA_W:0];
  wire ien = ires[DDA_W+1];
  wire [15:0] iphase = ires[DDA_W+17:DDA_W+2];
  wire ei = ((ien != invert_q) && si_q >= slot_lo_q && si_q <= hi_i_q && iray >= 0 && iray < base_w_q);
  assign read_o = t_q >= 0 && t_q < reads_q;
  wire [31:0] m_w = g_q * N_P + p_q;
  wire [63:0] id_w = t_q * N_P + p_q;
  assign t_o = {si_q[15:0], sj_q[15:0], iray[15:0], jray_q[15:0]};
  assign s_o = {k_q[15:0], m_w[15:0], iphase, jphase_q};
  assign f_o = {read_o ? id_w[31:0] : 32'hFFFF_FFFF, 24'd0,
                row_flags_q | (ei ? `F_EI : 8'd0) | ((t_q + 1 == reads_q) ? `F_LAST : 8'd0)};

  // ---------------------------------------------------------------- the step
  // the configuration this cycle's loads use: the registers at frame start, else the latched copy
  wire        c_neg = start_i ? mirrored_i : neg_q;
  wire [7:0]  fault_w = fault_i;
  wire        c_dda_fault = start_i ? (fault_w == `FAULT_DDA_INCREMENT) : dda_fault_q;
  wire signed [31:0] c_ext_i = start_i ? ext_i_i[31:0] : ext_i_q;
  wire signed [31:0] c_ext_j = start_i ? ext_j_i[31:0] : ext_j_q;
  wire signed [31:0] c_slot_lo = start_i ? slot_lo_i[31:0] : slot_lo_q;
  wire signed [31:0] c_p = start_i ? (mirrored_i ? N_P - 1 - pipe_i : pipe_i) : p_q;
  wire signed [31:0] c_d = c_neg ? -32'sd1 : 32'sd1;
  wire signed [31:0] c_hi_j = start_i ? slot_hi_j_i[31:0] : hi_j_q;
  wire signed [31:0] c_base_h = start_i ? base_h_i[31:0] : base_h_q;
  wire        c_round = start_i ? (fault_w == `FAULT_PHASE_ROUNDED) : round_q;

  // along the row
  reg signed [31:0] g_n, r_n, k_n, rot_n, si_n, si0_n, sj_n;
  reg signed [63:0] ti_n, ti0_n, di_n, ai_n, step_n, wrap_n, tj_n, dj_n, aj_n, dstep, vi, unw, sl;
  reg jnext_n, new_slice, new_row, nxt, reload;
  reg [DDA_W+17:0] jres;
  reg ej;
  integer ks, kj;
  always @* begin
    // defaults: hold
    g_n = g_q; r_n = r_q; k_n = k_q; rot_n = rot_q;
    si_n = si_q; si0_n = si0_q; ti_n = ti_q; ti0_n = ti0_q;
    di_n = di_q; ai_n = ai_q; step_n = step_q; wrap_n = wrap_q;
    sj_n = sj_q; tj_n = tj_q; dj_n = dj_q; aj_n = aj_q; jnext_n = jnext_q;
    new_slice = 1'b0; new_row = 1'b0; reload = 1'b0;
    dstep = 0; vi = 0; unw = 0; sl = 0; nxt = 1'b0; ks = 0; kj = 0;
    if (start_i) begin
      k_n = start_k_i[31:0]; r_n = start_row_i[31:0]; rot_n = start_rot_i[31:0]; g_n = 0;
      new_slice = 1'b1; new_row = 1'b1;
    end else if (g_q + 1 < row_cycles_q) begin
      g_n = g_q + 1;
      si_n = si_q + c_d * N_P;
      ti_n = ti_q + step_q;
      if (si_n < slot_lo_q) begin si_n = si_n + ext_i_q; ti_n = ti_n + wrap_q; end
      else if (si_n >= slot_lo_q + ext_i_q) begin si_n = si_n - ext_i_q; ti_n = ti_n - wrap_q; end
    end else begin
      g_n = 0;
      new_row = 1'b1;
      if (r_q + 1 == ext_j_q) begin
        r_n = 0;
        k_n = k_q + 1;
        rot_n = rot_q + $signed(addr_jump_i[31:0]);
        if (rot_n >= ext_i_q) rot_n = rot_n - ext_i_q;
        new_slice = 1'b1;
      end else begin
        r_n = r_q + 1;
        rot_n = (rot_q + 1 == ext_i_q) ? 0 : rot_q + 1;
        // the row's first cycle reads virtual i one lower: the chain's slot moves by -d
        si0_n = si0_q - c_d;
        ti0_n = ti0_q - c_d * (di_q + (dda_fault_q ? 1 : 0));
        if (si0_n < slot_lo_q) begin si0_n = si0_n + ext_i_q; ti0_n = ti0_n + wrap_q; end
        else if (si0_n >= slot_lo_q + ext_i_q) begin si0_n = si0_n - ext_i_q; ti0_n = ti0_n - wrap_q; end
        si_n = si0_n;
        ti_n = ti0_n;
      end
    end
    if (new_slice) begin
      // the DDAs at a slice's first row: T0 + slot D of this slice
      ks = clamp_slice(k_n, n_k_i);
      di_n = d_q[ks];
      ai_n = a_q[ks];
      dstep = di_n + (c_dda_fault ? 1 : 0);
      step_n = c_d * N_P * dstep;
      wrap_n = c_ext_i * dstep;
      vi = c_p - rot_n;
      if (vi < 0) vi = vi + c_ext_i;
      unw = (c_d > 0) ? vi + BELOW : c_ext_i - 1 - ABOVE - vi;
      sl = (unw < c_slot_lo) ? unw + c_ext_i : (unw >= c_slot_lo + c_ext_i) ? unw - c_ext_i : unw;
      si0_n = sl[31:0];
      ti0_n = t0i_q[ks] + sl * di_n;
      si_n = si0_n;
      ti_n = ti0_n;
      reload = 1'b1;
    end
    if (new_row) begin
      // the chain this row's i-group results start serves j-slot r + below (d > 0) or
      // EXT_J - 1 - above - r (d < 0) of this slice, or, represented in [SLOT_LO, SLOT_LO + EXT_J),
      // a slot of the next slice
      unw = (c_d > 0) ? r_n + BELOW : c_ext_j - 1 - ABOVE - r_n;
      sl = unw;
      nxt = 1'b0;
      if (sl >= c_slot_lo + c_ext_j) begin sl = sl - c_ext_j; nxt = 1'b1; end
      else if (sl < c_slot_lo) begin sl = sl + c_ext_j; nxt = 1'b1; end
      if (reload || nxt != jnext_q) begin
        kj = clamp_slice(k_n + (nxt ? 1 : 0), n_k_i);
        dj_n = d_q[kj];
        aj_n = a_q[kj];
        tj_n = t0j_q[kj] + sl * dj_n;
      end else begin
        tj_n = tj_q + c_d * (dj_q + (c_dda_fault ? 1 : 0));  // the next row's slot: one step of d
      end
      sj_n = sl[31:0];
      jnext_n = nxt;
    end
    jres = resolve(tj_n, dj_n, aj_n, c_round);
    // (c_slot_lo, not the port: a conditional with one unsigned operand compares unsigned, and the
    // border slots make SLOT_LO negative)
    ej = jres[DDA_W+1] && sj_n >= c_slot_lo && sj_n <= c_hi_j
         && $signed(jres[DDA_W:0]) >= 0 && $signed(jres[DDA_W:0]) < c_base_h;
  end

  always @(posedge clk_i) begin
    if (start_i) begin
      neg_q <= mirrored_i;
      p_q <= mirrored_i ? N_P - 1 - pipe_i : pipe_i;
      ext_i_q <= ext_i_i[31:0];
      ext_j_q <= ext_j_i[31:0];
      row_cycles_q <= row_cycles_i[31:0];
      slot_lo_q <= slot_lo_i[31:0];
      hi_i_q <= slot_hi_i_i[31:0];
      hi_j_q <= slot_hi_j_i[31:0];
      base_w_q <= base_w_i[31:0];
      base_h_q <= base_h_i[31:0];
      reads_q <= $signed(ext_k_i) * $signed(slice_cycles_i);
      round_q <= fault_w == `FAULT_PHASE_ROUNDED;
      invert_q <= fault_w == `FAULT_ENABLE_INVERTED;
      dda_fault_q <= fault_w == `FAULT_DDA_INCREMENT;
      t_q <= -$signed(preamble_i);
    end else if (en_i && step_i) begin
      t_q <= t_q + 1;
    end
    if (start_i || (en_i && step_i)) begin
      g_q <= g_n; r_q <= r_n; k_q <= k_n; rot_q <= rot_n;
      si_q <= si_n; si0_q <= si0_n; ti_q <= ti_n[DDA_W-1:0]; ti0_q <= ti0_n[DDA_W-1:0];
      di_q <= di_n[DDA_W-1:0]; ai_q <= ai_n[DDA_W-1:0]; step_q <= step_n[DDA_W-1:0]; wrap_q <= wrap_n[DDA_W-1:0];
      sj_q <= sj_n; tj_q <= tj_n[DDA_W-1:0]; dj_q <= dj_n[DDA_W-1:0]; aj_q <= aj_n[DDA_W-1:0];
      jnext_q <= jnext_n;
      if (start_i || new_row) begin
        jray_q <= jres[DDA_W:0];
        jphase_q <= jres[DDA_W+17:DDA_W+2];
        row_flags_q <= `F_LIVE | (ej ? `F_EJ : 8'd0) | (jnext_n ? `F_JNEXT : 8'd0);
      end
    end
  end
endmodule
