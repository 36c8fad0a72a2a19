// brdf_seg_select: segmented's stage-3 coefficient select for brdf_cheb_core: the paper's
// parabola below the join psi1(n), the tail K (psie - psi)^2 from it on.
//
// Bit for bit the select of brdf::arch::seg_core() (model/arch_fit.cpp):
//   tail = psi >= psi1
//   core: (A, B, C, x) = (A(n), B(n), 1.0, psi)            the paper's f = (A psi + B) psi + 1
//   tail: (A, B, C, x) = (K(n), 0, 0, max(psie - psi, 0))   f = K x^2, 0 from psie on
// so the core's two Horner multiplies serve both pieces: no third multiplier. Per-n A, B, psi1,
// psie and K come from brdf_seg_rom (generated); C = 1.0 is the paper's constant for every n
// and is not stored.
// Combinational (it sits between brdf_cheb_core's stage-2 registers and its stage-3 ones).
// Formats: psi_i, x_o Q1.17 unsigned; a_o, b_o, c_o Q.16 signed.
module brdf_seg_select (
  input  logic [9:0]  n_i,    /// n, 1..1000
  input  logic [17:0] psi_i,  /// psi, Q1.17 unsigned
  output logic [25:0] a_o,    /// A(n) or K(n), Q.16 signed
  output logic [21:0] b_o,    /// B(n) or 0, Q.16 signed
  output logic [17:0] c_o,    /// 1.0 or 0, Q.16 signed
  output logic [17:0] x_o     /// psi or max(psie - psi, 0), Q1.17 unsigned
);
  localparam logic [17:0] COne = 18'(brdf_pkg::C);  // 1.0, Q.16

  logic [25:0]        rom_a;
  logic [19:0]        rom_b;
  logic [17:0]        rom_psi1;
  logic [18:0]        rom_psie;  // may exceed 2.0 rad (n = 1): one bit above psi
  logic [23:0]        rom_k;
  logic               tail;
  logic signed [19:0] diff;      // psie - psi, Q1.17
  logic               unused_diff_b18;  // 0 in the tail: psie - psi <= psie - psi1 < 2.0

  brdf_seg_rom u_rom (
    .n_i   (n_i),
    .a_o   (rom_a),
    .b_o   (rom_b),
    .psi1_o(rom_psi1),
    .psie_o(rom_psie),
    .k_o   (rom_k)
  );

  assign tail            = psi_i >= rom_psi1;
  assign diff            = $signed({1'b0, rom_psie}) - $signed({2'b00, psi_i});
  assign unused_diff_b18 = diff[18];
  assign a_o = tail ? {2'b00, rom_k} : rom_a;
  assign b_o = tail ? 22'd0 : {{2{rom_b[19]}}, rom_b};
  assign c_o = tail ? 18'd0 : COne;
  assign x_o = !tail ? psi_i : (diff[19] ? 18'd0 : diff[17:0]);
endmodule
