// brdf_quad: a function by per-segment quadratics, the one quadratic interpolator: the g(x)
// and the 2^yf of brdf_correct_core.
//
// With the table's words {c2, c1, c0} (brdf_rom_pkg, model/gen/rom_pkg.cpp: quad_tab()):
//   inner   = c1 + round(c2 * rest_i / 2^RestBits)
//   value_o = c0 + round(inner * rest_i / 2^RestBits)
// Bit for bit brdf::arch::quad_eval() (model/quad.hpp).
// Latency: combinational (0 cycles). Multipliers: C2 x RestBits and (max(C1, C2) + 1) x RestBits.
// Formats: the table's (unsigned, Q.f); rest_i Q0.RestBits unsigned; value_o Q.f unsigned.
// Not guaranteed: negative coefficients (the fit refuses them); an OutWidth below
// C0 width + 1 (the sum is then truncated).
module brdf_quad #(
  parameter int Table    = 0,   /// a {c2, c1, c0} table of brdf_rom_pkg
  parameter int RestBits = 8,   /// bits of the position inside a segment, >= 1
  parameter int OutWidth = 40   /// bits of the interpolated value
) (
  input  logic [brdf_rom_pkg::addr_width(Table)-1:0] addr_i,   /// segment
  input  logic [RestBits-1:0]                         rest_i,   /// position inside it
  output logic [OutWidth-1:0]                         value_o   /// interpolated value
);
  localparam int C0W   = brdf_rom_pkg::base_width(Table);
  localparam int C1W   = brdf_rom_pkg::diff_width(Table);
  localparam int C2W   = brdf_rom_pkg::c2_width(Table);
  localparam int IW    = ((C1W > C2W) ? C1W : C2W) + 1;  // inner = c1 + round(c2 r)
  localparam int P2W   = C2W + RestBits;
  localparam int P1W   = IW + RestBits;

  logic [C0W-1:0]        c0;
  logic [C1W-1:0]        c1;
  logic [C2W-1:0]        c2;
  logic [P2W-1:0]        p2;
  logic signed [C2W:0]   p2r;    // round(c2 r), >= 0
  logic [IW-1:0]         inner;
  logic [P1W-1:0]        p1;
  logic signed [IW:0]    p1r;    // round(inner r), >= 0
  logic                  unused_signs;

  brdf_rom #(.Table(Table)) u_rom (
    .addr_i(addr_i),
    .data_o({c2, c1, c0})
  );
  assign p2 = P2W'(c2) * P2W'(rest_i);
  brdf_round #(.InWidth(P2W + 1), .OutWidth(C2W + 1), .Shift(RestBits)) u_rnd2 (
    .in_i ($signed({1'b0, p2})),
    .out_o(p2r)
  );
  assign inner = IW'(c1) + IW'(p2r[C2W-1:0]);
  assign p1    = P1W'(inner) * P1W'(rest_i);
  brdf_round #(.InWidth(P1W + 1), .OutWidth(IW + 1), .Shift(RestBits)) u_rnd1 (
    .in_i ($signed({1'b0, p1})),
    .out_o(p1r)
  );
  assign unused_signs = p2r[C2W] ^ p1r[IW];
  assign value_o = OutWidth'(c0) + OutWidth'(p1r[IW-1:0]);
endmodule
