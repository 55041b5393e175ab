// ppconv — a delay line (Table 3): a memory of CAP + 2 words read and written once a cycle, whose
// length the frame programs (len_i, 0 .. CAP + 1: the row or slice period, one more for a fault).
// out_o is what entered len_i cycles ago; before a frame has written len_i words it is RESET, as
// if the line had been cleared at frame start (start_i), which a memory cannot be in one cycle. A
// length of 0 is a wire. The line steps when en_i is high (the core out of reset).
module delay_line #(
  parameter integer WIDTH = 64,
  parameter integer CAP = 1,
  parameter [WIDTH-1:0] RESET = {WIDTH{1'b0}}
) (
  input  wire             clk_i,
  input  wire             en_i,
  input  wire             start_i,
  input  wire [31:0]      len_i,
  input  wire [WIDTH-1:0] in_i,
  output wire [WIDTH-1:0] out_o
);
  localparam integer DEPTH = CAP + 2;
  localparam integer AW = (DEPTH <= 2) ? 1 : $clog2(DEPTH);

  // memories: no toggle coverage of their words (ROM, RAM contents)
  /*verilator coverage_off*/
  reg [WIDTH-1:0] mem_q [0:DEPTH-1];
  /*verilator coverage_on*/
  reg [AW-1:0] wp_q;     // the word written this cycle
  reg [31:0] fill_q;     // words written this frame, up to len_i

  wire [AW-1:0] len_w = len_i[AW-1:0];
  wire [AW-1:0] rp_w = (wp_q == len_w) ? {AW{1'b0}} : wp_q + 1'b1;  // written len_i cycles ago

  assign out_o = (len_i == 32'd0) ? in_i : (fill_q >= len_i) ? mem_q[rp_w] : RESET;

  always @(posedge clk_i) begin
    if (start_i) begin
      wp_q <= {AW{1'b0}};
      fill_q <= 32'd0;
    end else if (en_i) begin
      mem_q[wp_q] <= in_i;
      wp_q <= rp_w;
      if (fill_q < len_i) fill_q <= fill_q + 32'd1;
    end
  end
endmodule
