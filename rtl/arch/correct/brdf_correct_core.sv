// brdf_correct_core: t^n rounded to the nearest Q1.15 code (ties up) for every n and input code,
// as faithful's 2^-L, L = n * (-log2 t), made accurate to eps, plus a tie detector and a table
// of the inputs within eps of a midpoint (why it is complete: model/correct.hpp).
//
// Bit for bit brdf::arch::cor_eval() (model/correct.cpp): brdf_fai_pipe (faithful's stages) on
// per-segment quadratic tables at Q.Frac, its rounding overridden where stage 1 knows better:
//   ovr, up: a tie (n = 2^i, t = 2^(F - 16/n) x odd: up) or a table entry (its bit);
//   spec = 0 if y < 2^E2lMinExp, else floor(2^y at Q1.15) + (ovr ? up : the round bit).
// Latency: CorStages = 4, fully pipelined; en_i low holds every stage.
// Multipliers: six, brdf_fai_pipe's: two in each quadratic interpolation (g, exp2), x g, n l.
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
  localparam int F      = CosWidth - 2;
  localparam int NWidth = brdf_pkg::NWidth;
  localparam int XTable = brdf_rom_pkg::cor_exc_table(CosWidth, LogBits, ExpBits, Frac);

  // Ties: t^n is on a midpoint iff n = 2^i and t = 2^a x odd, a = F - 16/n >= 0; they round up.
  logic [4:0] tie;
  for (genvar i = 0; i < 5; i++) begin : gen_tie
    localparam int A = F - 16 / (2 ** i);
    if (A >= 0) begin : gen_on
      assign tie[i] = (n_i == NWidth'(2 ** i)) && t_i[A] &&
                      ((t_i & (F + 1)'((2 ** A) - 1)) == '0);
    end else begin : gen_off
      assign tie[i] = 1'b0;
    end
  end
  // The table: one equality compare per entry against its {n, t} constant.
  localparam int XRows = brdf_rom_pkg::row_count(XTable);
  localparam int XWord = brdf_rom_pkg::word_width(XTable);  // {up, n, t}
  localparam int XPer  = brdf_rom_pkg::chunk_words(XTable);
  localparam int XBase = brdf_rom_pkg::chunk_base(XTable);
  logic [XRows:0] hit, hit_up;  // bit XRows: none (a table may be empty)
  assign hit[XRows]    = 1'b0;
  assign hit_up[XRows] = 1'b0;
  for (genvar j = 0; j < XRows; j++) begin : gen_exc
    localparam logic [brdf_rom_pkg::ChunkBits-1:0] Data = brdf_rom_pkg::chunk(XBase + j / XPer);
    localparam logic [XWord-1:0] Entry = Data[(j % XPer)*XWord +: XWord];
    assign hit[j]    = {n_i, t_i} == Entry[XWord-2:0];
    assign hit_up[j] = hit[j] && Entry[XWord-1];
  end

  brdf_fai_pipe #(
    .CosWidth(CosWidth),
    .GTable  (brdf_rom_pkg::cor_g_table(LogBits, Frac)),
    .ETable  (brdf_rom_pkg::cor_exp_table(ExpBits, Frac)),
    .Frac    (Frac)
  ) u_pipe (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (en_i),
    .t_i   (t_i),
    .n_i   (n_i),
    .ovr_i ({(|tie) || (|hit_up), (|tie) || (|hit)}),  // {up, override}
    .spec_o(spec_o)
  );
endmodule
