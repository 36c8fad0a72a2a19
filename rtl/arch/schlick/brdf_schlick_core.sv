// brdf_schlick_core: Schlick's rational approximation t / (n - n t + t) = t / (t + n u).
//
// Bit for bit brdf::arch::schlick_core() (model/arch.cpp):
//   stage 1: u = 1 - t (Q0.14), d = t + n*u (Q.14), num = t * 2^15 + floor(d / 2)
//   stage 2: spec = floor(num / d)   (the quotient rounded to nearest, ties down), Q1.15
// Latency 2, en_i low holds both stages. One 10x15 multiplier and one combinational 30/25-bit
// unsigned divider (the critical path; a radix-2 pipelined divider would add 15 stages).
module brdf_schlick_core (
  input  logic                       clk_i,   /// clock, rising edge
  input  logic                       rst_ni,  /// asynchronous reset, active low
  input  logic                       en_i,    /// advance the pipeline
  input  logic [brdf_pkg::CosFrac:0] t_i,     /// t, Q1.14 unsigned, 1..16384 (0: any output)
  input  brdf_pkg::n_t               n_i,     /// n, 1..1000
  output brdf_pkg::spec_t            spec_o   /// approximation of t^n, Q1.15 unsigned
);
  localparam int TWidth   = brdf_pkg::CosFrac + 1;            // t and u, Q1.14 and Q0.14
  localparam int DWidth   = brdf_pkg::NWidth + TWidth;        // d = t + n*u
  localparam int OutFrac  = brdf_pkg::OutFrac;
  localparam int NumWidth = TWidth + OutFrac;                 // num = t * 2^15 + d / 2
  localparam int OutW     = brdf_pkg::OutWidth;
  localparam logic [TWidth-1:0] TOne = TWidth'(2 ** brdf_pkg::CosFrac);  // 1.0, Q1.14

  logic [TWidth-1:0]   s1_u;
  logic [DWidth-1:0]   s1_d;    // t + n*u <= 16384 + 1000 * 16383 < 2^24
  logic [NumWidth-1:0] s1_num;  // t * 2^15 + d / 2 < 2^30
  logic [DWidth-1:0]   s1_d_d, s1_d_q;
  logic [NumWidth-1:0] s1_num_d, s1_num_q;

  assign s1_u   = TOne - t_i;
  assign s1_d   = DWidth'(t_i) + DWidth'(n_i) * DWidth'(s1_u);
  assign s1_num = {t_i, {OutFrac{1'b0}}} + NumWidth'(s1_d[DWidth-1:1]);
  assign s1_d_d   = en_i ? s1_d : s1_d_q;
  assign s1_num_d = en_i ? s1_num : s1_num_q;

  logic [NumWidth-1:0]      s2_quot;  // <= 32768 for t >= 1 (d >= t)
  logic [OutW-1:0]          s2_d, s2_spec_q;
  logic [NumWidth-OutW-1:0] unused_q_msbs;
  // d = 0 only for t = 0 (then the shell forces 0); the divider's result is then unused.
  assign s2_quot = s1_num_q / NumWidth'(s1_d_q);
  assign unused_q_msbs = s2_quot[NumWidth-1:OutW];
  assign s2_d = en_i ? s2_quot[OutW-1:0] : s2_spec_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_d_q    <= '0;
      s1_num_q  <= '0;
      s2_spec_q <= '0;
    end else begin
      s1_d_q    <= s1_d_d;
      s1_num_q  <= s1_num_d;
      s2_spec_q <= s2_d;
    end
  end

  assign spec_o = s2_spec_q;
endmodule
