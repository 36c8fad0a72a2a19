// brdf_pow_core: t^n by LSB-first square and multiply, unrolled into one stage per bit of n.
//
// Bit for bit brdf::arch::pow_core() (model/arch.cpp). p and r are Q1.20 unsigned (<= 1.0):
//   p_0 = t << 6, r_0 = 1.0
//   stage k (k = 0..9): r_(k+1) = n[k] ? round(r_k * p_k) : r_k
//                       p_(k+1) = round(p_k * p_k)          (stages 0..8 only)
//   spec = round(r_10 >> 5)                                  Q1.15
// round() is brdf_round: add half, shift right by 20 (round half up).
// Latency 10 register stages (the last one holds spec), en_i low holds all of them.
// Multipliers: 10 conditional 21x21 (r * p) and 9 squarings 21x21.
module brdf_pow_core (
  input  logic                       clk_i,   /// clock, rising edge
  input  logic                       rst_ni,  /// asynchronous reset, active low
  input  logic                       en_i,    /// advance the pipeline
  input  logic [brdf_pkg::CosFrac:0] t_i,     /// t, Q1.14 unsigned, 1..16384
  input  brdf_pkg::n_t               n_i,     /// n, 1..1000
  output brdf_pkg::spec_t            spec_o   /// t^n, Q1.15 unsigned
);
  localparam int Frac   = brdf_pkg::PowFrac;    // Q1.20
  localparam int W      = Frac + 1;  // p, r width
  localparam int Stages = brdf_pkg::PowStages;  // one per bit of n
  localparam int OutW   = brdf_pkg::OutWidth;

  // Stage inputs: index k is what stage k reads (k = 0: the module inputs).
  logic [W-1:0] p_in   [Stages];
  logic [W-1:0] r_in   [Stages];
  brdf_pkg::n_t n_in   [Stages];
  logic [W-1:0] p_q    [Stages];
  logic [W-1:0] r_q    [Stages];
  brdf_pkg::n_t n_q    [Stages];
  logic [W-1:0] p_d    [Stages];
  logic [W-1:0] r_d    [Stages];
  brdf_pkg::n_t n_d    [Stages];

  assign p_in[0] = {t_i, {(Frac - brdf_pkg::CosFrac){1'b0}}};  // Q1.14 -> Q1.20
  assign r_in[0] = W'(1) << Frac;
  assign n_in[0] = n_i;

  for (genvar k = 0; k < Stages; k++) begin : gen_stage
    if (k > 0) begin : gen_link
      assign p_in[k] = p_q[k-1];
      assign r_in[k] = r_q[k-1];
      assign n_in[k] = n_q[k-1];
    end
    logic signed [2*W:0]   rp_full;  // r * p, Q.40 (sign bit 0)
    logic signed [2*W:0]   pp_full;  // p * p, Q.40
    logic signed [W:0]     rp_rnd, pp_rnd;  // rounded to Q.20; <= 1.0, so W bits hold it
    logic                  unused_rnd_msbs;
    assign rp_full = $signed({1'b0, r_in[k]}) * $signed({1'b0, p_in[k]});
    assign pp_full = $signed({1'b0, p_in[k]}) * $signed({1'b0, p_in[k]});
    brdf_round #(.InWidth(2 * W + 1), .OutWidth(W + 1), .Shift(Frac)) u_rp (
      .in_i (rp_full),
      .out_o(rp_rnd)
    );
    brdf_round #(.InWidth(2 * W + 1), .OutWidth(W + 1), .Shift(Frac)) u_pp (
      .in_i (pp_full),
      .out_o(pp_rnd)
    );
    assign unused_rnd_msbs = rp_rnd[W] ^ pp_rnd[W];
    assign r_d[k] = !en_i ? r_q[k] : (n_in[k][k] ? rp_rnd[W-1:0] : r_in[k]);
    assign p_d[k] = en_i ? pp_rnd[W-1:0] : p_q[k];
    assign n_d[k] = en_i ? n_in[k] : n_q[k];

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        p_q[k] <= '0;
        r_q[k] <= '0;
        n_q[k] <= '0;
      end else begin
        p_q[k] <= p_d[k];
        r_q[k] <= r_d[k];
        n_q[k] <= n_d[k];
      end
    end
  end

  // The last stage's p and n are not needed (synthesis removes them).
  logic [W-1:0] unused_p_last;
  brdf_pkg::n_t unused_n_last;
  logic signed [W:0] spec_rnd;  // r_10 rounded to Q1.15
  logic [W-OutW:0] unused_spec_msbs;
  assign unused_p_last = p_q[Stages-1];
  assign unused_n_last = n_q[Stages-1];
  brdf_round #(.InWidth(W + 1), .OutWidth(W + 1), .Shift(Frac - brdf_pkg::OutFrac)) u_out (
    .in_i ($signed({1'b0, r_q[Stages-1]})),
    .out_o(spec_rnd)
  );
  // The rounding of the final r happens after the last register: spec_o is combinational from
  // r_q[9] (a rounding adder), not registered again, so the latency stays 10.
  assign spec_o = spec_rnd[OutW-1:0];
  assign unused_spec_msbs = spec_rnd[W:OutW];
endmodule
