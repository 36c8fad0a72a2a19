// brdf_interp: a function by a per-segment polynomial table, the one interpolator: linear for
// brdf_e2l_core's log2, brdf_exp2's 2^yf and faithful's g(x); quadratic for correct's g(x) and
// 2^yf. The table's degree is its own: a {diff, base} table is linear, a {c2, c1, c0} one
// (c2_width > 0) quadratic.
//
// With the words {c1, c0} = {T[i + 1] - T[i], T[i]} (model/gen/rom_pkg.cpp: bd_tab()) or
// {c2, c1, c0} (quad_tab()):
//   inner   = c1 (linear) or c1 + round(c2 * rest_i / 2^RestBits) (quadratic)
//   value_o = c0 + round(inner * rest_i / 2^RestBits)
// Bit for bit brdf::arch::lerp() (model/e2l.hpp) and brdf::arch::quad_eval() (model/quad.hpp).
// Latency: combinational (0 cycles). Multipliers: C1 x RestBits (linear); C2 x RestBits and
// (max(C1, C2) + 1) x RestBits (quadratic).
// Formats: the table's (unsigned, Q.f); rest_i Q0.RestBits unsigned; value_o Q.f unsigned.
// Not guaranteed: falling tables or negative coefficients (the fields are unsigned); an OutWidth
// below max(C0, C1) + 1 bits (the sum is then truncated).
module brdf_interp #(
  parameter int Table    = 0,   /// a {diff, base} or {c2, c1, c0} table of brdf_rom_pkg
  parameter int RestBits = 8,   /// bits of the position inside a segment, >= 1
  parameter int OutWidth = 22   /// bits of the interpolated value
) (
  input  logic [brdf_rom_pkg::addr_width(Table)-1:0] addr_i,   /// segment
  input  logic [RestBits-1:0]                         rest_i,   /// position inside it
  output logic [OutWidth-1:0]                         value_o   /// interpolated value
);
  localparam int C0W = brdf_rom_pkg::base_width(Table);
  localparam int C1W = brdf_rom_pkg::diff_width(Table);
  localparam int C2W = brdf_rom_pkg::c2_width(Table);  // 0: a linear table
  localparam int IW  = (C2W == 0) ? C1W : ((C1W > C2W) ? C1W : C2W) + 1;  // inner
  localparam int P1W = IW + RestBits;                   // inner * rest, Q.(f + RestBits)

  logic [C0W-1:0]     c0;
  logic [C1W-1:0]     c1;
  logic [IW-1:0]      inner;
  logic [P1W-1:0]     p1;
  logic signed [IW:0] p1r;  // round(inner r), >= 0
  logic               unused_p1r_sign;

  if (C2W == 0) begin : gen_linear
    brdf_rom #(.Table(Table)) u_rom (
      .addr_i(addr_i),
      .data_o({c1, c0})
    );
    assign inner = c1;
  end else begin : gen_quadratic
    localparam int P2W = C2W + RestBits;
    logic [C2W-1:0]      c2;
    logic [P2W-1:0]      p2;
    logic signed [C2W:0] p2r;  // round(c2 r), >= 0
    logic                unused_p2r_sign;

    brdf_rom #(.Table(Table)) u_rom (
      .addr_i(addr_i),
      .data_o({c2, c1, c0})
    );
    assign p2 = P2W'(c2) * P2W'(rest_i);
    brdf_round #(.InWidth(P2W + 1), .OutWidth(C2W + 1), .Shift(RestBits)) u_rnd2 (
      .in_i ($signed({1'b0, p2})),
      .out_o(p2r)
    );
    assign unused_p2r_sign = p2r[C2W];
    assign inner = IW'(c1) + IW'(p2r[C2W-1:0]);
  end

  assign p1 = P1W'(inner) * P1W'(rest_i);
  brdf_round #(.InWidth(P1W + 1), .OutWidth(IW + 1), .Shift(RestBits)) u_rnd (
    .in_i ($signed({1'b0, p1})),
    .out_o(p1r)
  );
  assign unused_p1r_sign = p1r[IW];
  assign value_o = OutWidth'(c0) + OutWidth'(p1r[IW-1:0]);
endmodule
