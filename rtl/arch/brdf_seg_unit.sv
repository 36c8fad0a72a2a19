// brdf_seg_unit: the paper's parabola in psi up to a per-n join psi1, then a C1 tail
// K (psie - psi)^2 that reaches 0 with zero slope at psie; brdf_unit's contract.
//
// Bit for bit brdf::arch::seg_core() behind brdf::arch::shell_eval() (model/arch_fit.cpp):
// brdf_cheb_core (cheb-rom's datapath) with brdf_seg_select choosing the Horner coefficients and
// variable per piece. psi1(n) minimises the max abs error against cos^n over [0, pi/2].
// Latency 5 cycles (brdf_acos 2, then 3), fully pipelined. Ports and flags as brdf_unit (see
// brdf_arch_shell).
module brdf_seg_unit (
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

  brdf_arch_shell #(.LatencyCycles(5)) u_shell (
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

  logic [9:0]  sel_n;
  logic [17:0] sel_psi;  // Q1.17
  logic [25:0] sel_a;    // Q.16 signed
  logic [21:0] sel_b;
  logic [17:0] sel_c;
  logic [17:0] sel_x;    // Q1.17

  brdf_seg_select u_select (
    .n_i  (sel_n),
    .psi_i(sel_psi),
    .a_o  (sel_a),
    .b_o  (sel_b),
    .c_o  (sel_c),
    .x_o  (sel_x)
  );

  brdf_cheb_core #(.ZeroPastVertex(0)) u_core (
    .clk_i    (clk_i),
    .rst_ni   (rst_ni),
    .en_i     (en),
    .t_i      (t),
    .n_i      (n),
    .sel_n_o  (sel_n),
    .sel_psi_o(sel_psi),
    .sel_a_i  (sel_a),
    .sel_b_i  (sel_b),
    .sel_c_i  (sel_c),
    .sel_x_i  (sel_x),
    .spec_o   (spec)
  );
endmodule
