// ppconv — the fault catalogue's codes (the FAULT register; modules/register_map.h, ARCHITECTURE.md
// "The fault catalogue"): a deliberate fault in the core, for a regression that must fail.
localparam [7:0] FAULT_NONE = 8'd0;
localparam [7:0] FAULT_J_DELAY_LONG = 8'd1;
localparam [7:0] FAULT_J_DELAY_SHORT = 8'd2;
localparam [7:0] FAULT_K_DELAY_LONG = 8'd3;
localparam [7:0] FAULT_K_DELAY_SHORT = 8'd4;
localparam [7:0] FAULT_LEFT_FOLDING_LONG = 8'd5;
localparam [7:0] FAULT_LEFT_FOLDING_SHORT = 8'd6;
localparam [7:0] FAULT_FOLDING_LONG = 8'd7;
localparam [7:0] FAULT_FOLDING_SHORT = 8'd8;
localparam [7:0] FAULT_SKEW = 8'd9;
localparam [7:0] FAULT_SELECTORS_SWAPPED = 8'd10;
localparam [7:0] FAULT_ENABLE_INVERTED = 8'd11;
localparam [7:0] FAULT_PHASE_ROUNDED = 8'd12;
localparam [7:0] FAULT_WEIGHTS_TRUNCATED = 8'd13;
localparam [7:0] FAULT_DDA_INCREMENT = 8'd14;
localparam [7:0] FAULT_DESKEW_LANE = 8'd15;
localparam [7:0] FAULT_COMPOSITING_ROUNDING = 8'd16;
localparam [7:0] FAULT_SATURATION_OFF = 8'd17;
