// brdf_schlick_unit: Schlick's t / (n - n t + t), brdf_unit's contract.
//
// Bit for bit brdf::arch::schlick_core() behind brdf::arch::shell_eval() (model/arch.cpp).
// Latency 2 cycles, fully pipelined (the divider is combinational within stage 2: a long path,
// see the Fmax in docs/tradeoff.md). Ports and flags as brdf_unit (see brdf_arch_shell).
module brdf_schlick_unit (
  input  logic        clk_i,        /// clock, rising edge
  input  logic        rst_ni,       /// asynchronous reset, active low
  input  logic        in_valid_i,   /// input transfer offered
  output logic        in_ready_o,   /// input accepted: comb. of out_ready_i
  input  logic [15:0] in_cos_i,     /// cos psi, Q1.14 two's complement
  input  logic [9:0]  in_n_i,       /// specular exponent, legal 1..1000
  output logic        out_valid_o,  /// result offered
  input  logic        out_ready_i,  /// result taken
  output logic [15:0] out_spec_o,   /// cos^n approximation, Q1.15 unsigned
  output logic [1:0]  out_flags_o   /// bit 0: n out of range, 1: cos above 1.0
);
  logic        en;
  logic [14:0] t;
  logic [9:0]  n;
  logic [15:0] spec;

  brdf_arch_shell #(.LatencyCycles(2)) u_shell (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .in_valid_i (in_valid_i),
    .in_ready_o (in_ready_o),
    .in_cos_i   (in_cos_i),
    .in_n_i     (in_n_i),
    .out_valid_o(out_valid_o),
    .out_ready_i(out_ready_i),
    .out_spec_o (out_spec_o),
    .out_flags_o(out_flags_o),
    .en_o       (en),
    .t_o        (t),
    .n_o        (n),
    .core_spec_i(spec)
  );

  brdf_schlick_core u_core (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (en),
    .t_i   (t),
    .n_i   (n),
    .spec_o(spec)
  );
endmodule
