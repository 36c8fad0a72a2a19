// brdf_lyon_core: Lyon's approximation (1 - (n/8)(1 - t))^8 (Apple TR 43, 1993), g = 8.
//
// Bit for bit brdf::arch::lyon_core() (model/arch.cpp):
//   stage 1: u = 1 - t (Q0.14); v = 1.0 - n*u at Q1.17 (n*u at Q.14 read as Q.17 is the
//            exact /8); v <= 0 -> 0                                            -> v  Q1.17
//   stage 2: v2 = round(v * v)                                                 -> v2 Q1.17
//   stage 3: v4 = round(v2 * v2)                                               -> v4 Q1.17
//   stage 4: v8 = round(v4 * v4), spec = round(v8 >> 2)                        -> spec Q1.15
// round() is brdf_round (add half, shift right). Latency 4, en_i low holds every stage.
// Multipliers: 10x15 (n*u) and three 18x18 squarings.
module brdf_lyon_core (
  input  logic                       clk_i,   /// clock, rising edge
  input  logic                       rst_ni,  /// asynchronous reset, active low
  input  logic                       en_i,    /// advance the pipeline
  input  logic [brdf_pkg::CosFrac:0] t_i,     /// t, Q1.14 unsigned, 1..16384
  input  brdf_pkg::n_t               n_i,     /// n, 1..1000
  output brdf_pkg::spec_t            spec_o   /// approximation of t^n, Q1.15 unsigned
);
  localparam int Frac    = brdf_pkg::LyonFrac;
  localparam int W       = Frac + 1;  // v, v2, v4 (<= 1.0)
  localparam int TWidth  = brdf_pkg::CosFrac + 1;        // t and u, Q1.14 and Q0.14
  localparam int NuWidth = brdf_pkg::NWidth + TWidth;    // n*u, unsigned
  localparam int VWidth  = NuWidth + 2;                  // 1.0 - n*u: a sign bit and 1.0's
  localparam int OutW    = brdf_pkg::OutWidth;
  localparam logic [TWidth-1:0] TOne = TWidth'(2 ** brdf_pkg::CosFrac);  // 1.0, Q1.14

  // Stage 1
  logic [TWidth-1:0]        s1_u;
  logic [NuWidth-1:0]       s1_nu;  // <= 1000 * 16383 < 2^24
  logic signed [VWidth-1:0] s1_v;   // 1.0 - n*u, Q.17
  logic [W-1:0]             s1_d, s1_q;
  assign s1_u  = TOne - t_i;
  assign s1_nu = NuWidth'(n_i) * NuWidth'(s1_u);
  assign s1_v  = $signed(VWidth'(1) <<< Frac) - $signed(VWidth'(s1_nu));
  assign s1_d  = !en_i ? s1_q : (s1_v <= $signed(VWidth'(0)) ? '0 : s1_v[W-1:0]);

  // Stages 2..4: rounded squarings
  logic signed [2*W:0] s2_sq, s3_sq, s4_sq;
  logic signed [W:0]   s2_r, s3_r, s4_r;
  logic [W-1:0]        s2_d, s2_q, s3_d, s3_q;
  logic signed [W:0]   s4_spec;
  logic [OutW-1:0]     s4_d, s4_q;
  logic [2:0]          unused_msbs;  // one per squaring
  logic [W-OutW:0]     unused_spec_msbs;

  assign s2_sq = $signed({1'b0, s1_q}) * $signed({1'b0, s1_q});
  assign s3_sq = $signed({1'b0, s2_q}) * $signed({1'b0, s2_q});
  assign s4_sq = $signed({1'b0, s3_q}) * $signed({1'b0, s3_q});
  brdf_round #(.InWidth(2 * W + 1), .OutWidth(W + 1), .Shift(Frac)) u_r2 (.in_i(s2_sq), .out_o(s2_r));
  brdf_round #(.InWidth(2 * W + 1), .OutWidth(W + 1), .Shift(Frac)) u_r3 (.in_i(s3_sq), .out_o(s3_r));
  brdf_round #(.InWidth(2 * W + 1), .OutWidth(W + 1), .Shift(Frac)) u_r4 (.in_i(s4_sq), .out_o(s4_r));
  brdf_round #(.InWidth(W + 1), .OutWidth(W + 1), .Shift(Frac - brdf_pkg::OutFrac)) u_out (
    .in_i (s4_r),
    .out_o(s4_spec)
  );
  assign unused_msbs      = {s2_r[W], s3_r[W], s4_r[W]};
  assign unused_spec_msbs = s4_spec[W:OutW];
  assign s2_d = en_i ? s2_r[W-1:0] : s2_q;
  assign s3_d = en_i ? s3_r[W-1:0] : s3_q;
  assign s4_d = en_i ? s4_spec[OutW-1:0] : s4_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_q <= '0;
      s2_q <= '0;
      s3_q <= '0;
      s4_q <= '0;
    end else begin
      s1_q <= s1_d;
      s2_q <= s2_d;
      s3_q <= s3_d;
      s4_q <= s4_d;
    end
  end

  assign spec_o = s4_q;
endmodule
