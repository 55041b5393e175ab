// ppconv — the scalar registers' addresses (modules/register_map.h, ARCHITECTURE.md "Register
// map"); R(x) is register x's word on the register file's bus.
// (macros, not localparams: each block uses a few of them, and yosys 0.23 takes no packages)
`ifndef PPCONV_REGS_VH
`define PPCONV_REGS_VH
`define REG_FAULT 0
`define REG_ORDER 1
`define REG_EXT_I 2
`define REG_EXT_J 3
`define REG_EXT_K 4
`define REG_N_I 5
`define REG_N_J 6
`define REG_N_K 7
`define REG_SLOT_LO 8
`define REG_SLOT_HI_I 9
`define REG_SLOT_HI_J 10
`define REG_ROW_CYCLES 11
`define REG_SLICE_CYCLES 12
`define REG_START_K 13
`define REG_START_ROW 14
`define REG_START_ROT 15
`define REG_PREAMBLE 16
`define REG_SKEW_MOD 17
`define REG_ADDR_CI 18
`define REG_ADDR_CI_WRAP 19
`define REG_ADDR_MS_WRAP 20
`define REG_ADDR_ROW_BASE 21
`define REG_ADDR_SLICE_BASE 22
`define REG_ADDR_SLICE_CI 23
`define REG_ADDR_SLICE_MS 24
`define REG_ADDR_JUMP 25
`define REG_ADDR_VI0 26
`define REG_ADDR_CI0 27
`define REG_ADDR_MS0 28
`define REG_ADDR_BASE0 29
`define REG_WEIGHT_MODE 30
`define REG_K_PHASE 31
`define REG_BASE_W 32
`define REG_BASE_H 33
`endif
