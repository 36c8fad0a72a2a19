// brdf_seg_select: segmented's stage-3 coefficient select for brdf_horner_core: the paper's
// parabola below the join psi1(n), the tail K (psie - psi)^2 from it on.
//
// Bit for bit the select of brdf::arch::seg_core() (model/arch_fit.cpp):
//   tail = psi >= psi1
//   core: (A, B, C, x) = (A(n), B(n), 1.0, psi)            the paper's f = (A psi + B) psi + 1
//   tail: (A, B, C, x) = (K(n), 0, 0, max(psie - psi, 0))   f = K x^2, 0 from psie on
// so the core's two Horner multiplies serve both pieces: no third multiplier. Per-n A, B, psi1,
// psie and K come from brdf_rom_pkg::TabSegmented; C = 1.0 is the paper's constant for every n
// and is not stored.
// Combinational (it sits between brdf_horner_core's stage-2 registers and its stage-3 ones).
// Formats: psi_i, x_o Q1.17 unsigned; a_o, b_o, c_o Q.16 signed.
module brdf_seg_select (
  input  brdf_pkg::n_t                n_i,    /// n, NMin..NMax
  input  brdf_pkg::psi_t              psi_i,  /// psi, Q1.17 unsigned
  output logic [brdf_pkg::AWidth-1:0] a_o,    /// A(n) or K(n), Q.16 signed
  output logic [brdf_pkg::BWidth-1:0] b_o,    /// B(n) or 0, Q.16 signed
  output logic [brdf_pkg::CWidth-1:0] c_o,    /// 1.0 or 0, Q.16 signed
  output brdf_pkg::psi_t              x_o     /// psi or max(psie - psi, 0), Q1.17 unsigned
);
  localparam int PsiWidth  = brdf_pkg::PsiWidth;
  localparam int AWidth    = brdf_pkg::AWidth;
  localparam int BWidth    = brdf_pkg::BWidth;
  localparam int CWidth    = brdf_pkg::CWidth;
  localparam int SegBWidth = brdf_pkg::SegBWidth;
  localparam int PsieWidth = brdf_pkg::SegPsieWidth;
  localparam int KWidth    = brdf_pkg::SegKWidth;
  localparam int DiffWidth = PsieWidth + 1;  // psie - psi, signed
  localparam logic [CWidth-1:0] COne = CWidth'(brdf_pkg::C);  // 1.0, Q.16

  logic [AWidth-1:0]              rom_a;  // brdf_pkg::SegAWidth = AWidth
  logic [SegBWidth-1:0]           rom_b;
  logic [PsiWidth-1:0]            rom_psi1;
  logic [PsieWidth-1:0]           rom_psie;  // may exceed 2.0 rad (n = 1): one bit above psi
  logic [KWidth-1:0]              rom_k;
  logic                           tail;
  logic signed [DiffWidth-1:0]    diff;      // psie - psi, Q1.17
  logic                           unused_diff_msb;  // 0 in the tail: psie - psi1 < 2.0

  // brdf_rom_pkg::TabSegmented: {K, psie, psi1, B, A} for each n.
  brdf_rom #(.Table(brdf_rom_pkg::TabSegmented)) u_rom (
    .addr_i(n_i),
    .data_o({rom_k, rom_psie, rom_psi1, rom_b, rom_a})
  );

  assign tail            = psi_i >= rom_psi1;
  assign diff            = $signed({1'b0, rom_psie}) - $signed({{(DiffWidth - PsiWidth){1'b0}}, psi_i});
  assign unused_diff_msb = diff[DiffWidth-2];
  assign a_o = tail ? AWidth'(rom_k) : rom_a;
  assign b_o = tail ? '0 : {{(BWidth - SegBWidth){rom_b[SegBWidth-1]}}, rom_b};
  assign c_o = tail ? '0 : COne;
  assign x_o = !tail ? psi_i : (diff[DiffWidth-1] ? '0 : diff[PsiWidth-1:0]);
endmodule
