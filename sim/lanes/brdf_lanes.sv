// Simulation only (never synthesised, not in rtl/brdf.f): Lanes copies of brdf_unit in one
// Verilated model, so one eval() pair advances Lanes vectors (sim/verilate.cmake builds one per
// configuration; the harness reads Lanes from the port types). The copies share valid and reset
// and run in lockstep, so lane 0's handshake is every lane's.
//
// Two things make it fast, each measured in a stand-alone driver (about 1.5x and 1.25x at 8 lanes):
// - Full rate only: out_ready_i is tied high, as the sweep always drove it, so Verilator folds
//   every stage's enable away. The handshake is tested on the single-unit model.
// - The inputs are sampled on the falling clock edge, which the harness makes right after
//   driving them (it drives with clk_i low, from high): the logic behind them then runs once a
//   cycle instead of in both eval() calls. The units see the same values at the rising edge.
module brdf_lanes #(
  parameter int Lanes    = 4,
  parameter int Arch     = brdf_pkg::ArchPaper,
  parameter int CosWidth = brdf_pkg::CosWidth,
  parameter int LogBits  = 6,
  parameter int ExpBits  = 6,
  parameter int Frac     = 20
) (
  input  logic                clk_i,
  input  logic                rst_ni,
  input  logic                in_valid_i,
  output logic                in_ready_o,
  input  logic [CosWidth-1:0] in_cos_i    [Lanes],
  input  brdf_pkg::n_t        in_n_i      [Lanes],
  output logic                out_valid_o,
  output brdf_pkg::spec_t     out_spec_o  [Lanes],
  output brdf_pkg::flags_t    out_flags_o [Lanes]
);
  logic [Lanes-1:0]    ready, valid;
  logic                valid_q;
  logic [CosWidth-1:0] cos_q [Lanes];
  brdf_pkg::n_t        n_q   [Lanes];

  always_ff @(negedge clk_i) begin
    valid_q <= in_valid_i;
    cos_q   <= in_cos_i;
    n_q     <= in_n_i;
  end

  for (genvar k = 0; k < Lanes; k++) begin : g_lane
    brdf_unit #(
      .Arch(Arch), .CosWidth(CosWidth), .LogBits(LogBits), .ExpBits(ExpBits), .Frac(Frac)
    ) u_unit (
      .clk_i,
      .rst_ni,
      .in_valid_i (valid_q),
      .in_ready_o (ready[k]),
      .in_cos_i   (cos_q[k]),
      .in_n_i     (n_q[k]),
      .out_valid_o(valid[k]),
      .out_ready_i(1'b1),
      .out_spec_o (out_spec_o[k]),
      .out_flags_o(out_flags_o[k])
    );
  end

  assign in_ready_o  = ready[0];
  assign out_valid_o = valid[0];

  logic unused_lockstep;  // lanes 1.. hand-shake exactly as lane 0
  assign unused_lockstep = ^{ready[Lanes-1:0], valid[Lanes-1:0]};
endmodule
