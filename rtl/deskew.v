// ppconv — the deskew (Fig. 9): the convolution pipelines deliver their samples skewed (pipeline p
// holds skew index m of its row); the deskew routes each enabled sample to the rendering pipeline
// of its slot, i mod N_p, so that rendering pipeline n always composites the rays of slots
// n, n + N_p, ... (one register). A sample is enabled when its slot is enabled along i and j and
// its k-slot lies in the volume. last_o marks the cycle the chains of the frame's last read pass.
`include "ppconv_element.vh"
`include "ppconv_faults.vh"
module deskew #(
  parameter integer N_P = 4,
  parameter integer SLOT_W = 10,
  parameter integer RAY_W = 8,
  parameter integer VOXEL_W = 8
) (
  input  wire                clk_i,
  input  wire                rst_ni,
  input  wire                frame_start_i,
  input  wire [7:0]          fault_i,
  input  wire [N_P*64-1:0]   sample_v_i, sample_t_i, sample_s_i, sample_f_i,  // by convolution pipeline
  output reg  [N_P*(1+3*SLOT_W+2*RAY_W+VOXEL_W)-1:0] smp_o,                  // by rendering pipeline
  output reg                 last_o
);

  localparam integer SMP_W = 1 + 3 * SLOT_W + 2 * RAY_W + VOXEL_W;
  localparam integer LOG2_N_P = (N_P <= 1) ? 1 : $clog2(N_P);

  reg shift_q, seen_last_q;
  wire c_shift = frame_start_i ? (fault_i == `FAULT_DESKEW_LANE) : shift_q;
  wire c_seen = frame_start_i ? 1'b0 : seen_last_q;

  reg [N_P*SMP_W-1:0] smp_w;
  reg last_w;
  reg [7:0] fl;
  reg [15:0] si;
  reg [31:0] lane;
  integer n;
  always @* begin
    smp_w = {N_P*SMP_W{1'b0}};
    last_w = 1'b0;
    fl = 8'd0;
    si = 16'd0;
    lane = 32'd0;
    for (n = 0; n < N_P; n = n + 1) begin
      fl = sample_f_i[n*64 +: 8];
      if ((fl & `F_LAST) != 0 && (fl & `F_LIVE) != 0 && !c_seen) last_w = 1'b1;
      if ((fl & (`F_LIVE | `F_EI | `F_EJ | `F_EK)) == (`F_LIVE | `F_EI | `F_EJ | `F_EK)) begin
        // distinct slots of one row: distinct lanes (a later pipeline wins a collision)
        si = sample_t_i[n*64 + 48 +: 16];
        lane = (N_P == 1) ? 32'd0 : {16'd0, si + (c_shift ? 16'd1 : 16'd0)} & (N_P - 1);
        smp_w[lane*SMP_W +: SMP_W] = {1'b1,
                                      sample_t_i[n*64 + 48 +: SLOT_W],   // i
                                      sample_t_i[n*64 + 32 +: SLOT_W],   // j
                                      sample_s_i[n*64 + 48 +: SLOT_W],   // k
                                      sample_t_i[n*64 + 16 +: RAY_W],    // u
                                      sample_t_i[n*64 + 0 +: RAY_W],     // w
                                      sample_v_i[n*64 +: VOXEL_W]};      // the sample
      end
    end
  end

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      shift_q <= 1'b0;
      seen_last_q <= 1'b0;
      smp_o <= {N_P*SMP_W{1'b0}};
      last_o <= 1'b0;
    end else begin
      shift_q <= c_shift;
      seen_last_q <= c_seen | last_w;
      smp_o <= smp_w;
      last_o <= last_w;
    end
  end
endmodule
