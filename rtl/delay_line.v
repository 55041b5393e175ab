// ppconv — a delay line (Table 3): LANES memories of CAP + 2 words, one per field of what the line
// carries (an element's v, t, s and f words; a tap's v, t and f), read and written once a cycle
// at one shared pointer, whose length the frame programs (len_i, 0 .. CAP + 1: the row or slice
// period, one more for a fault). Lane l of out_o is what entered lane l len_i cycles ago; before a
// frame has written len_i words it is lane l of RESET, as if the line had been cleared at frame
// start (start_i), which a memory cannot be in one cycle. A length of 0 is a wire. The line steps
// when en_i is high (the core out of reset). (One pointer for the lanes: the fields of an element
// always move together, and a line per field would repeat the pointer, the fill count and the
// read address per field.)
module delay_line #(
  parameter integer LANES = 1,
  parameter integer WIDTH = 64,  // one lane
  parameter integer CAP = 1,
  parameter [LANES*WIDTH-1:0] RESET = {LANES*WIDTH{1'b0}}
) (
  input  wire                   clk_i,
  input  wire                   en_i,
  input  wire                   start_i,
  input  wire [31:0]            len_i,
  input  wire [LANES*WIDTH-1:0] in_i,   // lane l at [l WIDTH +: WIDTH]
  output wire [LANES*WIDTH-1:0] out_o
);
  localparam integer DEPTH = CAP + 2;
  localparam integer AW = (DEPTH <= 2) ? 1 : $clog2(DEPTH);

  reg [AW-1:0] wp_q;     // the word written this cycle
  reg [31:0] fill_q;     // words written this frame, up to len_i

  wire [AW-1:0] len_w = len_i[AW-1:0];
  wire [AW-1:0] rp_w = (wp_q == len_w) ? {AW{1'b0}} : wp_q + 1'b1;  // written len_i cycles ago
  wire wire_w = len_i == 32'd0;
  wire full_w = fill_q >= len_i;

  always @(posedge clk_i) begin
    if (start_i) begin
      wp_q <= {AW{1'b0}};
      fill_q <= 32'd0;
    end else if (en_i) begin
      wp_q <= rp_w;
      if (fill_q < len_i) fill_q <= fill_q + 32'd1;
    end
  end

  genvar l;
  generate
    for (l = 0; l < LANES; l = l + 1) begin : lane
      // memories: no toggle coverage of their words (ROM, RAM contents)
      /*verilator coverage_off*/
      reg [WIDTH-1:0] mem_q [0:DEPTH-1];
      /*verilator coverage_on*/
      always @(posedge clk_i)
        if (!start_i && en_i) mem_q[wp_q] <= in_i[l*WIDTH +: WIDTH];
      assign out_o[l*WIDTH +: WIDTH] = wire_w ? in_i[l*WIDTH +: WIDTH]
                                     : full_w ? mem_q[rp_w] : RESET[l*WIDTH +: WIDTH];
    end
  endgenerate
endmodule
