// brdf_paper_coef: the paper's coefficients for brdf_horner_core's stage 3: A(n) = A1*n + A0,
// B(n) = slope[i]*n + icpt[i] on the B(n) interval i holding n, and the constant C.
//
// Bit for bit brdf::paper_coef() (model/core_spec.hpp); the fit constants and the interval
// table are brdf_pkg's (generated from the model). Combinational.
// Formats: n_i clamped, NMin..NMax; a_o, b_o, c_o Q.16 signed at brdf_pkg's A/B/CWidth.
module brdf_paper_coef (
  input  brdf_pkg::n_t                n_i,  /// specular exponent, clamped
  output logic [brdf_pkg::AWidth-1:0] a_o,  /// A(n), Q.16 signed
  output logic [brdf_pkg::BWidth-1:0] b_o,  /// B(n), Q.16 signed
  output logic [brdf_pkg::CWidth-1:0] c_o   /// C, Q.16 signed
);
  localparam int NWidth = brdf_pkg::NWidth;
  localparam int AWidth = brdf_pkg::AWidth;
  localparam int BWidth = brdf_pkg::BWidth;
  localparam int CWidth = brdf_pkg::CWidth;
  localparam logic signed [AWidth-1:0] A1Coef = AWidth'(brdf_pkg::A1);
  localparam logic signed [AWidth-1:0] A0Coef = AWidth'(brdf_pkg::A0);

  logic signed [BWidth-1:0] slope, icpt;  // the B(n) piece holding n, Q.16 signed

  // The pieces start at b_lo(0) = NMin; the last one whose start n reaches wins.
  always_comb begin
    slope = brdf_pkg::b_slope(0);
    icpt  = brdf_pkg::b_icpt(0);
    for (int i = 1; i < brdf_pkg::BIntervals; i++) begin
      if (n_i >= brdf_pkg::b_lo(i)) begin
        slope = brdf_pkg::b_slope(i);
        icpt  = brdf_pkg::b_icpt(i);
      end
    end
  end

  assign a_o = A1Coef * $signed({{(AWidth - NWidth){1'b0}}, n_i}) + A0Coef;
  assign b_o = slope * $signed({{(BWidth - NWidth){1'b0}}, n_i}) + icpt;
  assign c_o = CWidth'(brdf_pkg::C);
endmodule
