// brdf_interp: a function by a base + difference table and linear interpolation, the one
// interpolator of brdf_e2l_core's log2, brdf_exp2's 2^yf and brdf_faithful_core's g(x).
//
// value_o = base[addr_i] + round(diff[addr_i] * rest_i / 2^RestBits), the table's words being
// {diff, base} = {T[i + 1] - T[i], T[i]} (brdf_rom_pkg, model/gen/rom_pkg.cpp: bd_tab()).
// Bit for bit brdf::arch::lerp() (model/e2l.hpp).
// Latency: combinational (0 cycles). Multipliers: DiffWidth x RestBits.
// Formats: the table's (unsigned, Q.f); rest_i Q0.RestBits unsigned; value_o Q.f unsigned.
// Not guaranteed: falling tables (the differences are unsigned); an OutWidth below
// max(base, diff) + 1 bits (the sum is then truncated).
module brdf_interp #(
  parameter int Table    = 0,   /// a {diff, base} table of brdf_rom_pkg
  parameter int RestBits = 8,   /// bits of the position inside a segment, >= 1
  parameter int OutWidth = 22   /// bits of the interpolated value
) (
  input  logic [brdf_rom_pkg::addr_width(Table)-1:0] addr_i,   /// segment
  input  logic [RestBits-1:0]                         rest_i,   /// position inside it
  output logic [OutWidth-1:0]                         value_o   /// interpolated value
);
  localparam int BaseW = brdf_rom_pkg::base_width(Table);
  localparam int DiffW = brdf_rom_pkg::diff_width(Table);
  localparam int ProdW = DiffW + RestBits;  // diff * rest, Q.(f + RestBits)

  logic [BaseW-1:0]     base;
  logic [DiffW-1:0]     diff;
  logic [ProdW-1:0]     prod;
  logic signed [DiffW:0] interp;  // rounded to Q.f, >= 0
  logic                 unused_interp_sign;

  brdf_rom #(.Table(Table)) u_rom (
    .addr_i(addr_i),
    .data_o({diff, base})
  );
  assign prod = ProdW'(diff) * ProdW'(rest_i);
  brdf_round #(.InWidth(ProdW + 1), .OutWidth(DiffW + 1), .Shift(RestBits)) u_rnd (
    .in_i ($signed({1'b0, prod})),
    .out_o(interp)
  );
  assign unused_interp_sign = interp[DiffW];
  assign value_o = OutWidth'(base) + OutWidth'(interp[DiffW-1:0]);
endmodule
