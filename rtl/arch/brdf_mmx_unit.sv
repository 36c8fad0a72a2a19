// brdf_mmx_unit: per-n minimax parabola in psi (max abs error against cos^n over all of
// [0, pi/2]), from a ROM, on cheb-rom's datapath plus the vertex rule; brdf_unit's contract.
//
// Bit for bit brdf::arch::mmx_core() behind brdf::arch::shell_eval() (model/arch_fit.cpp).
// The fitted parabolas of n >= 3 open upwards, and for n >= 14 a plain clamp would let them rise
// again before pi/2, so the core runs with ZeroPastVertex = 1: f = 0 at and past the vertex.
// Latency 5 cycles (brdf_acos 2, then 3), fully pipelined. Ports and flags as brdf_unit (see
// brdf_arch_shell).
module brdf_mmx_unit (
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

  brdf_mmx_rom u_rom (
    .n_i(sel_n),
    .a_o(sel_a),
    .b_o(sel_b),
    .c_o(sel_c)
  );

  brdf_cheb_core #(.ZeroPastVertex(1)) u_core (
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
    .sel_x_i  (sel_psi),
    .spec_o   (spec)
  );
endmodule
