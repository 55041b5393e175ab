// ppconv — the core's register file: the scalar frame registers of the register map (0x00 .. 0x21,
// one 64-bit word each), written one word a cycle through the register port. The tables of the
// map live beside the blocks that read them, each written through the same port: the per-slice
// table in each shear block (0x10000 + 4 k + field), the transfer-function table in the rendering
// pipelines (0x20000 + 2 e + half).
module register_file (
  input  wire           clk_i,
  input  wire           rst_ni,
  input  wire           reg_we_i,
  input  wire [31:0]    reg_addr_i,
  input  wire [63:0]    reg_wdata_i,
  output wire [34*64-1:0] regs_o   // register r at [r*64 +: 64]
);
  localparam integer N_REGS = 34;
  // memories: no toggle coverage of their words (ROM, RAM contents)
  /*verilator coverage_off*/
  reg [63:0] regs_q [0:N_REGS-1];
  /*verilator coverage_on*/
  integer r;
  initial for (r = 0; r < N_REGS; r = r + 1) regs_q[r] = 64'd0;
  always @(posedge clk_i)
    if (rst_ni && reg_we_i && reg_addr_i < N_REGS) regs_q[reg_addr_i[5:0]] <= reg_wdata_i;
  genvar g;
  generate
    for (g = 0; g < N_REGS; g = g + 1) begin : out
      assign regs_o[g*64 +: 64] = regs_q[g];
    end
  endgenerate
endmodule
