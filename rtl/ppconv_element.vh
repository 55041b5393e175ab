// ppconv — what moves through the convolution pipelines, as the Verilog core packs it (included
// inside each module that needs it; yosys 0.23 takes no packages). The same fields as the SystemC
// model's Element and Tap (modules/element.h), in four words of at most 64 bits each, so that the
// verilated model keeps them as native integers:
//
//   v  value: a voxel, a partial sum or a sample (ACC_W bits, signed, padded to 64 on the buses)
//   t  tags:  {si, sj, u, w}        16 bits each: the i- and j-slots and their base-plane rays
//   s  slot:  {k, m, pi, pj}        16 bits each: the chain's slice, its skew index, the two phases
//   f  flags: {id, 16'b0, ts, flags} id (32, the observation side band), ts (8), flags (8)
//
// A tap (the lateral links, the folding and left-folding delays) is {v, t, f}: an element
// without its s word. The reset element (the SystemC Element{}) is all zero with id = -1.
// (macros, not localparams: each block uses a few of them, and yosys 0.23 takes no packages)
`ifndef PPCONV_ELEMENT_VH
`define PPCONV_ELEMENT_VH
`define F_LIVE 8'h01  // on the stream (the preamble and the drain included)
`define F_LAST 8'h02  // started by the frame's last read
`define F_EI 8'h04  // the i-slot is enabled
`define F_EJ 8'h08  // the j-slot is enabled
`define F_EK 8'h10  // the k-slot lies in the volume
`define F_JNEXT 8'h20  // the j-slot lies in the next slice
`define F_RESET 64'hFFFF_FFFF_0000_0000  // id = -1, ts = 0, flags = 0
`endif
