// brdf_e2l_core: t^n = exp2(n * log2 t), two base + difference tables with linear
// interpolation, as a GPU special-function unit computes pow; the architecture with knobs.
//
// Bit for bit brdf::arch::e2l_eval() (model/e2l.cpp). With F = CosWidth - 2 and Q = Frac:
//   stage 1: t = 2^e * (1 + f): leading one at bit p, e = p - F, f Q0.F;
//            L = e + logT[f[F-1:LR]] + round(dlog * f[LR-1:0] / 2^LR)   -> L Q.Q signed, <= 0
//   stage 2: y = n * L                                                   -> y Q.Q signed, <= 0
//   stage 3: y = yi + yf (yi = floor y); y < E2lMinExp -> 0; else
//            e2 = expT[yf[Q-1:ER]] + round(dexp * yf[ER-1:0] / 2^ER)     (Q1.Q, 1..2)
//            spec = round(e2 / 2^(Q - 15 - yi))                          -> spec Q1.15
// where LR = F - LogBits and ER = Q - ExpBits. The tables are brdf_rom_pkg's (one per distinct
// (LogBits, Frac) and (ExpBits, Frac)), and every width below follows from the four knobs and the
// tables' field widths, the way model/e2l.cpp derives them (E2lDerived).
// Latency: E2lStages = 3, fully pipelined; en_i low holds every stage.
// Multipliers: LDiff x LR (log interpolation), NWidth x LWidth (n * log2 t), EDiff x ER (exp).
// Formats: t_i Q1.F unsigned, 1..2^F (0: any output, the shell forces it to 0); n_i clamped;
// spec_o Q1.15 unsigned.
// Not guaranteed: knobs without tables in brdf_rom_pkg (the table ids are then -1 and
// elaboration fails on their zero widths).
module brdf_e2l_core #(
  parameter int CosWidth = 16,  /// in_cos_i bits of the unit: t is Q1.(CosWidth - 2)
  parameter int LogBits  = 6,   /// log2 table: 2^LogBits segments over the mantissa [1, 2)
  parameter int ExpBits  = 6,   /// exp2 table: 2^ExpBits segments over [0, 1)
  parameter int Frac     = 20   /// fraction bits of log2 t, n log2 t and both tables
) (
  input  logic                clk_i,   /// clock, rising edge
  input  logic                rst_ni,  /// asynchronous reset, active low
  input  logic                en_i,    /// advance the pipeline
  input  logic [CosWidth-2:0] t_i,     /// t, Q1.(CosWidth - 2) unsigned
  input  brdf_pkg::n_t        n_i,     /// n, NMin..NMax
  output brdf_pkg::spec_t     spec_o   /// approximation of t^n, Q1.15 unsigned
);
  localparam int F        = CosWidth - 2;
  localparam int Q        = Frac;
  localparam int NWidth   = brdf_pkg::NWidth;
  localparam int OutWidth = brdf_pkg::OutWidth;
  localparam int OutFrac  = brdf_pkg::OutFrac;
  localparam int LogTable = brdf_rom_pkg::e2l_log_table(LogBits, Frac);
  localparam int ExpTable = brdf_rom_pkg::e2l_exp_table(ExpBits, Frac);
  localparam int LBaseW   = brdf_rom_pkg::base_width(LogTable);  // log table fields, unsigned
  localparam int LDiffW   = brdf_rom_pkg::diff_width(LogTable);
  localparam int EBaseW   = brdf_rom_pkg::base_width(ExpTable);  // exp table fields, unsigned
  localparam int EDiffW   = brdf_rom_pkg::diff_width(ExpTable);
  localparam int PWidth   = $clog2(F + 1);         // leading-one position 0..F
  localparam int LR       = F - LogBits;           // mantissa bits below the log index
  localparam int ER       = Q - ExpBits;           // bits of y's fraction below the exp index
  localparam int LProdW   = LDiffW + LR;           // dlog * mantissa rest
  localparam int EProdW   = EDiffW + ER;           // dexp * yf rest
  // |log2 t| <= F and |y| <= NMax * F, at Q fraction bits, signed (as bits_signed in the model).
  localparam int LWidth   = Q + $clog2(F + 1) + 1;
  localparam int YWidth   = Q + $clog2(brdf_pkg::NMax * F + 1) + 1;
  localparam int YiWidth  = YWidth - Q;            // floor(y)
  localparam int SWidth   = $clog2(Q + 3);         // output shift Q - 15 - yi, 0..Q + 2
  localparam int E2Width  = Q + 2;                 // 2^yf, Q1.Q
  localparam int SumWidth = Q + 3;
  localparam int MinExpMag = -brdf_pkg::E2lMinExp;
  localparam logic signed [YWidth-1:0] MinY = -($signed(YWidth'(MinExpMag)) <<< Q);  // E2lMinExp * 2^Q

  // ---- Stage 1: log2 t ----------------------------------------------------------------------
  logic [PWidth-1:0]        s1_p;        // leading one position, 0..F
  logic [PWidth-1:0]        s1_zp;       // F - p = -e
  logic [F:0]               s1_norm;     // t << (F - p): leading one at bit F
  logic [LBaseW-1:0]        s1_lbase;
  logic [LDiffW-1:0]        s1_ldiff;
  logic [LProdW-1:0]        s1_lprod;    // dlog * mantissa rest, Q.(Q + LR)
  logic signed [LDiffW:0]   s1_linterp;  // rounded to Q.Q
  logic signed [LWidth-1:0] s1_l;        // log2 t, Q.Q, -F..0
  logic signed [LWidth-1:0] s1_d, s1_q;
  brdf_pkg::n_t             s1_n_d, s1_n_q;
  logic                     unused_norm_msb, unused_linterp_sign;

  always_comb begin
    s1_p = '0;
    for (int i = 0; i <= F; i++) begin
      if (t_i[i]) s1_p = PWidth'(i);  // the highest set bit is written last
    end
  end
  assign s1_zp           = PWidth'(F) - s1_p;
  assign s1_norm         = t_i << s1_zp;
  assign unused_norm_msb = s1_norm[F];

  // {diff, base}: T[i] and T[i + 1] - T[i], Q.Q unsigned.
  brdf_rom #(.Table(LogTable)) u_log (
    .addr_i(s1_norm[F-1:LR]),
    .data_o({s1_ldiff, s1_lbase})
  );
  assign s1_lprod = LProdW'(s1_ldiff) * LProdW'(s1_norm[LR-1:0]);
  brdf_round #(.InWidth(LProdW + 1), .OutWidth(LDiffW + 1), .Shift(LR)) u_lrnd (
    .in_i ($signed({1'b0, s1_lprod})),
    .out_o(s1_linterp)
  );
  assign unused_linterp_sign = s1_linterp[LDiffW];
  assign s1_l = $signed({{(LWidth - LBaseW){1'b0}}, s1_lbase}) +
                $signed({{(LWidth - LDiffW){1'b0}}, s1_linterp[LDiffW-1:0]}) -
                $signed({1'b0, s1_zp, {Q{1'b0}}});
  assign s1_d   = en_i ? s1_l : s1_q;
  assign s1_n_d = en_i ? n_i : s1_n_q;

  // ---- Stage 2: y = n * log2 t ----------------------------------------------------------------
  logic signed [YWidth-1:0] s2_y, s2_d, s2_q;
  assign s2_y = $signed({{(YWidth - NWidth){1'b0}}, s1_n_q}) *
                $signed({{(YWidth - LWidth){s1_q[LWidth-1]}}, s1_q});
  assign s2_d = en_i ? s2_y : s2_q;

  // ---- Stage 3: exp2 --------------------------------------------------------------------------
  logic                       s3_under;  // y < E2lMinExp: 2^y rounds to 0
  logic [YiWidth-1:0]         s3_yi;     // floor(y), E2lMinExp..0 when !s3_under
  logic [SWidth-1:0]          s3_shift;  // Q - 15 - yi
  logic [EBaseW-1:0]          s3_ebase;
  logic [EDiffW-1:0]          s3_ediff;
  logic [EProdW-1:0]          s3_eprod;  // dexp * yf rest, Q.(Q + ER)
  logic signed [EDiffW:0]     s3_einterp;
  logic [E2Width-1:0]         s3_e2;     // Q1.Q, 1.0 .. 2.0
  logic [SumWidth-1:0]        s3_half, s3_sum, s3_spec_full;
  brdf_pkg::spec_t            s3_d, s3_q;
  logic                       unused_einterp_sign;
  logic [SumWidth-OutWidth-1:0] unused_spec_msbs;
  logic [YiWidth-SWidth-1:0]  unused_yi_msbs;

  assign s3_under       = s2_q < MinY;
  assign s3_yi          = s2_q[YWidth-1:Q];
  assign unused_yi_msbs = s3_yi[YiWidth-1:SWidth];
  assign s3_shift       = SWidth'(Q - OutFrac) - s3_yi[SWidth-1:0];  // modulo 2^SWidth: exact
  brdf_rom #(.Table(ExpTable)) u_exp (
    .addr_i(s2_q[Q-1:ER]),
    .data_o({s3_ediff, s3_ebase})
  );
  assign s3_eprod = EProdW'(s3_ediff) * EProdW'(s2_q[ER-1:0]);
  brdf_round #(.InWidth(EProdW + 1), .OutWidth(EDiffW + 1), .Shift(ER)) u_ernd (
    .in_i ($signed({1'b0, s3_eprod})),
    .out_o(s3_einterp)
  );
  assign unused_einterp_sign = s3_einterp[EDiffW];
  assign s3_e2            = E2Width'(s3_ebase) + E2Width'(s3_einterp[EDiffW-1:0]);
  assign s3_half          = SumWidth'(1) << (s3_shift - SWidth'(1));
  assign s3_sum           = SumWidth'(s3_e2) + s3_half;
  assign s3_spec_full     = s3_sum >> s3_shift;
  assign unused_spec_msbs = s3_spec_full[SumWidth-1:OutWidth];
  assign s3_d = !en_i ? s3_q : (s3_under ? '0 : s3_spec_full[OutWidth-1:0]);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_q   <= '0;
      s1_n_q <= '0;
      s2_q   <= '0;
      s3_q   <= '0;
    end else begin
      s1_q   <= s1_d;
      s1_n_q <= s1_n_d;
      s2_q   <= s2_d;
      s3_q   <= s3_d;
    end
  end

  assign spec_o = s3_q;
endmodule
