// brdf_acos: the angle front end, u = 1 - cos psi (Q0.14) to psi = acos(1 - u) (Q1.17).
//
// Octave-segmented linear interpolation (model/acos_frontend.cpp, acos_psi_code()):
//   e     = position of the leading one of u (0..13), the octave of u
//   norm  = u << (13 - e) with the leading one (bit 13) dropped, 13 bits
//   index = {e, norm[12:8]} (octave, segment), frac = norm[7:0]
//   psi   = round_shift(base[index] * 2^8 + diff[index] * frac, 8 + AcosGuard)
// and psi = 0 for u = 0 (cos = 1.0), which has no leading one.
//
// Latency: brdf_pkg::AcosStages = 2 register stages, fully pipelined (one u per cycle):
//   stage 1 (s1_): leading-one detect, normalise, ROM lookup -> base, diff, frac, u_is_zero
//   stage 2 (s2_): interpolate, round -> psi
// u_i in cycle c (with en_i high at the end of cycles c and c + 1) gives psi_o in cycle c + 2.
// en_i low holds every register (global stall); nothing is combinational from input to output.
// Formats: u_i Q0.14 unsigned; psi_o Q1.17 unsigned, 0 <= psi_o <= pi/2.
// Not guaranteed: any validity tracking; the caller carries valid bits alongside.
module brdf_acos (
  input  logic                          clk_i,   /// clock, rising edge
  input  logic                          rst_ni,  /// asynchronous reset, active low
  input  logic                          en_i,    /// advance the pipeline; low holds all stages
  input  logic [brdf_pkg::UWidth-1:0]   u_i,     /// u = 1 - cos psi, Q0.14 unsigned
  output brdf_pkg::psi_t                psi_o    /// psi = acos(1 - u), Q1.17 unsigned
);
  localparam int UWidth     = brdf_pkg::UWidth;
  localparam int PsiWidth   = brdf_pkg::PsiWidth;
  localparam int SegBits    = brdf_pkg::AcosSegBits;
  localparam int FracBits   = brdf_pkg::AcosFracBits;
  localparam int BaseWidth  = brdf_pkg::AcosBaseWidth;   // ROM base, Q1.20
  localparam int DiffWidth  = brdf_pkg::AcosDiffWidth;   // ROM step, Q0.20
  localparam int IndexWidth = brdf_pkg::AcosIndexWidth;  // = OctWidth + SegBits
  localparam int OctWidth   = $clog2(UWidth);            // octave e, 0..UWidth-1
  localparam int NormWidth  = UWidth - 1;                // u normalised, leading one dropped
  // base * 2^FracBits + diff * frac, Q1.(20 + FracBits) unsigned: one bit above the wider term.
  localparam int ExtWidth   = ((BaseWidth > DiffWidth) ? BaseWidth : DiffWidth) + FracBits + 1;
  localparam int RoundShift = FracBits + brdf_pkg::AcosGuard;

  // ---- Stage 1: leading-one detect, normalise, ROM lookup -----------------------------------
  logic [OctWidth-1:0]   s1_octave;     // e
  logic [UWidth-1:0]     s1_norm_full;  // u << (13 - e): leading one at bit 13
  logic [NormWidth-1:0]  s1_norm;       // Q0.13, leading one dropped
  logic [IndexWidth-1:0] s1_index;      // {e, segment}
  logic [BaseWidth-1:0]  s1_rom_base;
  logic [DiffWidth-1:0]  s1_rom_diff;
  logic [FracBits-1:0]   s1_frac;       // position inside the segment, Q0.8
  logic                  unused_lead_bit;  // always 1 for u != 0: implied, not stored

  // The octave of a non-zero u (0 for u = 0, which stage 2 treats apart).
  brdf_lzc #(.Width(UWidth), .PosWidth(OctWidth)) u_lzc (
    .in_i (u_i),
    .pos_o(s1_octave)
  );
  assign s1_norm_full    = u_i << (OctWidth'(UWidth - 1) - s1_octave);
  assign s1_norm         = s1_norm_full[NormWidth-1:0];
  assign unused_lead_bit = s1_norm_full[UWidth-1];
  assign s1_index        = {s1_octave, s1_norm[NormWidth-1 -: SegBits]};  // {e, segment}
  assign s1_frac         = s1_norm[FracBits-1:0];

  // brdf_rom_pkg::TabAcos: {diff, base} at (octave, segment).
  brdf_rom #(.Table(brdf_rom_pkg::TabAcos)) u_rom (
    .addr_i(s1_index),
    .data_o({s1_rom_diff, s1_rom_base})
  );

  logic [BaseWidth-1:0] s1_base_d, s1_base_q;  // psi at the segment start, Q1.20
  logic [DiffWidth-1:0] s1_diff_d, s1_diff_q;  // psi step over the segment, Q0.20
  logic [FracBits-1:0]  s1_frac_d, s1_frac_q;  // position inside the segment, Q0.8
  logic                 s1_u_is_zero_d, s1_u_is_zero_q;  // u = 0: psi = 0

  always_comb begin
    s1_base_d   = en_i ? s1_rom_base : s1_base_q;
    s1_diff_d   = en_i ? s1_rom_diff : s1_diff_q;
    s1_frac_d   = en_i ? s1_frac     : s1_frac_q;
    s1_u_is_zero_d = en_i ? (u_i == '0) : s1_u_is_zero_q;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_base_q   <= '0;
      s1_diff_q   <= '0;
      s1_frac_q   <= '0;
      s1_u_is_zero_q <= 1'b0;
    end else begin
      s1_base_q   <= s1_base_d;
      s1_diff_q   <= s1_diff_d;
      s1_frac_q   <= s1_frac_d;
      s1_u_is_zero_q <= s1_u_is_zero_d;
    end
  end

  // ---- Stage 2: interpolate and round ---------------------------------------------------------
  logic [ExtWidth-1:0]        s2_ext;      // base * 2^8 + diff * frac, Q1.28 unsigned
  logic signed [ExtWidth:0]   s2_ext_s;    // the same with a 0 sign bit for brdf_round
  logic signed [PsiWidth:0]   s2_rounded;  // psi with its 0 sign bit, Q1.17
  logic [PsiWidth-1:0]        s2_psi;      // Q1.17 unsigned
  logic                       unused_rounded_sign;

  assign s2_ext = {{(ExtWidth - BaseWidth - FracBits){1'b0}}, s1_base_q, {FracBits{1'b0}}}
                + ExtWidth'(s1_diff_q) * ExtWidth'(s1_frac_q);
  assign s2_ext_s = $signed({1'b0, s2_ext});

  brdf_round #(
    .InWidth (ExtWidth + 1),
    .OutWidth(PsiWidth + 1),
    .Shift   (RoundShift)
  ) u_round (
    .in_i (s2_ext_s),
    .out_o(s2_rounded)
  );
  assign s2_psi              = s2_rounded[PsiWidth-1:0];
  assign unused_rounded_sign = s2_rounded[PsiWidth];  // 0: psi <= pi/2 fits PsiWidth unsigned

  logic [PsiWidth-1:0] s2_psi_d, s2_psi_q;  // Q1.17

  always_comb begin
    if (!en_i) begin
      s2_psi_d = s2_psi_q;
    end else if (s1_u_is_zero_q) begin
      s2_psi_d = '0;
    end else begin
      s2_psi_d = s2_psi;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s2_psi_q <= '0;
    end else begin
      s2_psi_q <= s2_psi_d;
    end
  end

  assign psi_o = s2_psi_q;
endmodule
