// ppconv — the address generator (Fig. 9 "Address Gen", Fig. 3, equation 8): from frame_start_i
// it waits PREAMBLE cycles, then steps i by N_p, then j, then k over EXT_I x EXT_J x EXT_K voxels,
// sending each bank every cycle the word its pipeline reads. Voxel (x, y, z) of a volume stored
// with extents X_p, Y_p, Z_p lives in bank (x + y + z) mod N_p at word
// floor(m_s / N_p) + y X_p/N_p + z X_p Y_p/N_p, m_s = (x + y + z) mod X_p. In cycle g of a row,
// pipeline p reads the voxel at skew position g N_p + p of the row, which lies in bank p (or
// N_p - 1 - p mirrored). The word is formed by adds only: per pipeline the skew index m_s
// (mod X_p) and the i term step by N_p a cycle (and by the wrap constants where virtual i wraps
// round the row); the row term steps once a row and once a slice; the rotation moves by 1 a row
// and ADDR_JUMP a slice.
`include "ppconv_faults.vh"
module address_generator #(
  parameter integer N_P = 4,
  parameter integer BANK_ADDR_W = 16
) (
  input  wire            clk_i,
  input  wire            rst_ni,
  input  wire            frame_start_i,
  input  wire [7:0]      fault_i,
  input  wire            mirrored_i,
  input  wire [63:0]     ext_i_i, ext_j_i, ext_k_i, row_cycles_i, slice_cycles_i, preamble_i, skew_mod_i,
  input  wire [63:0]     addr_ci_i, addr_ci_wrap_i, addr_ms_wrap_i, addr_row_base_i, addr_slice_base_i,
  input  wire [63:0]     addr_slice_ci_i, addr_slice_ms_i, addr_jump_i, addr_vi0_i, addr_ci0_i, addr_ms0_i,
  input  wire [63:0]     addr_base0_i,
  output reg [N_P*32-1:0] bank_req_o  // per bank {valid, word}
);

  localparam integer LOG2_N_P = $clog2(N_P);

  function signed [31:0] addmod;  // x in [0, m), delta in (-m, m)
    input signed [31:0] x;
    input signed [31:0] delta;
    input signed [31:0] m;
    reg signed [31:0] y;
    begin
      y = x + delta;
      addmod = (y < 0) ? y + m : (y >= m) ? y - m : y;
    end
  endfunction

  // the frame's configuration (latched at frame start)
  reg               running_q, neg_q;
  reg signed [63:0] t_q, reads_q;
  reg signed [31:0] ext_i_q, ext_j_q, row_cycles_q, xp_q, ci_q, ci_step_q, ci_wrap_q, ms_step_q, ms_wrap_q;
  reg signed [31:0] row_base_q, slice_base_q, slice_ci_q, slice_ms_q, jump_q;
  // the stream: pipeline 0's terms at the row's first cycle, each pipeline's now
  reg signed [31:0] g_q, r_q;
  reg signed [31:0] vi0_q, ci0_q, ms0_q, base_q;
  reg signed [31:0] vi_q [0:N_P-1];
  reg signed [31:0] cip_q [0:N_P-1];
  reg signed [31:0] ms_q [0:N_P-1];

  // ---- at frame start: the configuration from the registers, and the first read's terms (the
  // skew fault: the rotation one step off)
  wire start = frame_start_i;
  wire signed [31:0] s_d = mirrored_i ? -32'sd1 : 32'sd1;
  wire signed [31:0] s_ext_i = ext_i_i[31:0], s_xp = skew_mod_i[31:0], s_ci = addr_ci_i[31:0];
  wire signed [31:0] s_ci_wrap = s_d * $signed(addr_ci_wrap_i[31:0]);
  wire signed [31:0] s_ms_wrap = s_d * $signed(addr_ms_wrap_i[31:0]);
  wire skew = fault_i == `FAULT_SKEW;
  wire s_wrap = $signed(addr_vi0_i[31:0]) == 0;
  wire signed [31:0] s_vi0 = !skew ? addr_vi0_i[31:0] : s_wrap ? s_ext_i - 1 : $signed(addr_vi0_i[31:0]) - 1;
  wire signed [31:0] s_ci0 = !skew ? addr_ci0_i[31:0]
                            : $signed(addr_ci0_i[31:0]) - s_d * s_ci + (s_wrap ? s_ci_wrap : 32'sd0);
  wire signed [31:0] s_ms0a = addmod(addr_ms0_i[31:0], -s_d, s_xp);
  wire signed [31:0] s_ms0 = !skew ? addr_ms0_i[31:0] : s_wrap ? addmod(s_ms0a, s_ms_wrap, s_xp) : s_ms0a;

  // ---- this cycle's view: the frame start's values in its cycle, else the registers
  wire               c_neg = start ? mirrored_i : neg_q;
  wire signed [31:0] d = c_neg ? -32'sd1 : 32'sd1;
  wire               c_running = start | running_q;
  wire signed [63:0] c_t = start ? -$signed(preamble_i) : t_q;
  wire signed [63:0] c_reads = start ? $signed(ext_k_i) * $signed(slice_cycles_i) : reads_q;
  wire signed [31:0] c_ext_i = start ? s_ext_i : ext_i_q;
  wire signed [31:0] c_ext_j = start ? ext_j_i[31:0] : ext_j_q;
  wire signed [31:0] c_row_cycles = start ? row_cycles_i[31:0] : row_cycles_q;
  wire signed [31:0] c_xp = start ? s_xp : xp_q;
  wire signed [31:0] c_ci = start ? s_ci : ci_q;
  wire signed [31:0] c_ci_step = start ? s_d * (s_ci <<< LOG2_N_P) : ci_step_q;
  wire signed [31:0] c_ci_wrap = start ? s_ci_wrap : ci_wrap_q;
  wire signed [31:0] c_ms_step = start ? s_d * N_P : ms_step_q;
  wire signed [31:0] c_ms_wrap = start ? s_ms_wrap : ms_wrap_q;
  wire signed [31:0] c_row_base = start ? addr_row_base_i[31:0] : row_base_q;
  wire signed [31:0] c_slice_base = start ? addr_slice_base_i[31:0] : slice_base_q;
  wire signed [31:0] c_slice_ci = start ? addr_slice_ci_i[31:0] : slice_ci_q;
  wire signed [31:0] c_slice_ms = start ? addr_slice_ms_i[31:0] : slice_ms_q;
  wire signed [31:0] c_jump = start ? addr_jump_i[31:0] : jump_q;
  wire signed [31:0] c_g = start ? 32'sd0 : g_q;
  wire signed [31:0] c_r = start ? 32'sd0 : r_q;
  wire signed [31:0] c_vi0 = start ? s_vi0 : vi0_q;
  wire signed [31:0] c_ci0 = start ? s_ci0 : ci0_q;
  wire signed [31:0] c_ms0 = start ? s_ms0 : ms0_q;
  wire signed [31:0] c_base = start ? addr_base0_i[31:0] : base_q;
  wire issue = c_running && c_t >= 0 && c_t < c_reads;

  // ---- this cycle's terms (at a row's first cycle from pipeline 0's: virtual i = vi0 + p), the
  // requests, and the terms of the next cycle
  reg signed [31:0] vi_w [0:N_P-1];
  reg signed [31:0] ci_w [0:N_P-1];
  reg signed [31:0] ms_w [0:N_P-1];
  reg signed [31:0] vi_n [0:N_P-1];
  reg signed [31:0] ci_n [0:N_P-1];
  reg signed [31:0] ms_n [0:N_P-1];
  reg signed [31:0] word;
  reg [N_P*32-1:0] req_w;
  integer p;
  always @* begin
    req_w = {N_P*32{1'b0}};
    for (p = 0; p < N_P; p = p + 1) begin
      if (c_g == 0) begin
        vi_w[p] = c_vi0 + p;
        ci_w[p] = c_ci0 + d * c_ci * p;
        ms_w[p] = addmod(c_ms0, d * p, c_xp);
        if (vi_w[p] >= c_ext_i) begin
          vi_w[p] = vi_w[p] - c_ext_i;
          ci_w[p] = ci_w[p] - c_ci_wrap;
          ms_w[p] = addmod(ms_w[p], -c_ms_wrap, c_xp);
        end
      end else begin
        vi_w[p] = vi_q[p];
        ci_w[p] = cip_q[p];
        ms_w[p] = ms_q[p];
      end
      word = (ms_w[p] >>> LOG2_N_P) + ci_w[p] + c_base;
      req_w[(c_neg ? N_P - 1 - p : p) * 32 +: 32] = 32'h8000_0000 | word;
      // one step along the row
      vi_n[p] = vi_w[p] + N_P;
      ci_n[p] = ci_w[p] + c_ci_step;
      ms_n[p] = addmod(ms_w[p], c_ms_step, c_xp);
      if (vi_n[p] >= c_ext_i) begin
        vi_n[p] = vi_n[p] - c_ext_i;
        ci_n[p] = ci_n[p] - c_ci_wrap;
        ms_n[p] = addmod(ms_n[p], -c_ms_wrap, c_xp);
      end
    end
  end

  // ---- after a row's last cycle: the next row's terms (new slice: the next slice's first row)
  reg signed [31:0] vi0_n, ci0_n, ms0_n, base_n;
  reg wrap_n, new_slice;
  always @* begin
    new_slice = c_r + 1 == c_ext_j;
    vi0_n = c_vi0; ci0_n = c_ci0; ms0_n = c_ms0; base_n = c_base;
    if (!new_slice) begin
      wrap_n = c_vi0 == 0;  // the rotation moves by one: pipeline 0's virtual i by -1
      vi0_n = wrap_n ? c_ext_i - 1 : c_vi0 - 1;
      ci0_n = c_ci0 - d * c_ci;
      base_n = c_base + c_row_base;
    end else begin
      vi0_n = c_vi0 - c_jump;
      wrap_n = vi0_n < 0;
      if (wrap_n) vi0_n = vi0_n + c_ext_i;
      ci0_n = c_ci0 + c_slice_ci;
      ms0_n = addmod(c_ms0, c_slice_ms, c_xp);
      base_n = c_base + c_slice_base;
    end
    if (wrap_n) begin
      ci0_n = ci0_n + c_ci_wrap;
      ms0_n = addmod(ms0_n, c_ms_wrap, c_xp);
    end
  end

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      running_q <= 1'b0;
      bank_req_o <= {N_P*32{1'b0}};
    end else begin
      if (start) begin
        running_q <= 1'b1;
        neg_q <= mirrored_i;
        ext_i_q <= c_ext_i;
        ext_j_q <= c_ext_j;
        row_cycles_q <= c_row_cycles;
        reads_q <= c_reads;
        xp_q <= c_xp;
        ci_q <= c_ci;
        ci_step_q <= c_ci_step;
        ci_wrap_q <= c_ci_wrap;
        ms_step_q <= c_ms_step;
        ms_wrap_q <= c_ms_wrap;
        row_base_q <= c_row_base;
        slice_base_q <= c_slice_base;
        slice_ci_q <= c_slice_ci;
        slice_ms_q <= c_slice_ms;
        jump_q <= c_jump;
        g_q <= c_g;
        r_q <= c_r;
        vi0_q <= c_vi0;
        ci0_q <= c_ci0;
        ms0_q <= c_ms0;
        base_q <= c_base;
        t_q <= c_t;
      end
      if (!issue) begin
        bank_req_o <= {N_P*32{1'b0}};  // the preamble and the drain: no reads
        if (c_running) t_q <= c_t + 1;
      end else begin
        bank_req_o <= req_w;
        for (p = 0; p < N_P; p = p + 1) begin
          vi_q[p] <= vi_n[p];
          cip_q[p] <= ci_n[p];
          ms_q[p] <= ms_n[p];
        end
        t_q <= c_t + 1;
        if (c_g + 1 == c_row_cycles) begin
          g_q <= 0;
          r_q <= new_slice ? 32'sd0 : c_r + 1;
          vi0_q <= vi0_n;
          ci0_q <= ci0_n;
          ms0_q <= ms0_n;
          base_q <= base_n;
        end else begin
          g_q <= c_g + 1;
        end
      end
    end
  end
endmodule
