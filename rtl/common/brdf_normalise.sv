// brdf_normalise: t = 2^-e * m with m in (1/2, 1], and x = 1 - m, exact: the front end of
// brdf_faithful_core and brdf_correct_core (-log2 t = e + x g(x)).
//
// p = leading one of t - 1, e = F - 1 - p (t = 1: e = F); x = 2^F - (t << e), Q0.F.
// Bit for bit brdf::arch::fai_split() (model/faithful.hpp).
// Latency: combinational (0 cycles). Multipliers: none.
// Formats: t_i Q1.F unsigned, 1..2^F; e_o unsigned 0..F; x_o Q0.F unsigned, 0 <= x < 1/2.
// Not guaranteed: t_i = 0 (any output).
module brdf_normalise #(
  parameter int F = 14  /// fraction bits of t
) (
  input  logic [F:0]               t_i,  /// t, Q1.F unsigned
  output logic [$clog2(F + 1)-1:0] e_o,  /// t = 2^-e * m
  output logic [F-2:0]             x_o   /// x = 1 - m, Q0.F
);
  localparam int PWidth = $clog2(F);      // leading one of t - 1, 0..F-1
  localparam int EWidth = $clog2(F + 1);  // e, 0..F

  logic [F-1:0]      tm1;     // t - 1 < 2^F
  logic [PWidth-1:0] p;
  logic [F:0]        norm;    // t << e = m at Q0.F, in (2^(F-1), 2^F]
  logic [F:0]        x_full;  // 2^F - norm
  logic              unused_tm1_msb;
  logic [1:0]        unused_x_msbs;  // 0: x < 1/2

  assign {unused_tm1_msb, tm1} = t_i - (F + 1)'(1);
  brdf_lzc #(.Width(F), .PosWidth(PWidth)) u_lzc (
    .in_i (tm1),
    .pos_o(p)
  );
  assign e_o           = (tm1 == '0) ? EWidth'(F) : EWidth'(F - 1) - EWidth'(p);
  assign norm          = t_i << e_o;
  assign x_full        = (F + 1)'(2 ** F) - norm;
  assign x_o           = x_full[F-2:0];
  assign unused_x_msbs = x_full[F:F-1];
endmodule
