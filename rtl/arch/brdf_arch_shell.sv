// brdf_arch_shell: brdf_unit's top-level contract for the alternative architectures of
// rtl/arch/: stream flow control, input conditioning, side-band delay lines, output forcing.
//
// Bit for bit brdf::arch::condition() and shell_eval() (model/arch.hpp). The core (a datapath of
// exactly LatencyCycles register stages, all enabled by en_o) sees only t_o and n_o:
//   n    -> n_o clamped to [1, 1000]; flags[0] = n was 0 or above 1000
//   cos  -> t_o saturated to 1.0 (2^(CosWidth-2)), unsigned; flags[1] = cos was above 1.0
//   zero =  saturated cos <= 0 (t_o is then meaningless): out_spec_o = 0
// Latency: LatencyCycles (the core's), fully pipelined, one result per clock.
// Flow control as brdf_unit: one global enable en = !out_valid_o || out_ready_i, also
// in_ready_o; the pipe holds while a result waits. A bubble leaves as spec = 0, flags = 0.
// Combinational paths: in_ready_o from out_ready_i; t_o and n_o from in_cos_i and in_n_i (they
// feed the core's first register stage); out_spec_o is a mux of core_spec_i (registered in the
// core) and a register.
// Formats: in_cos_i Q1.(CosWidth - 2) two's complement (Q1.14 by default); in_n_i unsigned;
// core_spec_i and out_spec_o Q1.15 unsigned.
module brdf_arch_shell #(
  parameter int LatencyCycles = 2,                  /// register stages of the core (at least 2)
  parameter int CosWidth      = brdf_pkg::CosWidth  /// in_cos_i bits, Q1.(CosWidth - 2)
) (
  input  logic        clk_i,        /// clock, rising edge
  input  logic        rst_ni,       /// asynchronous reset, active low
  input  logic        in_valid_i,   /// input transfer offered
  output logic        in_ready_o,   /// input accepted: comb. of out_ready_i
  input  logic [CosWidth-1:0] in_cos_i,  /// cos psi, Q1.(CosWidth - 2) two's complement
  input  logic [9:0]  in_n_i,       /// specular exponent, legal 1..1000
  output logic        out_valid_o,  /// result offered
  input  logic        out_ready_i,  /// result taken
  output logic [15:0] out_spec_o,   /// cos^n approximation, Q1.15 unsigned
  output logic [1:0]  out_flags_o,  /// bit 0: n out of range, 1: cos above 1.0
  output logic        en_o,         /// core: advance every stage
  output logic [CosWidth-2:0] t_o,  /// core: saturated cos, Q1.(CosWidth - 2) unsigned, > 0 unless zero
  output logic [9:0]  n_o,          /// core: clamped n, 1..1000
  input  logic [15:0] core_spec_i   /// core: result, LatencyCycles after t_o and n_o
);
  // The legal ranges come from the generated package, as in brdf_unit: one source of truth.
  localparam logic [9:0]         NMinCode = 10'(brdf_pkg::NMin);
  localparam logic [9:0]         NMaxCode = 10'(brdf_pkg::NMax);
  // A knob may widen or narrow the input (CosWidth); the default is the package's format.
  localparam logic signed [CosWidth-1:0] CosOne = CosWidth'(2 ** (CosWidth - 2));  // 1.0

  logic en;
  assign en         = !out_valid_o || out_ready_i;
  assign in_ready_o = en;
  assign en_o       = en;

  logic                n_low, n_high, cos_high, cos_nonpos;
  logic signed [CosWidth-1:0] cos_sat;
  logic [1:0]          flags_in;
  logic                zero_in;
  logic                unused_cos_sign;  // cos_sat > 0 whenever t_o is used

  assign n_low      = in_n_i < NMinCode;
  assign n_high     = in_n_i > NMaxCode;
  assign n_o        = n_low ? NMinCode : (n_high ? NMaxCode : in_n_i);
  assign cos_high   = $signed(in_cos_i) > CosOne;
  assign cos_sat    = cos_high ? CosOne : $signed(in_cos_i);
  assign cos_nonpos = cos_sat[CosWidth-1] || (cos_sat == '0);
  assign t_o        = cos_sat[CosWidth-2:0];
  assign unused_cos_sign = cos_sat[CosWidth-1];

  assign flags_in = in_valid_i ? {cos_high, n_low || n_high} : 2'b00;
  assign zero_in  = !in_valid_i || cos_nonpos;

  // Bit (field) k of each line is the transfer in register stage k + 1.
  logic [LatencyCycles-1:0]   valid_d, valid_q, zero_d, zero_q;
  logic [LatencyCycles*2-1:0] flags_d, flags_q;

  assign valid_d = en ? {valid_q[LatencyCycles-2:0], in_valid_i} : valid_q;
  assign zero_d  = en ? {zero_q[LatencyCycles-2:0], zero_in} : zero_q;
  assign flags_d = en ? {flags_q[(LatencyCycles-1)*2-1:0], flags_in} : flags_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
      zero_q  <= '1;  // reset contents are bubbles: forced to 0
      flags_q <= '0;
    end else begin
      valid_q <= valid_d;
      zero_q  <= zero_d;
      flags_q <= flags_d;
    end
  end

  assign out_valid_o = valid_q[LatencyCycles-1];
  assign out_flags_o = flags_q[LatencyCycles*2-1 -: 2];
  assign out_spec_o  = zero_q[LatencyCycles-1] ? 16'd0 : core_spec_i;
endmodule
