// brdf_exp2: 2^y for y <= 0, rounded to the Q1.15 output or with its rounding given; the exp2
// back end shared by brdf_e2l_core and brdf_fai_pipe (faithful, correct).
//
// Bit for bit brdf::arch::exp2_out() (model/e2l.cpp) and the last stage of cor_eval()
// (model/correct.cpp). With Q = Frac and ER = Frac - (the table's address bits):
//   y = yi + yf (yi = floor y); y < 2^E2lMinExp -> 0; else
//   e2   = the table's interpolation at yf (brdf_interp)             (Q1.Q, 1..2)
//   spec = floor(e2 / 2^sh) + r, sh = Q - 15 - yi >= 1, r = bit sh-1 of e2 (round to nearest,
//          ties up: the same as (e2 + 2^(sh-1)) >> sh), or up_i when ovr_i (the rounding a
//          caller knows better)                                            -> Q1.15
// Latency: combinational (0 cycles): the caller registers spec_o.
// Multipliers: those of brdf_interp (one for a linear table, two for a quadratic one).
// Formats: y_i Q.Frac signed, <= 0; spec_o Q1.15 unsigned.
// Not guaranteed: y_i > 0 (not an input of any core); a table id of -1 (knobs without a table in
// brdf_rom_pkg: elaboration fails on its zero widths); Frac < 16 (the shift would reach 0).
module brdf_exp2 #(
  parameter int Table  = 0,   /// the 2^yf table of brdf_rom_pkg over [0, 1), at Q1.Frac
  parameter int Frac   = 20,  /// fraction bits of y and of the table entries
  parameter int YWidth = 36   /// bits of y, signed
) (
  input  logic signed [YWidth-1:0] y_i,    /// y, Q.Frac signed, <= 0
  input  logic                     ovr_i,  /// replace the rounding: floor(2^y) + up_i
  input  logic                     up_i,   /// with ovr_i: round up
  output brdf_pkg::spec_t          spec_o  /// 2^y, Q1.15 unsigned
);
  localparam int Q         = Frac;
  localparam int OutWidth  = brdf_pkg::OutWidth;
  localparam int OutFrac   = brdf_pkg::OutFrac;
  localparam int ER        = Q - brdf_rom_pkg::addr_width(Table);  // y's fraction below the index
  localparam int YiWidth   = YWidth - Q;    // floor(y)
  localparam int SWidth    = $clog2(Q + 3); // output shift Q - 15 - yi, 0..Q + 2
  localparam int E2Width   = Q + 2;         // 2^yf, Q1.Q
  localparam int MinExpMag = -brdf_pkg::E2lMinExp;
  localparam logic signed [YWidth-1:0] MinY = -($signed(YWidth'(MinExpMag)) <<< Q);  // E2lMinExp * 2^Q

  logic                         under;  // y < E2lMinExp: 2^y rounds to 0
  logic [YiWidth-1:0]           yi;     // floor(y), E2lMinExp..0 when !under
  logic [SWidth-1:0]            shift;  // Q - 15 - yi
  logic [E2Width-1:0]           e2;     // Q1.Q, 1.0 .. 2.0
  logic [E2Width-1:0]           floor_e2, sum;  // sum < 2^(E2Width - 1): no carry out
  logic                         round_bit;
  logic [E2Width-OutWidth-1:0]  unused_spec_msbs;
  logic [YiWidth-SWidth-1:0]    unused_yi_msbs;

  assign under          = y_i < MinY;
  assign yi             = y_i[YWidth-1:Q];
  assign unused_yi_msbs = yi[YiWidth-1:SWidth];
  assign shift          = SWidth'(Q - OutFrac) - yi[SWidth-1:0];  // modulo 2^SWidth: exact
  brdf_interp #(.Table(Table), .RestBits(ER), .OutWidth(E2Width)) u_exp (
    .addr_i (y_i[Q-1:ER]),
    .rest_i (y_i[ER-1:0]),
    .value_o(e2)
  );
  assign floor_e2         = e2 >> shift;
  assign round_bit        = ovr_i ? up_i : e2[shift - SWidth'(1)];
  assign sum              = floor_e2 + E2Width'(round_bit);
  assign unused_spec_msbs = sum[E2Width-1:OutWidth];
  assign spec_o = under ? '0 : sum[OutWidth-1:0];
endmodule
