// ppconv — the fault catalogue's codes (the FAULT register; modules/register_map.h, ARCHITECTURE.md
// "The fault catalogue"): a deliberate fault in the core, for a regression that must fail.
// (macros, not localparams: each block uses a few of them, and yosys 0.23 takes no packages)
`ifndef PPCONV_FAULTS_VH
`define PPCONV_FAULTS_VH
`define FAULT_NONE 8'd0
`define FAULT_J_DELAY_LONG 8'd1
`define FAULT_J_DELAY_SHORT 8'd2
`define FAULT_K_DELAY_LONG 8'd3
`define FAULT_K_DELAY_SHORT 8'd4
`define FAULT_LEFT_FOLDING_LONG 8'd5
`define FAULT_LEFT_FOLDING_SHORT 8'd6
`define FAULT_FOLDING_LONG 8'd7
`define FAULT_FOLDING_SHORT 8'd8
`define FAULT_SKEW 8'd9
`define FAULT_SELECTORS_SWAPPED 8'd10
`define FAULT_ENABLE_INVERTED 8'd11
`define FAULT_PHASE_ROUNDED 8'd12
`define FAULT_WEIGHTS_TRUNCATED 8'd13
`define FAULT_DDA_INCREMENT 8'd14
`define FAULT_DESKEW_LANE 8'd15
`define FAULT_COMPOSITING_ROUNDING 8'd16
`define FAULT_SATURATION_OFF 8'd17
`endif
