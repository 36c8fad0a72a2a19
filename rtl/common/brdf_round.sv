// brdf_round: rounds a signed fixed-point value to fewer fraction bits; the one place rounding
// lives.
//
// out = (in + 2^(Shift-1)) >>> Shift, then truncated to OutWidth bits: "add half, arithmetic
// shift right", i.e. round half towards +infinity for both signs (2.5 -> 3, -2.5 -> -2). This is
// brdf::round_shift() in model/fixed.hpp bit for bit. Shift = 0 passes the value through.
//
// Latency: combinational (0 cycles), no state.
// Formats: in_i is Q.f signed (f >= Shift); out_o is Q.(f - Shift) signed.
// Not guaranteed: saturation. The caller sizes OutWidth so that the rounded value always fits
// (the widths in brdf_pkg come from worst-case bounds); bits above OutWidth are dropped. The
// half is added at InWidth + 1 bits, so the addition itself never overflows.
module brdf_round #(
  parameter int InWidth  = 16,  /// width of the signed input
  parameter int OutWidth = 8,   /// width of the signed output (the rounded value must fit)
  parameter int Shift    = 8    /// fraction bits dropped; 0 passes the input through
) (
  input  logic signed [InWidth-1:0]  in_i,  /// Q.f, two's complement
  output logic signed [OutWidth-1:0] out_o  /// Q.(f - Shift), two's complement
);
  // Working width: one guard bit above the input for the rounding add, and at least OutWidth so
  // that a wider output is sign-extended by the arithmetic shift.
  localparam int WorkWidth = (InWidth + 1 > OutWidth) ? InWidth + 1 : OutWidth;

  logic signed [WorkWidth-1:0] in_ext;   // in_i sign-extended
  logic signed [WorkWidth-1:0] sum;      // in + half
  logic signed [WorkWidth-1:0] shifted;  // sum >>> Shift

  assign in_ext = $signed({{(WorkWidth - InWidth){in_i[InWidth-1]}}, in_i});

  if (Shift == 0) begin : gen_no_shift
    assign sum = in_ext;
  end else begin : gen_add_half
    localparam logic signed [WorkWidth-1:0] Half = {{(WorkWidth - 1){1'b0}}, 1'b1} << (Shift - 1);
    assign sum = in_ext + Half;  // 2^(Shift-1): one half of the output LSB
  end

  assign shifted = sum >>> Shift;
  assign out_o   = shifted[OutWidth-1:0];  // explicit truncation: the caller guarantees a fit

  if (WorkWidth > OutWidth) begin : gen_unused_msbs
    logic [WorkWidth-OutWidth-1:0] unused_shifted_msbs;  // copies of the sign when the value fits
    assign unused_shifted_msbs = shifted[WorkWidth-1:OutWidth];
  end
endmodule
