// brdf_correct_core: t^n rounded to the nearest Q1.15 code (ties up) for every n and input code,
// as faithful's 2^-L, L = n * (-log2 t), made accurate to eps, plus a tie detector and a table
// of the inputs within eps of a midpoint (why it is complete: model/correct.hpp).
//
// Bit for bit brdf::arch::cor_eval() (model/correct.cpp). With F = CosWidth - 2, Q = Frac,
// G = FaiGuard and S = LogBits:
//   stage 1: t = 2^-e * m, x = 1 - m (Q0.F, exact) as brdf_faithful_core;
//            g = brdf_quad(gT, x[F-2:GR], x[GR-1:0]), Q.Q;
//            ovr, up: a tie (n = 2^i, t = 2^(F - 16/n) x odd: up) or a table entry (its bit)
//   stage 2: l = e * 2^(Q+G) + round(x * g / 2^(F-G))                  -> -log2 t, Q.(Q+G)
//   stage 3: y = -round(n * l / 2^G)                                   -> -n log2 t, Q.Q, <= 0
//   stage 4: y = yi + yf; e2 = brdf_quad(expT, yf[Q-1:ER], yf[ER-1:0]) (2^yf, Q1.Q);
//            spec = 0 if y < 2^E2lMinExp, else floor(e2 / 2^sh) + (ovr ? up : the round bit),
//            sh = Q - 15 - yi
// where GR = F - 1 - LogBits and ER = Q - ExpBits.
// Latency: CorStages = 4, fully pipelined; en_i low holds every stage.
// Multipliers: two in each brdf_quad (g, exp2), (F-1) x GWidth (x * g), NWidth x LWidth (n * l).
// Formats: t_i Q1.F unsigned, 1..2^F (0: any output, the shell forces it to 0); n_i clamped;
// spec_o Q1.15 unsigned.
// Not guaranteed: knobs without tables in brdf_rom_pkg (the table ids are then -1 and
// elaboration fails on their zero widths).
module brdf_correct_core #(
  parameter int CosWidth = 16,  /// in_cos_i bits of the unit: t is Q1.(CosWidth - 2)
  parameter int LogBits  = 8,   /// g table: 2^LogBits quadratic segments over x in [0, 1/2)
  parameter int ExpBits  = 8,   /// exp2 table: 2^ExpBits quadratic segments over [0, 1)
  parameter int Frac     = 36   /// fraction bits of g, of L and of the exp2 table
) (
  input  logic                clk_i,   /// clock, rising edge
  input  logic                rst_ni,  /// asynchronous reset, active low
  input  logic                en_i,    /// advance the pipeline
  input  logic [CosWidth-2:0] t_i,     /// t, Q1.(CosWidth - 2) unsigned
  input  brdf_pkg::n_t        n_i,     /// n, NMin..NMax
  output brdf_pkg::spec_t     spec_o   /// t^n, Q1.15 unsigned, correctly rounded
);
  localparam int F       = CosWidth - 2;
  localparam int Q       = Frac;
  localparam int G       = brdf_pkg::FaiGuard;
  localparam int NWidth  = brdf_pkg::NWidth;
  localparam int GTable  = brdf_rom_pkg::cor_g_table(LogBits, Frac);
  localparam int ETable  = brdf_rom_pkg::cor_exp_table(ExpBits, Frac);
  localparam int XTable  = brdf_rom_pkg::cor_exc_table(CosWidth, LogBits, ExpBits, Frac);
  localparam int EWidth  = $clog2(F + 1);             // e, 0..F
  localparam int XWidth  = F - 1;                     // x < 1/2 at Q0.F
  localparam int GR      = F - 1 - LogBits;           // bits of x below the g index
  localparam int GWidth  = brdf_rom_pkg::base_width(GTable) + 1;  // c0 + the interpolated rest
  localparam int XgWidth = XWidth + GWidth;           // x * g, Q.(F + Q)
  localparam int XgrW    = Q + G + 2;                 // round(x g) <= 2^(Q+G), with a 0 sign bit
  localparam int LWidth  = Q + G + $clog2(F + 2);     // l < F + 1, as CorDerived's l_w
  localparam int NlWidth = NWidth + LWidth;
  localparam int YWidth  = Q + $clog2(brdf_pkg::NMax * (F + 1) + 1) + 1;

  // ---- Stage 1: normalise, g(x), the tie detector and the exception table --------------------
  logic [EWidth-1:0]     s1_e;         // t = 2^-e * m
  logic [XWidth-1:0]     s1_x;         // x = 1 - m, Q0.F
  logic [GWidth-1:0]     s1_g;         // Q.Q
  logic [GWidth-1:0]     s1_g_d, s1_g_q;
  logic [XWidth-1:0]     s1_x_d, s1_x_q;
  logic [EWidth-1:0]     s1_e_d, s1_e_q;
  brdf_pkg::n_t          s1_n_d, s1_n_q;
  logic [1:0]            s1_ovr;       // {up, override}: the rounding of a tie or a table entry
  logic [1:0]            s1_ovr_d, s1_ovr_q;

  brdf_normalise #(.F(F)) u_norm (
    .t_i(t_i),
    .e_o(s1_e),
    .x_o(s1_x)
  );

  brdf_quad #(.Table(GTable), .RestBits(GR), .OutWidth(GWidth)) u_g (
    .addr_i (s1_x[XWidth-1:GR]),
    .rest_i (s1_x[GR-1:0]),
    .value_o(s1_g)
  );

  // Ties: t^n is on a midpoint iff n = 2^i and t = 2^a x odd, a = F - 16/n >= 0; they round up.
  logic [4:0] s1_tie;
  for (genvar i = 0; i < 5; i++) begin : gen_tie
    localparam int A = F - 16 / (2 ** i);
    if (A >= 0) begin : gen_on
      assign s1_tie[i] = (n_i == NWidth'(2 ** i)) && t_i[A] &&
                         ((t_i & (F + 1)'((2 ** A) - 1)) == '0);
    end else begin : gen_off
      assign s1_tie[i] = 1'b0;
    end
  end
  // The table: one equality compare per entry against its {n, t} constant.
  localparam int XRows  = brdf_rom_pkg::row_count(XTable);
  localparam int XWord  = brdf_rom_pkg::word_width(XTable);  // {up, n, t}
  localparam int XPer   = brdf_rom_pkg::chunk_words(XTable);
  localparam int XBase  = brdf_rom_pkg::chunk_base(XTable);
  logic [XRows:0] s1_hit, s1_hit_up;  // bit XRows: none (a table may be empty)
  assign s1_hit[XRows]    = 1'b0;
  assign s1_hit_up[XRows] = 1'b0;
  for (genvar j = 0; j < XRows; j++) begin : gen_exc
    localparam logic [brdf_rom_pkg::ChunkBits-1:0] Data = brdf_rom_pkg::chunk(XBase + j / XPer);
    localparam logic [XWord-1:0] Entry = Data[(j % XPer)*XWord +: XWord];
    assign s1_hit[j]    = {n_i, t_i} == Entry[XWord-2:0];
    assign s1_hit_up[j] = s1_hit[j] && Entry[XWord-1];
  end
  assign s1_ovr = {(|s1_tie) || (|s1_hit_up), (|s1_tie) || (|s1_hit)};

  assign s1_g_d   = en_i ? s1_g : s1_g_q;
  assign s1_x_d   = en_i ? s1_x : s1_x_q;
  assign s1_e_d   = en_i ? s1_e : s1_e_q;
  assign s1_n_d   = en_i ? n_i : s1_n_q;
  assign s1_ovr_d = en_i ? s1_ovr : s1_ovr_q;

  // ---- Stage 2: l = e + x g = -log2 t ------------------------------------------------------------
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

  // ---- Stage 3: y = -round(n l) -------------------------------------------------------------------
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

  // ---- Stage 4: 2^y, rounded or overridden -------------------------------------------------------
  localparam int ER        = Q - ExpBits;   // bits of y's fraction below the exp index
  localparam int YiWidth   = YWidth - Q;    // floor(y)
  localparam int SWidth    = $clog2(Q + 3); // shift Q - 15 - yi, 0..Q + 2
  localparam int E2Width   = brdf_rom_pkg::base_width(ETable) + 1;  // 2^yf, Q1.Q
  localparam int OutWidth  = brdf_pkg::OutWidth;
  localparam int MinExpMag = -brdf_pkg::E2lMinExp;
  localparam logic signed [YWidth-1:0] MinY = -($signed(YWidth'(MinExpMag)) <<< Q);

  logic                      s4_under;  // y < E2lMinExp: 2^y rounds to 0
  logic [YiWidth-1:0]        s4_yi;
  logic [SWidth-1:0]         s4_shift;
  logic [E2Width-1:0]        s4_e2, s4_floor;
  logic                      s4_round;  // the bit below the output LSB
  logic                      s4_up;
  logic [E2Width-1:0]        s4_sum;
  logic [YiWidth-SWidth-1:0] unused_yi_msbs;
  logic [E2Width-OutWidth-1:0] unused_spec_msbs;
  brdf_pkg::spec_t           s4_spec, s4_d, s4_q;

  assign s4_under       = s3_q < MinY;
  assign s4_yi          = s3_q[YWidth-1:Q];
  assign unused_yi_msbs = s4_yi[YiWidth-1:SWidth];
  assign s4_shift       = SWidth'(Q - brdf_pkg::OutFrac) - s4_yi[SWidth-1:0];  // modulo 2^SWidth
  brdf_quad #(.Table(ETable), .RestBits(ER), .OutWidth(E2Width)) u_exp (
    .addr_i (s3_q[Q-1:ER]),
    .rest_i (s3_q[ER-1:0]),
    .value_o(s4_e2)
  );
  assign s4_floor = s4_e2 >> s4_shift;
  assign s4_round = s4_e2[s4_shift - SWidth'(1)];
  assign s4_up    = s3_ovr_q[0] ? s3_ovr_q[1] : s4_round;
  assign s4_sum   = s4_floor + E2Width'(s4_up);
  assign unused_spec_msbs = s4_sum[E2Width-1:OutWidth];
  assign s4_spec  = s4_under ? '0 : s4_sum[OutWidth-1:0];
  assign s4_d     = en_i ? s4_spec : s4_q;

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
