// brdf_e2l_core: t^n = exp2(n * log2 t), two base + difference tables with linear
// interpolation, as a GPU special-function unit computes pow; the architecture with knobs.
//
// Bit for bit brdf::arch::e2l_eval() (model/e2l.cpp). With F = CosWidth - 2 and Q = Frac:
//   stage 1: t = 2^e * (1 + f): leading one at bit p, e = p - F, f Q0.F;
//            L = e + logT[f[F-1:LR]] + round(dlog * f[LR-1:0] / 2^LR)   -> L Q.Q signed, <= 0
//   stage 2: y = n * L                                                   -> y Q.Q signed, <= 0
//   stage 3: spec = 2^y rounded to Q1.15 by the exp2 back end brdf_exp2 (shared with
//            brdf_fai_pipe)
// where LR = F - LogBits. The tables are brdf_rom_pkg's (one per distinct
// (LogBits, Frac) and (ExpBits, Frac)), and every width below follows from the four knobs and the
// tables' field widths, the way model/e2l.cpp derives them (E2lDerived).
// Latency: E2lStages = 3, fully pipelined; en_i low holds every stage.
// Multipliers: LDiff x LR (log interpolation), NWidth x LWidth (n * log2 t), EDiff x ER (exp,
// in brdf_exp2).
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
  localparam int LogTable = brdf_rom_pkg::e2l_log_table(LogBits, Frac);
  localparam int PWidth   = $clog2(F + 1);         // leading-one position 0..F
  localparam int LR       = F - LogBits;           // mantissa bits below the log index
  localparam int LValW    = Q + 2;                 // log2(1 + f) <= 1 at Q.Q, one carry bit
  // |log2 t| <= F and |y| <= NMax * F, at Q fraction bits, signed (as bits_signed in the model).
  localparam int LWidth   = Q + $clog2(F + 1) + 1;
  localparam int YWidth   = Q + $clog2(brdf_pkg::NMax * F + 1) + 1;

  // ---- Stage 1: log2 t ----------------------------------------------------------------------
  logic [PWidth-1:0]        s1_p;        // leading one position, 0..F
  logic [PWidth-1:0]        s1_zp;       // F - p = -e
  logic [F:0]               s1_norm;     // t << (F - p): leading one at bit F
  logic [LValW-1:0]         s1_lval;     // log2(1 + f), Q.Q
  logic signed [LWidth-1:0] s1_l;        // log2 t, Q.Q, -F..0
  logic signed [LWidth-1:0] s1_d, s1_q;
  brdf_pkg::n_t             s1_n_d, s1_n_q;
  logic                     unused_norm_msb;

  brdf_lzc #(.Width(F + 1), .PosWidth(PWidth)) u_lzc (
    .in_i (t_i),
    .pos_o(s1_p)
  );
  assign s1_zp           = PWidth'(F) - s1_p;
  assign s1_norm         = t_i << s1_zp;
  assign unused_norm_msb = s1_norm[F];

  brdf_interp #(.Table(LogTable), .RestBits(LR), .OutWidth(LValW)) u_log (
    .addr_i (s1_norm[F-1:LR]),
    .rest_i (s1_norm[LR-1:0]),
    .value_o(s1_lval)
  );
  assign s1_l = $signed({{(LWidth - LValW){1'b0}}, s1_lval}) - $signed({1'b0, s1_zp, {Q{1'b0}}});
  assign s1_d   = en_i ? s1_l : s1_q;
  assign s1_n_d = en_i ? n_i : s1_n_q;

  // ---- Stage 2: y = n * log2 t ----------------------------------------------------------------
  logic signed [YWidth-1:0] s2_y, s2_d, s2_q;
  assign s2_y = $signed({{(YWidth - NWidth){1'b0}}, s1_n_q}) *
                $signed({{(YWidth - LWidth){s1_q[LWidth-1]}}, s1_q});
  assign s2_d = en_i ? s2_y : s2_q;

  // ---- Stage 3: exp2 (the shared back end) -------------------------------------------------
  brdf_pkg::spec_t s3_spec, s3_d, s3_q;
  brdf_exp2 #(
    .Table (brdf_rom_pkg::e2l_exp_table(ExpBits, Frac)),
    .Frac  (Frac),
    .YWidth(YWidth)
  ) u_exp2 (
    .y_i   (s2_q),
    .ovr_i (1'b0),  // every output rounded to nearest
    .up_i  (1'b0),
    .spec_o(s3_spec)
  );
  assign s3_d = en_i ? s3_spec : s3_q;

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
