// brdf_faithful_core: t^n within one Q1.15 LSB of the exact value for every n and input code,
// as 2^-L with L = n * (-log2 t) at a relative precision (why: model/faithful.hpp).
//
// Bit for bit brdf::arch::fai_eval() (model/faithful.cpp): brdf_fai_pipe (the stages, shared
// with brdf_correct_core) on base + difference tables with linear interpolation, the g table
// on 2^LogBits segments of x in [0, 1/2), the exp2 table brdf_exp2's of exp2log2, rounding
// every output to nearest.
// Latency: FaiStages = 4, fully pipelined; en_i low holds every stage.
// Multipliers: four, brdf_fai_pipe's (g interpolation, x g, n l, exp2 interpolation).
// Formats: t_i Q1.F unsigned, 1..2^F (0: any output, the shell forces it to 0); n_i clamped;
// spec_o Q1.15 unsigned.
// Not guaranteed: knobs without tables in brdf_rom_pkg (the table ids are then -1 and
// elaboration fails on their zero widths); CosWidth below 12 (F < G).
module brdf_faithful_core #(
  parameter int CosWidth = 16,  /// in_cos_i bits of the unit: t is Q1.(CosWidth - 2)
  parameter int LogBits  = 6,   /// g table: 2^LogBits segments over x in [0, 1/2)
  parameter int ExpBits  = 7,   /// exp2 table: 2^ExpBits segments over [0, 1)
  parameter int Frac     = 20   /// fraction bits of g, of L and of the exp2 table
) (
  input  logic                clk_i,   /// clock, rising edge
  input  logic                rst_ni,  /// asynchronous reset, active low
  input  logic                en_i,    /// advance the pipeline
  input  logic [CosWidth-2:0] t_i,     /// t, Q1.(CosWidth - 2) unsigned
  input  brdf_pkg::n_t        n_i,     /// n, NMin..NMax
  output brdf_pkg::spec_t     spec_o   /// t^n, Q1.15 unsigned, faithful
);
  brdf_fai_pipe #(
    .CosWidth(CosWidth),
    .GTable  (brdf_rom_pkg::fai_g_table(LogBits, Frac)),
    .ETable  (brdf_rom_pkg::e2l_exp_table(ExpBits, Frac)),
    .Frac    (Frac)
  ) u_pipe (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (en_i),
    .t_i   (t_i),
    .n_i   (n_i),
    .ovr_i (2'b00),  // every output rounded to nearest by brdf_exp2
    .spec_o(spec_o)
  );
endmodule
