// brdf_core: the paper's structural scheme with an angle input, cos^n(psi) ~ (A*psi + B)*psi + C.
//
// Bit for bit the second half of brdf::eval_trace() (model/golden.cpp):
//   A  = A1*n + A0, B = slope[i]*n + icpt[i] (i = B(n) interval)       Q.16 signed
//   s1 = A*psi + B*2^17                       S1Width bits              Q.33 signed
//   h1 = round_shift(s1, S1Frac - H1Frac)     H1Width bits              Q.20 signed
//   s2 = h1*psi + C*2^(S2Frac - CoefFrac)     S2Width bits              Q.37 signed
//   f  = round_shift(s2, S2Frac - OutFrac)    FWidth bits               Q.15 signed
//   spec = zero ? 0 : clamp(f, 0, 1.0)        OutWidth bits             Q1.15 unsigned
// Every width comes from brdf_pkg, derived in the model from worst-case bounds over legal n and
// psi, so no intermediate can overflow; psi is extended with a 0 sign bit for signed multiplies.
//
// Latency: brdf_pkg::CoreStages = 3 register stages, fully pipelined (one input per cycle):
//   stage 1 (s1_): B(n) interval table, A(n) and B(n) multiply-adds -> A, B (with psi, zero)
//   stage 2 (s2_): h1 = round(A*psi + B)                              -> h1 (with psi, zero)
//   stage 3 (s3_): f = round(h1*psi + C), clamp to [0, 1.0], zero     -> spec
// Inputs in cycle c (en_i high at the end of cycles c, c + 1, c + 2) give spec_o in cycle c + 3.
// en_i low holds every register (global stall); nothing is combinational from input to output.
// Reset clears every register, with the zero side-band set: spec_o is 0 from reset until the
// first input reaches stage 3 (the reset contents are not evaluated as psi = 0, n = 0).
// Formats: psi_i Q1.17 unsigned (0..pi/2); n_i unsigned integer, already clamped to 1..1000;
// spec_o Q1.15 unsigned, 0..32768 (= 1.0).
// Not guaranteed: results for n outside 1..1000 or psi above pi/2 (the widths assume them);
// validity tracking (the caller carries valid bits alongside).
module brdf_core (
  input  logic                          clk_i,   /// clock, rising edge
  input  logic                          rst_ni,  /// asynchronous reset, active low
  input  logic                          en_i,    /// advance the pipeline; low holds all stages
  input  logic [brdf_pkg::PsiWidth-1:0] psi_i,   /// angle psi, Q1.17 unsigned, 0..pi/2
  input  logic [brdf_pkg::NWidth-1:0]   n_i,     /// specular exponent, clamped to 1..1000
  input  logic                          zero_i,  /// force spec_o to 0 (cos <= 0); travels along
  output logic [brdf_pkg::OutWidth-1:0] spec_o   /// cos^n approximation, Q1.15 unsigned
);
  localparam int PsiWidth   = brdf_pkg::PsiWidth;
  localparam int NWidth     = brdf_pkg::NWidth;
  localparam int OutWidth   = brdf_pkg::OutWidth;
  localparam int AWidth     = brdf_pkg::AWidth;
  localparam int BWidth     = brdf_pkg::BWidth;
  localparam int BCoefWidth = brdf_pkg::BCoefWidth;
  localparam int CWidth     = brdf_pkg::CWidth;
  localparam int S1Width    = brdf_pkg::S1Width;
  localparam int H1Width    = brdf_pkg::H1Width;
  localparam int S2Width    = brdf_pkg::S2Width;
  localparam int FWidth     = brdf_pkg::FWidth;
  localparam int PsiFrac    = brdf_pkg::PsiFrac;
  localparam int CShift     = brdf_pkg::S2Frac - brdf_pkg::CoefFrac;  // C at Q.S2Frac
  localparam int H1Shift    = brdf_pkg::S1Frac - brdf_pkg::H1Frac;    // s1 -> h1
  localparam int FShift     = brdf_pkg::S2Frac - brdf_pkg::OutFrac;   // s2 -> f

  // Fit constants, Q.16 signed, at the width of the value they build.
  localparam logic signed [AWidth-1:0] A1Coef = AWidth'(brdf_pkg::A1);
  localparam logic signed [AWidth-1:0] A0Coef = AWidth'(brdf_pkg::A0);
  localparam logic signed [CWidth-1:0] CCoef  = CWidth'(brdf_pkg::C);
  // 1.0 at Q.15, at f's width for the clamp.
  localparam logic signed [FWidth-1:0] FOne   = FWidth'(2 ** brdf_pkg::OutFrac);
  localparam logic [OutWidth-1:0]      OutOne = OutWidth'(2 ** brdf_pkg::OutFrac);

  // ---- Stage 1: A(n) = A1*n + A0, B(n) = slope*n + icpt ---------------------------------------
  logic [BCoefWidth-1:0]       s1_slope;     // Q.16 signed
  logic [BCoefWidth-1:0]       s1_icpt;      // Q.16 signed
  logic signed [AWidth-1:0]    s1_n_a;       // n zero-extended, integer
  logic signed [BWidth-1:0]    s1_n_b;       // n zero-extended, integer
  logic signed [AWidth-1:0]    s1_a;         // Q.16
  logic signed [BWidth-1:0]    s1_b;         // Q.16
  logic [1:0]                  unused_interval;  // B(n) piece: the table's fields suffice

  brdf_bcoef_rom u_bcoef (
    .n_i       (n_i),
    .interval_o(unused_interval),
    .slope_o   (s1_slope),
    .icpt_o    (s1_icpt)
  );

  assign s1_n_a = $signed({{(AWidth - NWidth){1'b0}}, n_i});
  assign s1_n_b = $signed({{(BWidth - NWidth){1'b0}}, n_i});
  assign s1_a   = A1Coef * s1_n_a + A0Coef;
  // BWidth = BCoefWidth in the package: the table fields are used at B's width directly.
  assign s1_b   = $signed(s1_slope) * s1_n_b + $signed(s1_icpt);

  logic signed [AWidth-1:0] s1_a_d, s1_a_q;      // Q.16
  logic signed [BWidth-1:0] s1_b_d, s1_b_q;      // Q.16
  logic [PsiWidth-1:0]      s1_psi_d, s1_psi_q;  // Q1.17
  logic                     s1_zero_d, s1_zero_q;

  always_comb begin
    s1_a_d    = en_i ? s1_a   : s1_a_q;
    s1_b_d    = en_i ? s1_b   : s1_b_q;
    s1_psi_d  = en_i ? psi_i  : s1_psi_q;
    s1_zero_d = en_i ? zero_i : s1_zero_q;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_a_q    <= '0;
      s1_b_q    <= '0;
      s1_psi_q  <= '0;
      s1_zero_q <= 1'b1;  // reset contents give spec 0, not f(psi = 0)
    end else begin
      s1_a_q    <= s1_a_d;
      s1_b_q    <= s1_b_d;
      s1_psi_q  <= s1_psi_d;
      s1_zero_q <= s1_zero_d;
    end
  end

  // ---- Stage 2: h1 = round(A*psi + B*2^17) --------------------------------------------------
  logic signed [S1Width-1:0] s2_a_ext;    // A, sign-extended
  logic signed [S1Width-1:0] s2_psi_ext;  // psi with 0 sign bit
  logic signed [S1Width-1:0] s2_b_ext;    // B * 2^PsiFrac: B aligned to Q.33
  logic signed [S1Width-1:0] s2_s1;       // Q.33
  logic signed [H1Width-1:0] s2_h1;       // Q.20

  assign s2_a_ext   = $signed({{(S1Width - AWidth){s1_a_q[AWidth-1]}}, s1_a_q});
  assign s2_psi_ext = $signed({{(S1Width - PsiWidth){1'b0}}, s1_psi_q});
  assign s2_b_ext   = $signed({{(S1Width - BWidth - PsiFrac){s1_b_q[BWidth-1]}}, s1_b_q,
                               {PsiFrac{1'b0}}});
  assign s2_s1      = s2_a_ext * s2_psi_ext + s2_b_ext;

  brdf_round #(
    .InWidth (S1Width),
    .OutWidth(H1Width),
    .Shift   (H1Shift)
  ) u_round_h1 (
    .in_i (s2_s1),
    .out_o(s2_h1)
  );

  logic signed [H1Width-1:0] s2_h1_d, s2_h1_q;    // Q.20
  logic [PsiWidth-1:0]       s2_psi_d, s2_psi_q;  // Q1.17
  logic                      s2_zero_d, s2_zero_q;

  always_comb begin
    s2_h1_d   = en_i ? s2_h1     : s2_h1_q;
    s2_psi_d  = en_i ? s1_psi_q  : s2_psi_q;
    s2_zero_d = en_i ? s1_zero_q : s2_zero_q;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s2_h1_q   <= '0;
      s2_psi_q  <= '0;
      s2_zero_q <= 1'b1;
    end else begin
      s2_h1_q   <= s2_h1_d;
      s2_psi_q  <= s2_psi_d;
      s2_zero_q <= s2_zero_d;
    end
  end

  // ---- Stage 3: f = round(h1*psi + C), clamp to [0, 1.0] -------------------------------------
  logic signed [S2Width-1:0] s3_h1_ext;   // h1, sign-extended
  logic signed [S2Width-1:0] s3_psi_ext;  // psi with 0 sign bit
  logic signed [S2Width-1:0] s3_c_ext;    // C * 2^CShift: C aligned to Q.37
  logic signed [S2Width-1:0] s3_s2;       // Q.37
  logic signed [FWidth-1:0]  s3_f;        // Q.15, before the clamp

  assign s3_h1_ext  = $signed({{(S2Width - H1Width){s2_h1_q[H1Width-1]}}, s2_h1_q});
  assign s3_psi_ext = $signed({{(S2Width - PsiWidth){1'b0}}, s2_psi_q});
  assign s3_c_ext   = $signed({{(S2Width - CWidth - CShift){CCoef[CWidth-1]}}, CCoef,
                               {CShift{1'b0}}});
  assign s3_s2      = s3_h1_ext * s3_psi_ext + s3_c_ext;

  brdf_round #(
    .InWidth (S2Width),
    .OutWidth(FWidth),
    .Shift   (FShift)
  ) u_round_f (
    .in_i (s3_s2),
    .out_o(s3_f)
  );

  logic [OutWidth-1:0] s3_f_low;  // f's low bits: f itself when 0 <= f <= 1.0
  logic                s3_f_neg;  // f below 0
  logic [OutWidth-1:0] s3_spec_d, s3_spec_q;  // Q1.15 unsigned

  assign s3_f_low = s3_f[OutWidth-1:0];
  assign s3_f_neg = s3_f[FWidth-1];

  always_comb begin
    if (!en_i) begin
      s3_spec_d = s3_spec_q;
    end else if (s2_zero_q || s3_f_neg) begin
      s3_spec_d = '0;  // cos <= 0, or f below 0
    end else if (s3_f > FOne) begin
      s3_spec_d = OutOne;  // above 1.0
    end else begin
      s3_spec_d = s3_f_low;  // 0 <= f <= 1.0 fits OutWidth unsigned
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s3_spec_q <= '0;
    end else begin
      s3_spec_q <= s3_spec_d;
    end
  end

  assign spec_o = s3_spec_q;
endmodule
