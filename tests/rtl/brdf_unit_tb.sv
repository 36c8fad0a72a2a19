// Icarus test bench for brdf_unit: streams vectors from a $readmemh file at full rate, writes
// one "spec flags" line per result, and fails on any X/Z on the outputs after reset.
// Timing lives here, not in the RTL: 10 time units per clock.
`timescale 1ns / 1ps
// The parameters are brdf_unit's (any 16-bit configuration: icarus_run.sh sets them with -P).
module brdf_unit_tb #(
  parameter int Arch     = brdf_pkg::ArchPaper,
  parameter int CosWidth = 16,
  parameter int LogBits  = 6,
  parameter int ExpBits  = 6,
  parameter int Frac     = 20
);
  localparam int MaxVectors = 1 << 20;

  logic clk = 1'b0, rst_n = 1'b0;
  logic in_valid = 1'b0, in_ready;
  logic [15:0] in_cos = '0;
  logic [9:0] in_n = '0;
  logic out_valid, out_ready = 1'b1;
  logic [15:0] out_spec;
  logic [1:0] out_flags;
  logic [25:0] vectors [MaxVectors];  // {cos[15:0], n[9:0]}

  brdf_unit #(
    .Arch(Arch), .CosWidth(CosWidth), .LogBits(LogBits), .ExpBits(ExpBits), .Frac(Frac)
  ) u_dut (
    .clk_i(clk), .rst_ni(rst_n),
    .in_valid_i(in_valid), .in_ready_o(in_ready), .in_cos_i(in_cos), .in_n_i(in_n),
    .out_valid_o(out_valid), .out_ready_i(out_ready), .out_spec_o(out_spec),
    .out_flags_o(out_flags)
  );

  always #5 clk = ~clk;

  integer count, sent, got, fd, xerrors;
  string in_file, out_file;

  // Outputs must never be X or Z once reset has been applied, valid or not.
  always @(negedge clk) begin
    if (^{out_valid, out_spec, out_flags, in_ready} === 1'bx) xerrors = xerrors + 1;
  end

  always @(posedge clk) begin
    if (rst_n && out_valid && out_ready) begin
      $fdisplay(fd, "%0d %0d", out_spec, out_flags);
      got = got + 1;
    end
  end

  initial begin
    xerrors = 0;
    sent = 0;
    got = 0;
    if (!$value$plusargs("vectors=%s", in_file) || !$value$plusargs("count=%d", count) ||
        !$value$plusargs("out=%s", out_file)) begin
      $display("usage: +vectors=FILE +count=N +out=FILE");
      $finish_and_return(2);
    end
    $readmemh(in_file, vectors);
    fd = $fopen(out_file, "w");
    #1 rst_n = 1'b0;  // asynchronous reset, asserted before the first clock edge
    repeat (3) @(posedge clk);
    #1 rst_n = 1'b1;
    while (sent < count) begin
      in_valid = 1'b1;
      {in_cos, in_n} = vectors[sent];
      @(posedge clk);
      if (in_ready) sent = sent + 1;
      #1;
    end
    in_valid = 1'b0;
    while (got < count) @(posedge clk);
    $fclose(fd);
    if (xerrors != 0) begin
      $display("FAIL: %0d cycles with X/Z on the outputs after reset", xerrors);
      $finish_and_return(1);
    end
    $display("icarus: %0d vectors streamed, outputs X-free", count);
    $finish;
  end
endmodule
