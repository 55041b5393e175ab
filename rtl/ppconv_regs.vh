// ppconv — the scalar registers' addresses (modules/register_map.h, ARCHITECTURE.md "Register
// map"); R(x) is register x's word on the register file's bus.
localparam integer REG_FAULT = 8'h00, REG_ORDER = 8'h01, REG_EXT_I = 8'h02, REG_EXT_J = 8'h03, REG_EXT_K = 8'h04;
localparam integer REG_N_I = 8'h05, REG_N_J = 8'h06, REG_N_K = 8'h07, REG_SLOT_LO = 8'h08, REG_SLOT_HI_I = 8'h09;
localparam integer REG_SLOT_HI_J = 8'h0A, REG_ROW_CYCLES = 8'h0B, REG_SLICE_CYCLES = 8'h0C, REG_START_K = 8'h0D;
localparam integer REG_START_ROW = 8'h0E, REG_START_ROT = 8'h0F, REG_PREAMBLE = 8'h10, REG_SKEW_MOD = 8'h11;
localparam integer REG_ADDR_CI = 8'h12, REG_ADDR_CI_WRAP = 8'h13, REG_ADDR_MS_WRAP = 8'h14, REG_ADDR_ROW_BASE = 8'h15;
localparam integer REG_ADDR_SLICE_BASE = 8'h16, REG_ADDR_SLICE_CI = 8'h17, REG_ADDR_SLICE_MS = 8'h18;
localparam integer REG_ADDR_JUMP = 8'h19, REG_ADDR_VI0 = 8'h1A, REG_ADDR_CI0 = 8'h1B, REG_ADDR_MS0 = 8'h1C;
localparam integer REG_ADDR_BASE0 = 8'h1D, REG_WEIGHT_MODE = 8'h1E, REG_K_PHASE = 8'h1F, REG_BASE_W = 8'h20;
localparam integer REG_BASE_H = 8'h21;
