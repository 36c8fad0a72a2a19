// brdf_fai_pipe: t^n as 2^-L, L = n * (-log2 t) at a relative precision, in four pipelined
// stages; the datapath of brdf_faithful_core (linear tables: within one LSB) and of
// brdf_correct_core (quadratic tables accurate to eps, plus a rounding it decides itself).
//
// Bit for bit brdf::arch::fai_eval() (model/faithful.cpp) and cor_eval() (model/correct.cpp).
// With F = CosWidth - 2, Q = Frac, G = FaiGuard (10 = NWidth) and S = the g table's address bits:
//   stage 1: t = 2^-e * m, m in (1/2, 1]: p = leading one of t - 1, e = F - 1 - p (t = 1: e = F);
//            x = 2^F - (t << e) = 1 - m, Q0.F exact, 0 <= x < 1/2 (brdf_normalise);
//            g = GTable's interpolation at x[F-2:GR], x[GR-1:0] (brdf_interp) -> Q.Q, 1/ln2 .. 2
//   stage 2: l = e * 2^(Q+G) + round(x * g / 2^(F-G))                  -> -log2 t, Q.(Q+G)
//   stage 3: y = -round(n * l / 2^G)                                   -> -n log2 t, Q.Q, <= 0
//   stage 4: spec = 2^y by brdf_exp2 on ETable: rounded to Q1.15, or floor + up when override
// where GR = F - 1 - S. g(x) = -log2(1 - x) / x is smooth on [0, 1/2), so its table needs few
// segments; x is exact, so x * g keeps g's relative precision however small x is. ovr_i travels
// with its input down the pipeline to stage 4.
// Latency: FaiStages = CorStages = 4, fully pipelined; en_i low holds every stage.
// Multipliers: brdf_interp's for g and for 2^yf (one each, linear; two each, quadratic),
// (F-1) x GWidth (x * g), NWidth x LWidth (n * l).
// Formats: t_i Q1.F unsigned, 1..2^F (0: any output, the shell forces it to 0); n_i clamped;
// spec_o Q1.15 unsigned.
// Not guaranteed: table ids of -1 (knobs without tables in brdf_rom_pkg: elaboration fails on
// their zero widths); CosWidth below 12 (F < G).
module brdf_fai_pipe #(
  parameter int CosWidth = 16,  /// in_cos_i bits of the unit: t is Q1.(CosWidth - 2)
  parameter int GTable   = 0,   /// g(x) over [0, 1/2) at Q.Frac, a brdf_rom_pkg table
  parameter int ETable   = 0,   /// 2^u over [0, 1) at Q1.Frac, a brdf_rom_pkg table
  parameter int Frac     = 20   /// fraction bits of g, of L and of the exp2 table
) (
  input  logic                clk_i,   /// clock, rising edge
  input  logic                rst_ni,  /// asynchronous reset, active low
  input  logic                en_i,    /// advance the pipeline
  input  logic [CosWidth-2:0] t_i,     /// t, Q1.(CosWidth - 2) unsigned
  input  brdf_pkg::n_t        n_i,     /// n, NMin..NMax
  input  logic [1:0]          ovr_i,   /// {up, override}: the output's rounding, when known
  output brdf_pkg::spec_t     spec_o   /// t^n, Q1.15 unsigned
);
  localparam int F       = CosWidth - 2;
  localparam int Q       = Frac;
  localparam int G       = brdf_pkg::FaiGuard;
  localparam int NWidth  = brdf_pkg::NWidth;
  localparam int GBaseW  = brdf_rom_pkg::base_width(GTable);  // g table fields, unsigned
  localparam int GDiffW  = brdf_rom_pkg::diff_width(GTable);
  localparam int EWidth  = $clog2(F + 1);             // e, 0..F
  localparam int XWidth  = F - 1;                     // x < 1/2 at Q0.F
  localparam int GR      = XWidth - brdf_rom_pkg::addr_width(GTable);  // x below the g index
  localparam int GWidth  = ((GBaseW > GDiffW) ? GBaseW : GDiffW) + 1;  // base + interpolation
  localparam int XgWidth = XWidth + GWidth;           // x * g, Q.(F + Q)
  localparam int XgrW    = Q + G + 2;                 // round(x g) <= 2^(Q+G), with a 0 sign bit
  // l < F + 1 and L <= NMax (F + 1), as FaiDerived's l_w and y_w.
  localparam int LWidth  = Q + G + $clog2(F + 2);
  localparam int NlWidth = NWidth + LWidth;
  localparam int YWidth  = Q + $clog2(brdf_pkg::NMax * (F + 1) + 1) + 1;

  // ---- Stage 1: normalise, g(x) -----------------------------------------------------------------
  logic [EWidth-1:0]     s1_e;         // t = 2^-e * m
  logic [XWidth-1:0]     s1_x;         // x = 1 - m, Q0.F
  logic [GWidth-1:0]     s1_g;         // Q.Q
  logic [GWidth-1:0]     s1_g_d, s1_g_q;
  logic [XWidth-1:0]     s1_x_d, s1_x_q;
  logic [EWidth-1:0]     s1_e_d, s1_e_q;
  brdf_pkg::n_t          s1_n_d, s1_n_q;
  logic [1:0]            s1_ovr_d, s1_ovr_q;

  brdf_normalise #(.F(F)) u_norm (
    .t_i(t_i),
    .e_o(s1_e),
    .x_o(s1_x)
  );

  // g rises with x: unsigned fields.
  brdf_interp #(.Table(GTable), .RestBits(GR), .OutWidth(GWidth)) u_g (
    .addr_i (s1_x[XWidth-1:GR]),
    .rest_i (s1_x[GR-1:0]),
    .value_o(s1_g)
  );
  assign s1_g_d   = en_i ? s1_g : s1_g_q;
  assign s1_x_d   = en_i ? s1_x : s1_x_q;
  assign s1_e_d   = en_i ? s1_e : s1_e_q;
  assign s1_n_d   = en_i ? n_i : s1_n_q;
  assign s1_ovr_d = en_i ? ovr_i : s1_ovr_q;

  // ---- Stage 2: l = e + x g = -log2 t -----------------------------------------------------------
  logic [XgWidth-1:0]      s2_xg;   // Q.(F + Q)
  logic signed [XgrW-1:0]  s2_xgr;  // Q.(Q + G), >= 0
  logic [LWidth-1:0]       s2_l;
  logic [LWidth-1:0]       s2_d, s2_q;
  brdf_pkg::n_t            s2_n_d, s2_n_q;
  logic [1:0]              s2_ovr_d, s2_ovr_q;
  logic                    unused_xgr_sign;

  assign s2_xg = XgWidth'(s1_x_q) * XgWidth'(s1_g_q);
  brdf_round #(.InWidth(XgWidth + 1), .OutWidth(XgrW), .Shift(F - G)) u_xgrnd (
    .in_i ($signed({1'b0, s2_xg})),
    .out_o(s2_xgr)
  );
  assign unused_xgr_sign = s2_xgr[XgrW-1];
  assign s2_l     = LWidth'({s1_e_q, {(Q + G){1'b0}}}) + LWidth'(s2_xgr[XgrW-2:0]);
  assign s2_d     = en_i ? s2_l : s2_q;
  assign s2_n_d   = en_i ? s1_n_q : s2_n_q;
  assign s2_ovr_d = en_i ? s1_ovr_q : s2_ovr_q;

  // ---- Stage 3: y = -round(n l) -----------------------------------------------------------------
  logic [NlWidth-1:0]       s3_nl;  // Q.(Q + G)
  logic signed [YWidth-1:0] s3_big_l;
  logic signed [YWidth-1:0] s3_d, s3_q;
  logic [1:0]               s3_ovr_d, s3_ovr_q;

  assign s3_nl = NlWidth'(s2_n_q) * NlWidth'(s2_q);
  brdf_round #(.InWidth(NlWidth + 1), .OutWidth(YWidth), .Shift(G)) u_lrnd (
    .in_i ($signed({1'b0, s3_nl})),
    .out_o(s3_big_l)
  );
  assign s3_d     = en_i ? -s3_big_l : s3_q;
  assign s3_ovr_d = en_i ? s2_ovr_q : s3_ovr_q;

  // ---- Stage 4: exp2 (the shared back end), its rounding overridden where ovr says ---------
  brdf_pkg::spec_t s4_spec, s4_d, s4_q;
  brdf_exp2 #(.Table(ETable), .Frac(Frac), .YWidth(YWidth)) u_exp2 (
    .y_i   (s3_q),
    .ovr_i (s3_ovr_q[0]),
    .up_i  (s3_ovr_q[1]),
    .spec_o(s4_spec)
  );
  assign s4_d = en_i ? s4_spec : s4_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_g_q   <= '0;
      s1_x_q   <= '0;
      s1_e_q   <= '0;
      s1_n_q   <= '0;
      s1_ovr_q <= '0;
      s2_q     <= '0;
      s2_n_q   <= '0;
      s2_ovr_q <= '0;
      s3_q     <= '0;
      s3_ovr_q <= '0;
      s4_q     <= '0;
    end else begin
      s1_g_q   <= s1_g_d;
      s1_x_q   <= s1_x_d;
      s1_e_q   <= s1_e_d;
      s1_n_q   <= s1_n_d;
      s1_ovr_q <= s1_ovr_d;
      s2_q     <= s2_d;
      s2_n_q   <= s2_n_d;
      s2_ovr_q <= s2_ovr_d;
      s3_q     <= s3_d;
      s3_ovr_q <= s3_ovr_d;
      s4_q     <= s4_d;
    end
  end

  assign spec_o = s4_q;
endmodule
