// ppconv — tb_core: runs the Verilog core (rtl/ppconv_core.v) under Icarus Verilog from a vector
// folder written by `ppconv vectors SCENE --out DIR` and checks its outputs bit for bit.
//
//   iverilog -g2012 -I rtl -s tb_core -P tb_core.N_P=2 ... -o sim testbench/icarus/tb_core.v rtl/*.v
//   vvp -n sim +vectors=DIR [+record[=FILE]]
//
// (scripts/icarus-vectors.sh DIR does both, with the parameters from DIR/params.txt.)
//
// The folder: params.txt (the core's parameters as -G options; checked against this elaboration),
// meta.txt (`cycles C`, `banks N`, `bank_words W`, `base_words B`), stimulus.hex (C lines of 100
// bits {rst_ni, reg_we_i, frame_start_i, 1'b0, reg_addr_i, reg_wdata_i}: the inputs at edge k),
// bank0.hex .. bank{N-1}.hex (W words each), expected.hex (C lines: {frame_done_o, bank_req_o,
// bp_rreq_o, bp_wreq_o, smp_o} right after edge k, zero-extended to whole hex digits).
//
// Around the core, the memories of the SystemC system (modules/memory_bank.cpp,
// modules/baseplane_memory.cpp), both registered, both outputs 0 at the start:
//   bank n: at each edge rdata lane n <= req[31] ? bank[n][req & 0x7fffffff] : 0;
//   base plane (B words of {a, r, g, b}, zero at the start): at each edge every lane's write
//     (lanes in order), then every lane's read, which sees the writes of the same edge.
// Accesses past W (a bank) or B (the base plane) read 0 and write nothing, as the SystemC
// memories do (they also report an error; here a warning line, counted at the end). Between
// frames the host of the SystemC system clears the base plane (testbench/levels/host.cpp, at the
// first register write of each frame): here, the first register write after any base-plane write
// clears it (all B words; the core is idle then, so only the contents matter).
//
// Stimulus line k is put on the inputs at the negedge before edge k (line 0 at time 0), expected
// line k is compared at the negedge after edge k. On the first difference: one line
//   MISMATCH cycle K port NAME lane L expected 0x.. got 0x..
// and $finish_and_return(1); at the end `PASS C cycles` and 0. An output bit that is X or Z is a
// difference even where the expected file has an x there. Errors in the folder (a missing file,
// short files, a parameter that differs from params.txt): `ERROR ...` and 2.
//
// +record (or +record=FILE): write the outputs to DIR/expected.hex (FILE) instead of comparing.
`timescale 1ns/1ps
module tb_core #(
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
  parameter integer WEIGHT_TABLE = 0,
  parameter integer TABLE_MODE = 0,
  parameter integer SIDE_BAND = 1,
  // the testbench's own: the memories' sizes (0: the largest the address widths allow); the
  // script passes meta.txt's bank_words and base_words, so that a large core costs no more memory
  // than its vectors need
  parameter integer BANK_WORDS = 0,
  parameter integer BASE_WORDS = 0,
  parameter real    PERIOD_NS = 8.0
);
  localparam integer BW = BANK_WORDS > 0 ? BANK_WORDS : (1 << BANK_ADDR_W);
  localparam integer BPW = BASE_WORDS > 0 ? BASE_WORDS : (1 << BP_ADDR_W);
  localparam integer ENT_W = ACC_A_W + 3 * ACC_C_W;           // a base-plane word {a, r, g, b}
  localparam integer WR_W = 1 + BP_ADDR_W + ENT_W;            // a write request {we, addr, a, r, g, b}
  localparam integer SMP_W = 1 + 3 * SLOT_W + 2 * RAY_W + VOXEL_W;
  // the expected line: {frame_done_o, bank_req_o, bp_rreq_o, bp_wreq_o, smp_o}
  localparam integer SMP_LO = 0;
  localparam integer WR_LO = SMP_LO + N_P * SMP_W;
  localparam integer RR_LO = WR_LO + N_P * WR_W;
  localparam integer BR_LO = RR_LO + N_P * 32;
  localparam integer FD_LO = BR_LO + N_P * 32;
  localparam integer OUT_W = FD_LO + 1;
  localparam integer OUT_HEX = (OUT_W + 3) / 4;
  localparam integer OUT_PAD = 4 * OUT_HEX;
  localparam integer MAX_LANE = (WR_W > SMP_W ? (WR_W > 32 ? WR_W : 32) : (SMP_W > 32 ? SMP_W : 32));

  // ---- the core
  reg clk = 1'b0;
  reg rst_ni = 1'b0, reg_we_i = 1'b0, frame_start_i = 1'b0;
  reg [31:0] reg_addr_i = 32'd0;
  reg [63:0] reg_wdata_i = 64'd0;
  wire frame_done_o;
  wire [N_P*32-1:0] bank_req_o, bp_rreq_o;
  reg  [N_P*VOXEL_W-1:0] bank_rdata_i = {N_P*VOXEL_W{1'b0}};
  reg  [N_P*ENT_W-1:0] bp_rdata_i = {N_P*ENT_W{1'b0}};
  wire [N_P*WR_W-1:0] bp_wreq_o;
  wire [N_P*SMP_W-1:0] smp_o;

  ppconv_core #(
    .N_P(N_P), .LOG2_N_P(LOG2_N_P), .M(M), .V_MAX(V_MAX), .BASE_MAX(BASE_MAX), .VOXEL_W(VOXEL_W),
    .WEIGHT_W(WEIGHT_W), .WEIGHT_FRAC(WEIGHT_FRAC), .PHASE_W(PHASE_W), .GUARD_W(GUARD_W), .STAGE_W(STAGE_W),
    .DDA_FRAC(DDA_FRAC), .DDA_W(DDA_W), .SLOT_W(SLOT_W), .RAY_W(RAY_W), .LUT_INDEX_W(LUT_INDEX_W), .LUT_W(LUT_W),
    .ACC_A_W(ACC_A_W), .ACC_C_W(ACC_C_W), .BANK_ADDR_W(BANK_ADDR_W), .BP_ADDR_W(BP_ADDR_W), .FOLDS(FOLDS),
    .J_DELAY_CAP(J_DELAY_CAP), .K_DELAY_CAP(K_DELAY_CAP), .LEFT_FOLDING_CAP(LEFT_FOLDING_CAP),
    .ROUND_NEAREST(ROUND_NEAREST), .SATURATE(SATURATE), .WEIGHT_TABLE(WEIGHT_TABLE), .TABLE_MODE(TABLE_MODE),
    .SIDE_BAND(SIDE_BAND)
  ) dut (
    .clk_i(clk), .rst_ni(rst_ni), .reg_we_i(reg_we_i), .reg_addr_i(reg_addr_i), .reg_wdata_i(reg_wdata_i),
    .frame_start_i(frame_start_i), .frame_done_o(frame_done_o),
    .bank_req_o(bank_req_o), .bank_rdata_i(bank_rdata_i),
    .bp_rreq_o(bp_rreq_o), .bp_rdata_i(bp_rdata_i), .bp_wreq_o(bp_wreq_o), .smp_o(smp_o));

  // ---- the folder
  reg [8*1024-1:0] dir, fname, rec_name;
  integer cycles = -1, banks = -1, bank_words = -1, base_words = -1;
  integer recording = 0;
  integer bad_bank = 0, bad_bp = 0, bad_x = 0, bp_clears = 0;

  task fail_setup(input [8*64-1:0] what, input [8*1024-1:0] file);
    begin
      $display("ERROR %0s %0s", what, file);
      $finish_and_return(2);
    end
  endtask

  // ---- the voxel banks: bank n's word w at bank_mem[n * BW + w]
  // Before the first edge the core's registers are X (its reset is synchronous) where the SystemC
  // core's signals are 0: the memories take the requests they see at the first edge as 0. A request
  // with an X or Z bit at a later edge returns X (and a warning): it shows in the outputs anyway.
  integer edges = 0;  // the edges the testbench has completed (the driver counts them)
  reg [VOXEL_W-1:0] bank_mem [0:N_P*BW-1];
  integer bn;
  reg [31:0] req;
  always @(posedge clk)
    for (bn = 0; bn < N_P; bn = bn + 1) begin
      req = bank_req_o[bn*32 +: 32];
      if (edges == 0 && ^req === 1'bx) req = 32'd0;
      if (^req === 1'bx) begin
        if (bad_x < 10) $display("WARNING edge %0d bank %0d: request %h has X or Z bits; reads X", edges, bn, req);
        bad_x = bad_x + 1;
        bank_rdata_i[bn*VOXEL_W +: VOXEL_W] <= {VOXEL_W{1'bx}};
      end else if (!req[31]) bank_rdata_i[bn*VOXEL_W +: VOXEL_W] <= {VOXEL_W{1'b0}};
      else if (req[30:0] < bank_words) bank_rdata_i[bn*VOXEL_W +: VOXEL_W] <= bank_mem[bn*BW + req[30:0]];
      else begin
        if (bad_bank < 10)
          $display("WARNING edge %0d bank %0d: a read past the bank's %0d words (word %0d); reads 0",
                   edges, bn, bank_words, req[30:0]);
        bad_bank = bad_bank + 1;
        bank_rdata_i[bn*VOXEL_W +: VOXEL_W] <= {VOXEL_W{1'b0}};
      end
    end

  // ---- the base-plane memory: the writes of an edge, then its reads (which see them)
  reg [ENT_W-1:0] bp_mem [0:BPW-1];
  reg bp_dirty = 1'b0;
  integer pn, pw;
  reg [WR_W-1:0] wr;
  reg [BP_ADDR_W-1:0] waddr;
  reg [31:0] rreq;
  initial for (pw = 0; pw < BPW; pw = pw + 1) bp_mem[pw] = {ENT_W{1'b0}};
  always @(posedge clk) begin
    // the host's clear before each frame after the first (see the header)
    if (rst_ni && reg_we_i && bp_dirty) begin
      for (pw = 0; pw < BPW; pw = pw + 1) bp_mem[pw] = {ENT_W{1'b0}};
      bp_dirty = 1'b0;
      bp_clears = bp_clears + 1;
    end
    for (pn = 0; pn < N_P; pn = pn + 1) begin
      wr = bp_wreq_o[pn*WR_W +: WR_W];
      if (edges == 0 && ^wr === 1'bx) wr = {WR_W{1'b0}};
      waddr = wr[ENT_W +: BP_ADDR_W];
      if (wr[WR_W-1] === 1'b1 && ^waddr !== 1'bx) begin
        if (waddr < base_words) begin
          bp_mem[waddr] = wr[ENT_W-1:0];
          bp_dirty = 1'b1;
        end else begin
          if (bad_bp < 10)
            $display("WARNING edge %0d base plane lane %0d: a write past its %0d words (address %0d); dropped",
                     edges, pn, base_words, waddr);
          bad_bp = bad_bp + 1;
        end
      end else if (wr[WR_W-1] !== 1'b0) begin
        if (bad_x < 10) $display("WARNING edge %0d base plane lane %0d: write request with X or Z in we or address; dropped", edges, pn);
        bad_x = bad_x + 1;
      end
    end
    for (pn = 0; pn < N_P; pn = pn + 1) begin
      rreq = bp_rreq_o[pn*32 +: 32];
      if (edges == 0 && ^rreq === 1'bx) rreq = 32'd0;
      if (^rreq === 1'bx) begin
        if (bad_x < 10) $display("WARNING edge %0d base plane lane %0d: read request %h has X or Z bits; reads X", edges, pn, rreq);
        bad_x = bad_x + 1;
        bp_rdata_i[pn*ENT_W +: ENT_W] <= {ENT_W{1'bx}};
      end else if (!rreq[31]) bp_rdata_i[pn*ENT_W +: ENT_W] <= {ENT_W{1'b0}};
      else if (rreq[30:0] < base_words) bp_rdata_i[pn*ENT_W +: ENT_W] <= bp_mem[rreq[30:0]];
      else begin
        if (bad_bp < 10)
          $display("WARNING edge %0d base plane lane %0d: a read past its %0d words (address %0d); reads 0",
                   edges, pn, base_words, rreq[30:0]);
        bad_bp = bad_bp + 1;
        bp_rdata_i[pn*ENT_W +: ENT_W] <= {ENT_W{1'b0}};
      end
    end
  end

  // ---- params.txt: each -GNAME=value must be this elaboration's value
  task param_value(input [8*32-1:0] name, output integer value, output integer known);
    begin
      known = 1;
      case (name)
        "N_P": value = N_P;
        "LOG2_N_P": value = LOG2_N_P;
        "M": value = M;
        "V_MAX": value = V_MAX;
        "BASE_MAX": value = BASE_MAX;
        "VOXEL_W": value = VOXEL_W;
        "WEIGHT_W": value = WEIGHT_W;
        "WEIGHT_FRAC": value = WEIGHT_FRAC;
        "PHASE_W": value = PHASE_W;
        "GUARD_W": value = GUARD_W;
        "STAGE_W": value = STAGE_W;
        "DDA_FRAC": value = DDA_FRAC;
        "DDA_W": value = DDA_W;
        "SLOT_W": value = SLOT_W;
        "RAY_W": value = RAY_W;
        "LUT_INDEX_W": value = LUT_INDEX_W;
        "LUT_W": value = LUT_W;
        "ACC_A_W": value = ACC_A_W;
        "ACC_C_W": value = ACC_C_W;
        "BANK_ADDR_W": value = BANK_ADDR_W;
        "BP_ADDR_W": value = BP_ADDR_W;
        "FOLDS": value = FOLDS;
        "J_DELAY_CAP": value = J_DELAY_CAP;
        "K_DELAY_CAP": value = K_DELAY_CAP;
        "LEFT_FOLDING_CAP": value = LEFT_FOLDING_CAP;
        "ROUND_NEAREST": value = ROUND_NEAREST;
        "SATURATE": value = SATURATE;
        "WEIGHT_TABLE": value = WEIGHT_TABLE;
        "TABLE_MODE": value = TABLE_MODE;
        "SIDE_BAND": value = SIDE_BAND;
        default: begin value = 0; known = 0; end
      endcase
    end
  endtask

  task check_params;
    integer fd, r, i, state, val, neg, have, known, n_checked;
    reg [8*256-1:0] tok;
    reg [8*32-1:0] name;
    reg [7:0] ch;
    begin
      $sformat(fname, "%0s/params.txt", dir);
      fd = $fopen(fname, "r");
      if (fd == 0) fail_setup("cannot open", fname);
      n_checked = 0;
      r = $fscanf(fd, "%s", tok);
      while (r == 1) begin
        // tok = "-GNAME=value", right-justified; state 0: '-', 1: 'G', 2: the name, 3: the value
        state = 0; name = 0; val = 0; neg = 0;
        for (i = 255; i >= 0; i = i - 1) begin
          ch = tok[i*8 +: 8];
          if (ch != 8'd0) begin
            case (state)
              0: state = (ch == "-") ? 1 : 9;
              1: state = (ch == "G") ? 2 : 9;
              2: if (ch == "=") state = 3; else name = {name[8*31-1:0], ch};
              3: if (ch == "-" && val == 0) neg = 1;
                 else if (ch >= "0" && ch <= "9") val = val * 10 + (ch - "0");
                 else state = 9;
              default: ;
            endcase
          end
        end
        if (state != 3) begin
          $display("ERROR %0s: '%0s' is not -GNAME=value", fname, tok);
          $finish_and_return(2);
        end
        if (neg) val = -val;
        param_value(name, have, known);
        if (!known) begin
          $display("ERROR %0s: %0s is not a parameter of ppconv_core", fname, name);
          $finish_and_return(2);
        end
        if (have != val) begin
          $display("ERROR %0s: %0s=%0d but the testbench is elaborated with %0s=%0d (pass the parameters: scripts/icarus-vectors.sh)",
                   fname, name, val, name, have);
          $finish_and_return(2);
        end
        n_checked = n_checked + 1;
        r = $fscanf(fd, "%s", tok);
      end
      $fclose(fd);
      if (n_checked == 0) fail_setup("no parameters in", fname);
    end
  endtask

  task read_meta;
    integer fd, r, v;
    reg [8*64-1:0] key;
    reg [8*256-1:0] val;
    begin
      $sformat(fname, "%0s/meta.txt", dir);
      fd = $fopen(fname, "r");
      if (fd == 0) fail_setup("cannot open", fname);
      // key value lines; the values of the keys read here are integers, others (scene, ...) any word
      r = $fscanf(fd, "%s %s", key, val);
      while (r == 2) begin
        if (key == "cycles" || key == "banks" || key == "bank_words" || key == "base_words") begin
          if ($sscanf(val, "%d", v) != 1) begin
            $display("ERROR %0s: %0s '%0s' is not an integer", fname, key, val);
            $finish_and_return(2);
          end
          if (key == "cycles") cycles = v;
          else if (key == "banks") banks = v;
          else if (key == "bank_words") bank_words = v;
          else base_words = v;
        end
        r = $fscanf(fd, "%s %s", key, val);
      end
      $fclose(fd);
      if (cycles < 0 || banks < 0 || bank_words < 0 || base_words < 0)
        fail_setup("missing one of the keys cycles, banks, bank_words, base_words in", fname);
      if (banks != N_P) begin
        $display("ERROR %0s: banks %0d but N_P=%0d", fname, banks, N_P);
        $finish_and_return(2);
      end
      if (bank_words > BW) begin
        $display("ERROR %0s: bank_words %0d exceeds the testbench's %0d (BANK_WORDS / 2^BANK_ADDR_W)", fname, bank_words, BW);
        $finish_and_return(2);
      end
      if (base_words > BPW) begin
        $display("ERROR %0s: base_words %0d exceeds the testbench's %0d (BASE_WORDS / 2^BP_ADDR_W)", fname, base_words, BPW);
        $finish_and_return(2);
      end
    end
  endtask

  task load_banks;
    integer n, fd;
    begin
      for (n = 0; n < N_P; n = n + 1) begin
        $sformat(fname, "%0s/bank%0d.hex", dir, n);
        fd = $fopen(fname, "r");
        if (fd == 0) fail_setup("cannot open", fname);
        $fclose(fd);
        if (bank_words > 0) $readmemh(fname, bank_mem, n * BW, n * BW + bank_words - 1);
      end
    end
  endtask

  // ---- the run
  integer stim_fd, exp_fd, k, r, lane, lw;
  reg [99:0] stim;
  reg [OUT_PAD-1:0] got, expct;
  reg [MAX_LANE-1:0] g, e;
  reg [8*16-1:0] port;
  reg found;

  task apply_stimulus(input integer line);
    begin
      r = $fscanf(stim_fd, "%h", stim);
      if (r != 1) begin
        $display("ERROR %0s/stimulus.hex: line %0d missing or not hex (meta.txt says %0d cycles)", dir, line + 1, cycles);
        $finish_and_return(2);
      end
      rst_ni = stim[99];
      reg_we_i = stim[98];
      frame_start_i = stim[97];
      reg_addr_i = stim[95:64];
      reg_wdata_i = stim[63:0];
    end
  endtask

  // finds the first lane that differs, in the order of the concatenation (top first), lanes upwards
  task check_lane(input [8*16-1:0] name, input integer l, input integer lo, input integer w);
    begin
      if (!found) begin
        g = {MAX_LANE{1'b0}}; e = {MAX_LANE{1'b0}};
        for (lw = 0; lw < w; lw = lw + 1) begin
          g[lw] = got[lo + l*w + lw];
          e[lw] = expct[lo + l*w + lw];
        end
        if (g !== e || ^g === 1'bx) begin found = 1; port = name; lane = l; end
      end
    end
  endtask

  task report_mismatch(input integer cycle);
    integer l;
    begin
      found = 0;
      check_lane("frame_done_o", 0, FD_LO, 1);
      for (l = 0; l < N_P; l = l + 1) check_lane("bank_req_o", l, BR_LO, 32);
      for (l = 0; l < N_P; l = l + 1) check_lane("bp_rreq_o", l, RR_LO, 32);
      for (l = 0; l < N_P; l = l + 1) check_lane("bp_wreq_o", l, WR_LO, WR_W);
      for (l = 0; l < N_P; l = l + 1) check_lane("smp_o", l, SMP_LO, SMP_W);
      if (!found) begin  // only the zero padding above frame_done_o differs
        port = "padding"; lane = 0;
        e = expct >> OUT_W; g = got >> OUT_W;
      end
      $display("MISMATCH cycle %0d port %0s lane %0d expected 0x%0h got 0x%0h", cycle, port, lane, e, g);
    end
  endtask

  initial begin
    if (!$value$plusargs("vectors=%s", dir)) begin
      $display("ERROR no vector folder: vvp ... +vectors=DIR");
      $finish_and_return(2);
    end
    check_params;
    read_meta;
    load_banks;
    $sformat(fname, "%0s/stimulus.hex", dir);
    stim_fd = $fopen(fname, "r");
    if (stim_fd == 0) fail_setup("cannot open", fname);
    if ($value$plusargs("record=%s", rec_name)) recording = 1;
    else if ($test$plusargs("record")) begin
      recording = 1;
      $sformat(rec_name, "%0s/expected.hex", dir);
    end
    if (recording) begin
      exp_fd = $fopen(rec_name, "w");
      if (exp_fd == 0) fail_setup("cannot write", rec_name);
    end else begin
      $sformat(fname, "%0s/expected.hex", dir);
      exp_fd = $fopen(fname, "r");
      if (exp_fd == 0) fail_setup("cannot open", fname);
    end
    $display("tb_core: %0d cycles, N_P=%0d M=%0d, output line %0d bits (%0d hex digits)%0s",
             cycles, N_P, M, OUT_W, OUT_HEX, recording ? ", recording" : "");

    if (cycles > 0) apply_stimulus(0);
    for (k = 0; k < cycles; k = k + 1) begin
      #(PERIOD_NS / 2) clk = 1'b1;  // edge k
      #(PERIOD_NS / 2) clk = 1'b0;
      edges = k + 1;
      got = {OUT_PAD{1'b0}};
      got[OUT_W-1:0] = {frame_done_o, bank_req_o, bp_rreq_o, bp_wreq_o, smp_o};
      if (recording) begin
        $fdisplay(exp_fd, "%h", got);
      end else begin
        r = $fscanf(exp_fd, "%h", expct);
        if (r != 1) begin
          $display("ERROR %0s/expected.hex: line %0d missing or not hex (meta.txt says %0d cycles)", dir, k + 1, cycles);
          $finish_and_return(2);
        end
        if (got !== expct || ^got === 1'bx) begin
          report_mismatch(k);
          $finish_and_return(1);
        end
      end
      if (k + 1 < cycles) apply_stimulus(k + 1);
    end
    if (bad_bank || bad_bp || bad_x)
      $display("WARNING %0d bank reads and %0d base-plane accesses out of range, %0d requests with X or Z",
               bad_bank, bad_bp, bad_x);
    if (recording) begin
      $fclose(exp_fd);
      $display("RECORDED %0d cycles to %0s", cycles, rec_name);
    end else
      $display("PASS %0d cycles", cycles);
    $finish_and_return(0);
  end
endmodule
