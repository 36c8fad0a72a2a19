// Simulation only (never synthesised, not in rtl/brdf.f): Lanes copies of brdf_unit in one
// Verilated model, so one eval() pair advances Lanes vectors (sim/verilate.cmake builds one per
// configuration; the harness reads Lanes from the port types). The copies share valid, ready and
// reset and run in lockstep, so lane 0's handshake is every lane's.
module brdf_lanes #(
  parameter int Lanes    = 8,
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
  input  logic                out_ready_i,
  output brdf_pkg::spec_t     out_spec_o  [Lanes],
  output brdf_pkg::flags_t    out_flags_o [Lanes]
);
  logic [Lanes-1:0] ready, valid;

  for (genvar k = 0; k < Lanes; k++) begin : g_lane
    brdf_unit #(
      .Arch(Arch), .CosWidth(CosWidth), .LogBits(LogBits), .ExpBits(ExpBits), .Frac(Frac)
    ) u_unit (
      .clk_i,
      .rst_ni,
      .in_valid_i,
      .in_ready_o (ready[k]),
      .in_cos_i   (in_cos_i[k]),
      .in_n_i     (in_n_i[k]),
      .out_valid_o(valid[k]),
      .out_ready_i,
      .out_spec_o (out_spec_o[k]),
      .out_flags_o(out_flags_o[k])
    );
  end

  assign in_ready_o  = ready[0];
  assign out_valid_o = valid[0];

  logic unused_lockstep;  // lanes 1.. hand-shake exactly as lane 0
  assign unused_lockstep = ^{ready[Lanes-1:0], valid[Lanes-1:0]};
endmodule
