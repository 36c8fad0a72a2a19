// tb_brdf_unit: self-checking test bench of the emitted brdf_unit, configuration @ARCH@.
// Streams the @COUNT@ vectors of @FILE@ (or +vectors=FILE), one "cos n spec flags" line each,
// through brdf_unit instantiated without parameters, and compares every result with the line's
// golden spec and flags in order. The first three quarters go at full rate (in_valid and
// out_ready held high: the bench checks the latency, @LAT@ cycles, and one result every @II@
// cycle(s)); the last quarter with random input gaps and output stalls, where a waiting result
// must stay unchanged. Ends by printing PASS or FAIL with its counts; FAIL exits non-zero.
// Runs under Icarus (iverilog -g2012) and Verilator (--binary --timing). 10 ns a clock.
`timescale 1ns / 1ps
module tb_brdf_unit;
  localparam int CosWidth      = @COSW@;
  localparam int NWidth        = @NW@;
  localparam int SpecWidth     = @SPECW@;
  localparam int FlagWidth     = @FLAGW@;
  localparam int LatencyCycles = @LAT@;
  localparam int Interval      = @II@;     // cycles between results at full rate
  localparam int VectorCount   = @COUNT@;
  localparam int StressFrom    = @STRESS@;  // vectors from here on: random gaps and stalls
  localparam int Fields        = 4;       // cos, n, spec, flags: one line of the vector file
  localparam int TimeoutCycles = 8 * VectorCount + 1000;
  localparam int ShownErrors   = 10;

  logic                 clk = 1'b0, rst_n = 1'b0;
  logic                 in_valid = 1'b0, in_ready, out_valid, out_ready = 1'b0;
  logic [CosWidth-1:0]  in_cos = '0;
  logic [NWidth-1:0]    in_n = '0;
  logic [SpecWidth-1:0] out_spec, spec_q = '0, want_spec;
  logic [FlagWidth-1:0] out_flags, flags_q = '0, want_flags;
  logic [31:0]          vec [0:Fields*VectorCount-1];
  logic [15:0]          lfsr_in = 16'hace1;  // input gaps (x^16 + x^14 + x^13 + x^11 + 1)
  logic [14:0]          lfsr_out = 15'h1234;  // output stalls, uncorrelated (x^15 + x^14 + 1)
  logic                 stall_q = 1'b0;  // a result waited at the last edge
  string                vector_file;

  brdf_unit u_dut (
    .clk_i      (clk),
    .rst_ni     (rst_n),
    .in_valid_i (in_valid),
    .in_ready_o (in_ready),
    .in_cos_i   (in_cos),
    .in_n_i     (in_n),
    .out_valid_o(out_valid),
    .out_ready_i(out_ready),
    .out_spec_o (out_spec),
    .out_flags_o(out_flags)
  );

  always #5 clk = ~clk;

  integer cycle = 0, sent = 0, got = 0, errors = 0, timing_errors = 0, stall_errors = 0;
  integer xcycles = 0, stalls = 0, first_in = -1, first_out = -1;

  // Inputs change at the falling edge: the next vector, and the stress phase's coin flips.
  always @(negedge clk) begin
    if (rst_n) begin
      lfsr_in   = {lfsr_in[14:0], lfsr_in[15] ^ lfsr_in[13] ^ lfsr_in[12] ^ lfsr_in[10]};
      lfsr_out  = {lfsr_out[13:0], lfsr_out[14] ^ lfsr_out[13]};
      in_valid  = (sent < VectorCount) && (sent < StressFrom || lfsr_in[1:0] != 2'b00);
      out_ready = (got < StressFrom) || (lfsr_out[1:0] != 2'b00);
      if (sent < VectorCount) begin
        in_cos = vec[Fields*sent][CosWidth-1:0];
        in_n   = vec[Fields*sent+1][NWidth-1:0];
      end
    end
  end

  // Transfers and checks at the rising edge.
  always @(posedge clk) begin
    if (rst_n) begin
      cycle = cycle + 1;
      if (^{in_ready, out_valid, out_spec, out_flags} === 1'bx) xcycles = xcycles + 1;
      if (stall_q && !(out_valid && out_spec == spec_q && out_flags == flags_q)) begin
        stall_errors = stall_errors + 1;
      end
      if (in_valid && in_ready) begin
        if (first_in < 0) first_in = cycle;
        sent = sent + 1;
      end
      if (out_valid && out_ready && got < VectorCount) begin
        if (first_out < 0) first_out = cycle;
        want_spec  = vec[Fields*got+2][SpecWidth-1:0];
        want_flags = vec[Fields*got+3][FlagWidth-1:0];
        if (out_spec !== want_spec || out_flags !== want_flags) begin
          if (errors < ShownErrors) begin
            $display("mismatch at vector %0d (cos %h, n %0d): spec %h flags %0d, expected spec %h flags %0d",
                     got, vec[Fields*got][CosWidth-1:0], vec[Fields*got+1][NWidth-1:0], out_spec,
                     out_flags, want_spec, want_flags);
          end
          errors = errors + 1;
        end
        if (got < StressFrom && cycle != first_out + Interval * got) timing_errors = timing_errors + 1;
        got = got + 1;
      end
      stall_q = out_valid && !out_ready;
      if (stall_q) stalls = stalls + 1;
      spec_q  = out_spec;
      flags_q = out_flags;
    end
  end

  initial begin
    vector_file = "@FILE@";
    if ($value$plusargs("vectors=%s", vector_file)) $display("vectors from %0s", vector_file);
    $readmemh(vector_file, vec);
    #1 rst_n = 1'b0;  // asynchronous reset, asserted before the first clock edge
    repeat (3) @(posedge clk);
    #1 rst_n = 1'b1;
    while (got < VectorCount && cycle < TimeoutCycles) @(posedge clk);
    if (first_out - first_in != LatencyCycles) timing_errors = timing_errors + 1;
    if (errors == 0 && timing_errors == 0 && stall_errors == 0 && xcycles == 0 && got == VectorCount) begin
      $display("PASS: %0d of %0d vectors match, 0 mismatches, latency %0d, %0d stall cycles",
               got, VectorCount, first_out - first_in, stalls);
      $finish;
    end else begin
      $display("FAIL: %0d mismatches in %0d of %0d vectors; %0d timing errors (latency %0d, want %0d), %0d stall errors, %0d cycles with X",
               errors, got, VectorCount, timing_errors, first_out - first_in, LatencyCycles,
               stall_errors, xcycles);
      $fatal(1, "tb_brdf_unit: FAIL");
    end
  end
endmodule
