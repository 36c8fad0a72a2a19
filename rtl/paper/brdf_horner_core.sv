// brdf_horner_core: the paper's datapath. brdf_acos, then f = (A*x + B)*x + C with A, B, C and
// the Horner variable x chosen per n (and psi) by the parent: the paper's fits (brdf_paper_coef),
// the eq. 3.5 or minimax ROM, or segmented's select.
//
// Bit for bit brdf::horner_core() (model/horner.hpp) after brdf::acos_psi_code():
//   u = 1.0 - t (Q0.14); psi = brdf_acos(u)                   stages 1-2   Q1.17
//   stage 3 (s1_): A, B, C, x = sel_*_i(sel_n_o, sel_psi_o)              Q.16 signed, Q1.17
//   stage 4 (s2_): h1 = round(A*x + B*2^17, S1Frac - H1Frac)             Q.20 signed
//   stage 5 (s3_): f = round(h1*x + C*2^21, S2Frac - OutFrac), clamp to [0, 1.0]   Q1.15
// Every width is brdf_pkg's, derived in the model from the paper's worst case; the model checks
// that every entry of every other coefficient source keeps them.
// ZeroPastVertex = 1 adds minimax's rule: f = 0 where 2*A*x + B*2^17 >= 0, i.e. at and past
// the parabola's vertex, so an upward-opening parabola cannot rise again (the slope's sign is
// taken in stage 4 from the A*x product already there: one adder, no ROM field).
// Latency: AcosStages + CoreStages = 5, fully pipelined; en_i low holds every stage.
// Combinational: sel_*_i -> stage-3 registers only; sel_n_o and sel_psi_o are registers.
// Reset clears every register (the shell forces the output of reset contents to 0).
// Formats: t_i Q1.14 unsigned, 1..16384 (0: any output, the shell forces it to 0); n_i clamped;
// spec_o Q1.15 unsigned.
module brdf_horner_core #(
  parameter int ZeroPastVertex = 0  /// 1: f = 0 at and past the vertex (minimax)
) (
  input  logic                          clk_i,      /// clock, rising edge
  input  logic                          rst_ni,     /// asynchronous reset, active low
  input  logic                          en_i,       /// advance the pipeline
  input  logic [brdf_pkg::CosFrac:0]    t_i,        /// t, Q1.14 unsigned
  input  brdf_pkg::n_t                  n_i,        /// n, NMin..NMax
  output brdf_pkg::n_t                  sel_n_o,    /// stage 3: n, to the coefficient source
  output brdf_pkg::psi_t                sel_psi_o,  /// stage 3: psi, Q1.17 unsigned
  input  logic [brdf_pkg::AWidth-1:0]   sel_a_i,    /// stage 3: A, Q.16 signed
  input  logic [brdf_pkg::BWidth-1:0]   sel_b_i,    /// stage 3: B, Q.16 signed
  input  logic [brdf_pkg::CWidth-1:0]   sel_c_i,    /// stage 3: C, Q.16 signed
  input  brdf_pkg::psi_t                sel_x_i,    /// stage 3: Horner variable x, Q1.17
  output brdf_pkg::spec_t               spec_o      /// approximation of t^n, Q1.15 unsigned
);
  localparam int CosFrac    = brdf_pkg::CosFrac;
  localparam int NWidth     = brdf_pkg::NWidth;
  localparam int UWidth     = brdf_pkg::UWidth;
  localparam int PsiWidth   = brdf_pkg::PsiWidth;
  localparam int OutWidth   = brdf_pkg::OutWidth;
  localparam int AWidth     = brdf_pkg::AWidth;
  localparam int BWidth     = brdf_pkg::BWidth;
  localparam int CWidth     = brdf_pkg::CWidth;
  localparam int S1Width    = brdf_pkg::S1Width;
  localparam int H1Width    = brdf_pkg::H1Width;
  localparam int S2Width    = brdf_pkg::S2Width;
  localparam int FWidth     = brdf_pkg::FWidth;
  localparam int PsiFrac    = brdf_pkg::PsiFrac;
  localparam int AcosStages = brdf_pkg::AcosStages;
  localparam int CShift     = brdf_pkg::S2Frac - brdf_pkg::CoefFrac;  // C at Q.S2Frac
  localparam int H1Shift    = brdf_pkg::S1Frac - brdf_pkg::H1Frac;    // s1 -> h1
  localparam int FShift     = brdf_pkg::S2Frac - brdf_pkg::OutFrac;   // s2 -> f
  localparam int TWidth     = CosFrac + 1;
  localparam logic [TWidth-1:0]        TOne   = TWidth'(2 ** CosFrac);           // 1.0, Q1.14
  localparam logic signed [FWidth-1:0] FOne   = FWidth'(2 ** brdf_pkg::OutFrac);  // 1.0, Q.15
  localparam logic [OutWidth-1:0]      OutOne = OutWidth'(2 ** brdf_pkg::OutFrac);

  // ---- Stages 1-2: arccos, with n alongside ----------------------------------------------------
  logic [CosFrac:0]             u_full;        // 1.0 - t
  logic                         unused_u_msb;  // u >= 1.0 only for t = 0, forced to 0 anyway
  brdf_pkg::psi_t               psi;
  logic [AcosStages*NWidth-1:0] n_d, n_q;      // n in stages 1 and 2

  assign u_full       = TOne - t_i;
  assign unused_u_msb = u_full[CosFrac];
  brdf_acos u_acos (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (en_i),
    .u_i   (u_full[UWidth-1:0]),
    .psi_o (psi)
  );
  assign n_d = en_i ? {n_q[(AcosStages-1)*NWidth-1:0], n_i} : n_q;

  // ---- Stage 3: the parent's coefficient select ----------------------------------------------
  logic [AWidth-1:0]   s1_a_d, s1_a_q;  // A, Q.16 signed
  logic [BWidth-1:0]   s1_b_d, s1_b_q;  // B, Q.16 signed
  logic [CWidth-1:0]   s1_c_d, s1_c_q;  // C, Q.16 signed
  logic [PsiWidth-1:0] s1_x_d, s1_x_q;  // x, Q1.17 unsigned

  assign sel_n_o   = n_q[AcosStages*NWidth-1 -: NWidth];
  assign sel_psi_o = psi;
  assign s1_a_d    = en_i ? sel_a_i : s1_a_q;
  assign s1_b_d    = en_i ? sel_b_i : s1_b_q;
  assign s1_c_d    = en_i ? sel_c_i : s1_c_q;
  assign s1_x_d    = en_i ? sel_x_i : s1_x_q;

  // ---- Stage 4: h1 = round(A*x + B*2^17) -----------------------------------------------------
  logic signed [S1Width-1:0] s2_ax;   // A*x, Q.33
  logic signed [S1Width-1:0] s2_bsh;  // B*2^17, Q.33
  logic signed [S1Width-1:0] s2_s1;
  logic signed [H1Width-1:0] s2_h1;
  logic signed [H1Width-1:0] s2_h1_d, s2_h1_q;
  logic [CWidth-1:0]         s2_c_d, s2_c_q;
  logic [PsiWidth-1:0]       s2_x_d, s2_x_q;
  logic                      s2_past_q;  // at or past the vertex: f = 0

  assign s2_ax  = $signed({{(S1Width - AWidth){s1_a_q[AWidth-1]}}, s1_a_q}) *
                  $signed({{(S1Width - PsiWidth){1'b0}}, s1_x_q});
  assign s2_bsh = $signed({{(S1Width - BWidth){s1_b_q[BWidth-1]}}, s1_b_q}) <<< PsiFrac;
  assign s2_s1  = s2_ax + s2_bsh;
  brdf_round #(.InWidth(S1Width), .OutWidth(H1Width), .Shift(H1Shift)) u_h1 (
    .in_i (s2_s1),
    .out_o(s2_h1)
  );
  assign s2_h1_d = en_i ? s2_h1 : s2_h1_q;
  assign s2_c_d  = en_i ? s1_c_q : s2_c_q;
  assign s2_x_d  = en_i ? s1_x_q : s2_x_q;

  if (ZeroPastVertex != 0) begin : gen_vertex
    // q'(x) * 2^33 = 2*A*x + B*2^17, one bit wider than s1 so it cannot wrap.
    logic signed [S1Width:0] slope;
    logic                    past_d, past_q;

    assign slope  = $signed({s2_ax, 1'b0}) + $signed({s2_bsh[S1Width-1], s2_bsh});
    assign past_d = en_i ? !slope[S1Width] : past_q;
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        past_q <= 1'b0;
      end else begin
        past_q <= past_d;
      end
    end
    assign s2_past_q = past_q;
  end else begin : gen_no_vertex
    assign s2_past_q = 1'b0;
  end

  // ---- Stage 5: f = round(h1*x + C*2^21), clamp ----------------------------------------------
  logic signed [S2Width-1:0]  s3_s2;
  logic signed [FWidth-1:0]   s3_f;
  logic [OutWidth-1:0]        s3_d, s3_q;
  logic                       s3_f_neg;  // f below 0: the tail past the parabola's root
  logic [OutWidth-1:0]        s3_f_low;  // f's low bits, used only when 0 <= f <= 1.0
  logic [FWidth-OutWidth-2:0] unused_f_mid;

  assign s3_f_neg     = s3_f[FWidth-1];
  assign s3_f_low     = s3_f[OutWidth-1:0];
  assign unused_f_mid = s3_f[FWidth-2:OutWidth];

  assign s3_s2 = $signed({{(S2Width - H1Width){s2_h1_q[H1Width-1]}}, s2_h1_q}) *
                     $signed({{(S2Width - PsiWidth){1'b0}}, s2_x_q}) +
                 ($signed({{(S2Width - CWidth){s2_c_q[CWidth-1]}}, s2_c_q}) <<< CShift);
  brdf_round #(.InWidth(S2Width), .OutWidth(FWidth), .Shift(FShift)) u_f (
    .in_i (s3_s2),
    .out_o(s3_f)
  );
  always_comb begin
    if (!en_i) begin
      s3_d = s3_q;
    end else if (s3_f_neg || s2_past_q) begin
      s3_d = '0;
    end else if (s3_f > FOne) begin
      s3_d = OutOne;
    end else begin
      s3_d = s3_f_low;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      n_q     <= '0;
      s1_a_q  <= '0;
      s1_b_q  <= '0;
      s1_c_q  <= '0;
      s1_x_q  <= '0;
      s2_h1_q <= '0;
      s2_c_q  <= '0;
      s2_x_q  <= '0;
      s3_q    <= '0;
    end else begin
      n_q     <= n_d;
      s1_a_q  <= s1_a_d;
      s1_b_q  <= s1_b_d;
      s1_c_q  <= s1_c_d;
      s1_x_q  <= s1_x_d;
      s2_h1_q <= s2_h1_d;
      s2_c_q  <= s2_c_d;
      s2_x_q  <= s2_x_d;
      s3_q    <= s3_d;
    end
  end

  assign spec_o = s3_q;
endmodule
