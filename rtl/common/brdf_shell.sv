// brdf_shell: the stream shell of every architecture: valid/ready flow control, input
// conditioning, side-band delay lines and output forcing around a core of LatencyCycles stages.
//
// Bit for bit brdf::condition() and shell_eval() (model/shell.hpp). The core (a datapath of
// exactly LatencyCycles register stages, all enabled by en_o) sees only t_o and n_o:
//   n    -> n_o clamped to [NMin, NMax]; flags[0] = n was out of range
//   cos  -> t_o saturated to 1.0 (2^(CosWidth-2)), unsigned; flags[1] = cos was above 1.0
//   zero =  saturated cos <= 0 (t_o is then meaningless) or a bubble: out_spec_o = 0
// Latency: LatencyCycles, fully pipelined, one result per clock. A transfer accepted in cycle c
// (in_valid_i && in_ready_o at the rising edge ending cycle c) leaves in cycle c + LatencyCycles
// when out_ready_i is held high.
// Flow control: one global enable, en = !out_valid_o || out_ready_i, which is also in_ready_o.
// The whole pipe, valid bits included, advances when en is high and holds while a result waits,
// so nothing is lost, duplicated or reordered and a waiting result stays stable. Bubbles inside
// the pipe are not squeezed out during a stall.
// Combinational paths: in_ready_o from out_ready_i (and out_valid_o, a register); t_o and n_o
// from in_cos_i and in_n_i (they feed the core's first register stage). out_valid_o and
// out_flags_o are registers; out_spec_o is core_spec_i (registered in the core, or one rounding
// adder after its last register) forced to 0 by a register: no input reaches an output within
// the cycle.
// Reset: rst_ni clears every register; the delay lines reset to bubbles, so out_spec_o and
// out_flags_o are 0 whenever out_valid_o is 0, from reset on.
// Formats: in_cos_i Q1.(CosWidth - 2) two's complement; in_n_i unsigned integer; core_spec_i and
// out_spec_o Q1.15 unsigned; out_flags_o bit 0 n out of range, bit 1 cos above 1.0.
module brdf_shell #(
  parameter int LatencyCycles = 2,                  /// register stages of the core (at least 2)
  parameter int CosWidth      = brdf_pkg::CosWidth  /// in_cos_i bits, Q1.(CosWidth - 2)
) (
  input  logic                clk_i,        /// clock, rising edge
  input  logic                rst_ni,       /// asynchronous reset, active low
  input  logic                in_valid_i,   /// input transfer offered
  output logic                in_ready_o,   /// input accepted: comb. of out_ready_i
  input  logic [CosWidth-1:0] in_cos_i,     /// cos psi, Q1.(CosWidth - 2) two's complement
  input  brdf_pkg::n_t        in_n_i,       /// specular exponent, legal NMin..NMax
  output logic                out_valid_o,  /// result offered
  input  logic                out_ready_i,  /// result taken
  output brdf_pkg::spec_t     out_spec_o,   /// cos^n approximation, Q1.15 unsigned
  output brdf_pkg::flags_t    out_flags_o,  /// bit 0: n out of range, 1: cos above 1.0
  output logic                en_o,         /// core: advance every stage
  output logic [CosWidth-2:0] t_o,          /// core: saturated cos, Q1.(CosWidth - 2) unsigned
  output brdf_pkg::n_t        n_o,          /// core: clamped n, NMin..NMax
  input  brdf_pkg::spec_t     core_spec_i   /// core: result, LatencyCycles after t_o and n_o
);
  localparam int NWidth    = brdf_pkg::NWidth;
  localparam int FlagWidth = brdf_pkg::FlagWidth;
  localparam logic [NWidth-1:0]          NMinCode = NWidth'(brdf_pkg::NMin);
  localparam logic [NWidth-1:0]          NMaxCode = NWidth'(brdf_pkg::NMax);
  localparam logic signed [CosWidth-1:0] CosOne   = CosWidth'(2 ** (CosWidth - 2));  // 1.0

  logic en;
  assign en         = !out_valid_o || out_ready_i;
  assign in_ready_o = en;
  assign en_o       = en;

  // ---- Input conditioning (combinational, in front of the core's first stage) ---------------
  logic                       n_low, n_high, cos_high, cos_nonpos;
  logic signed [CosWidth-1:0] cos_sat;   // Q1.(CosWidth - 2), -2..1.0
  logic [FlagWidth-1:0]       flags_in;  // flags of an accepted transfer, 0 in a bubble
  logic                       zero_in;   // output forced to 0: cos <= 0, or a bubble
  logic                       unused_cos_sign;  // cos_sat > 0 whenever t_o is used

  assign n_low           = in_n_i < NMinCode;
  assign n_high          = in_n_i > NMaxCode;
  assign n_o             = n_low ? NMinCode : (n_high ? NMaxCode : in_n_i);
  assign cos_high        = $signed(in_cos_i) > CosOne;
  assign cos_sat         = cos_high ? CosOne : $signed(in_cos_i);
  assign cos_nonpos      = cos_sat[CosWidth-1] || (cos_sat == '0);
  assign t_o             = cos_sat[CosWidth-2:0];
  assign unused_cos_sign = cos_sat[CosWidth-1];

  always_comb begin
    flags_in = '0;
    if (in_valid_i) begin
      flags_in[0] = n_low || n_high;
      flags_in[1] = cos_high;
    end
  end
  assign zero_in = !in_valid_i || cos_nonpos;

  // ---- Side-band delay lines, aligned with the core's stages ---------------------------------
  // Bit (field) k of each line is the transfer in register stage k + 1. A bubble enters with
  // zero = 1 and flags = 0, so it leaves as spec = 0, flags = 0.
  logic [LatencyCycles-1:0]           valid_d, valid_q, zero_d, zero_q;
  logic [LatencyCycles*FlagWidth-1:0] flags_d, flags_q;

  assign valid_d = en ? {valid_q[LatencyCycles-2:0], in_valid_i} : valid_q;
  assign zero_d  = en ? {zero_q[LatencyCycles-2:0], zero_in} : zero_q;
  assign flags_d = en ? {flags_q[(LatencyCycles-1)*FlagWidth-1:0], flags_in} : flags_q;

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
  assign out_flags_o = flags_q[LatencyCycles*FlagWidth-1 -: FlagWidth];
  assign out_spec_o  = zero_q[LatencyCycles-1] ? '0 : core_spec_i;
endmodule
