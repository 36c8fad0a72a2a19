// brdf_e2l_core: t^n = exp2(n * log2 t) with 64-entry base + difference tables and linear
// interpolation, as a GPU special-function unit does it.
//
// Bit for bit brdf::arch::e2l_core() (model/arch.cpp):
//   stage 1: t = 2^e * (1 + f): leading one at bit p, e = p - 14, f Q0.14;
//            L = e + logT[f[13:8]] + round(dlog * f[7:0] / 2^8)        -> L Q.20 signed, <= 0
//   stage 2: y = n * L                                                -> y Q.20 signed, <= 0
//   stage 3: y = yi + yf (yi = floor y); y < -17 -> 0; else
//            e2 = expT[yf[19:14]] + round(dexp * yf[13:0] / 2^14)      (Q1.20, 1..2)
//            spec = round(e2 / 2^(5 - yi))                            -> spec Q1.15
// Tables: brdf_e2l_log_rom, brdf_e2l_exp_rom (generated from the model). Latency 3.
// Multipliers: 15x8 (log interpolation), 10x26 (n * L), 15x14 (exp interpolation).
module brdf_e2l_core (
  input  logic        clk_i,   /// clock, rising edge
  input  logic        rst_ni,  /// asynchronous reset, active low
  input  logic        en_i,    /// advance the pipeline
  input  logic [14:0] t_i,     /// t, Q1.14 unsigned, 1..16384 (0: any output)
  input  logic [9:0]  n_i,     /// n, 1..1000
  output logic [15:0] spec_o   /// approximation of t^n, Q1.15 unsigned
);
  // ---- Stage 1: log2 t ----------------------------------------------------------------------
  logic [3:0]         s1_p;     // leading one position, 0..14
  logic [3:0]         s1_zp;    // 14 - p = -e
  logic [14:0]        s1_norm;  // t << (14 - p): leading one at bit 14
  logic [19:0]        s1_lbase;
  logic [14:0]        s1_ldiff;
  logic [22:0]        s1_lprod;  // dlog * f[7:0], Q.28
  logic signed [15:0] s1_linterp;  // rounded to Q.20
  logic signed [25:0] s1_l;  // Q.20, -14..0
  logic signed [25:0] s1_d, s1_q;
  logic [9:0]         s1_n_d, s1_n_q;
  logic               unused_norm_msb, unused_linterp_sign;

  always_comb begin
    s1_p = 4'd0;
    for (int i = 0; i < 15; i++) begin
      if (t_i[i]) s1_p = 4'(i);
    end
  end
  assign s1_zp   = 4'd14 - s1_p;
  assign s1_norm = t_i << s1_zp;
  assign unused_norm_msb = s1_norm[14];

  brdf_e2l_log_rom u_log (
    .idx_i (s1_norm[13:8]),
    .base_o(s1_lbase),
    .diff_o(s1_ldiff)
  );
  assign s1_lprod = 23'(s1_ldiff) * 23'(s1_norm[7:0]);
  brdf_round #(.InWidth(24), .OutWidth(16), .Shift(8)) u_lrnd (
    .in_i ($signed({1'b0, s1_lprod})),
    .out_o(s1_linterp)
  );
  assign unused_linterp_sign = s1_linterp[15];
  assign s1_l = $signed({6'd0, s1_lbase}) + $signed({11'd0, s1_linterp[14:0]}) -
                $signed({2'b00, s1_zp, 20'd0});
  assign s1_d   = en_i ? s1_l : s1_q;
  assign s1_n_d = en_i ? n_i : s1_n_q;

  // ---- Stage 2: y = n * L -------------------------------------------------------------------
  logic signed [36:0] s2_y, s2_d, s2_q;  // |y| <= 1000 * 14 * 2^20 < 2^34
  assign s2_y = $signed({27'd0, s1_n_q}) * $signed({{11{s1_q[25]}}, s1_q});
  assign s2_d = en_i ? s2_y : s2_q;

  // ---- Stage 3: exp2 ------------------------------------------------------------------------
  localparam logic signed [36:0] MinY = -37'sd17825792;  // -17 * 2^20
  logic               s3_under;  // y < -17: 2^y rounds to 0
  logic signed [16:0] s3_yi;     // floor(y), -17..0 when !s3_under
  logic [4:0]         s3_shift;  // 5 - yi, 5..22
  logic [20:0]        s3_ebase;
  logic [14:0]        s3_ediff;
  logic [28:0]        s3_eprod;  // dexp * yf[13:0], Q.34
  logic signed [15:0] s3_einterp;
  logic [21:0]        s3_e2;     // Q1.20, 1.0 .. 2.0
  logic [22:0]        s3_half, s3_sum;
  logic [22:0]        s3_spec_full;
  logic [15:0]        s3_d, s3_q;
  logic               unused_einterp_sign;
  logic [6:0]         unused_spec_msbs;
  logic [11:0]        unused_yi_msbs;

  assign s3_under = s2_q < MinY;
  assign s3_yi    = s2_q[36:20];
  assign unused_yi_msbs = s3_yi[16:5];
  assign s3_shift = 5'd5 - s3_yi[4:0];  // modulo 32: exact for yi in -17..0
  brdf_e2l_exp_rom u_exp (
    .idx_i (s2_q[19:14]),
    .base_o(s3_ebase),
    .diff_o(s3_ediff)
  );
  assign s3_eprod = 29'(s3_ediff) * 29'(s2_q[13:0]);
  brdf_round #(.InWidth(30), .OutWidth(16), .Shift(14)) u_ernd (
    .in_i ($signed({1'b0, s3_eprod})),
    .out_o(s3_einterp)
  );
  assign unused_einterp_sign = s3_einterp[15];
  assign s3_e2   = 22'(s3_ebase) + 22'(s3_einterp[14:0]);
  assign s3_half = 23'(1) << (s3_shift - 5'd1);
  assign s3_sum  = 23'(s3_e2) + s3_half;
  assign s3_spec_full = s3_sum >> s3_shift;
  assign unused_spec_msbs = s3_spec_full[22:16];
  assign s3_d = !en_i ? s3_q : (s3_under ? 16'd0 : s3_spec_full[15:0]);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_q   <= '0;
      s1_n_q <= '0;
      s2_q   <= '0;
      s3_q   <= '0;
    end else begin
      s1_q   <= s1_d;
      s1_n_q <= s1_n_d;
      s2_q   <= s2_d;
      s3_q   <= s3_d;
    end
  end

  assign spec_o = s3_q;
endmodule
