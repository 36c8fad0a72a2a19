// brdf_exp2: 2^y for y <= 0, rounded to the Q1.15 output; the exp2 back end shared by
// brdf_e2l_core and brdf_faithful_core.
//
// Bit for bit brdf::arch::exp2_out() (model/e2l.cpp). With Q = Frac and ER = Frac - ExpBits:
//   y = yi + yf (yi = floor y); y < 2^E2lMinExp -> 0; else
//   e2   = expT[yf[Q-1:ER]] + round(dexp * yf[ER-1:0] / 2^ER)   (Q1.Q, 1..2)
//   spec = round(e2 / 2^(Q - 15 - yi))                          -> Q1.15
// The table is brdf_rom_pkg's TabE2lExpE<ExpBits>F<Frac> (model/e2l.cpp, exp2_table()).
// Latency: combinational (0 cycles): the caller registers spec_o.
// Multipliers: EDiff x ER (the interpolation, in brdf_interp).
// Formats: y_i Q.Frac signed, <= 0; spec_o Q1.15 unsigned.
// Not guaranteed: y_i > 0 (not an input of either core); (ExpBits, Frac) without a table in
// brdf_rom_pkg (the table id is then -1 and elaboration fails on its zero widths).
module brdf_exp2 #(
  parameter int ExpBits = 6,   /// exp2 table: 2^ExpBits segments over [0, 1)
  parameter int Frac    = 20,  /// fraction bits of y and of the table entries
  parameter int YWidth  = 36   /// bits of y, signed
) (
  input  logic signed [YWidth-1:0] y_i,    /// y, Q.Frac signed, <= 0
  output brdf_pkg::spec_t          spec_o  /// 2^y, Q1.15 unsigned
);
  localparam int Q         = Frac;
  localparam int OutWidth  = brdf_pkg::OutWidth;
  localparam int OutFrac   = brdf_pkg::OutFrac;
  localparam int ExpTable  = brdf_rom_pkg::e2l_exp_table(ExpBits, Frac);
  localparam int ER        = Q - ExpBits;   // bits of y's fraction below the exp index
  localparam int YiWidth   = YWidth - Q;    // floor(y)
  localparam int SWidth    = $clog2(Q + 3); // output shift Q - 15 - yi, 0..Q + 2
  localparam int E2Width   = Q + 2;         // 2^yf, Q1.Q
  localparam int SumWidth  = Q + 3;
  localparam int MinExpMag = -brdf_pkg::E2lMinExp;
  localparam logic signed [YWidth-1:0] MinY = -($signed(YWidth'(MinExpMag)) <<< Q);  // E2lMinExp * 2^Q

  logic                         under;  // y < E2lMinExp: 2^y rounds to 0
  logic [YiWidth-1:0]           yi;     // floor(y), E2lMinExp..0 when !under
  logic [SWidth-1:0]            shift;  // Q - 15 - yi
  logic [E2Width-1:0]           e2;     // Q1.Q, 1.0 .. 2.0
  logic [SumWidth-1:0]          half, sum, spec_full;
  logic [SumWidth-OutWidth-1:0] unused_spec_msbs;
  logic [YiWidth-SWidth-1:0]    unused_yi_msbs;

  assign under          = y_i < MinY;
  assign yi             = y_i[YWidth-1:Q];
  assign unused_yi_msbs = yi[YiWidth-1:SWidth];
  assign shift          = SWidth'(Q - OutFrac) - yi[SWidth-1:0];  // modulo 2^SWidth: exact
  brdf_interp #(.Table(ExpTable), .RestBits(ER), .OutWidth(E2Width)) u_exp (
    .addr_i (y_i[Q-1:ER]),
    .rest_i (y_i[ER-1:0]),
    .value_o(e2)
  );
  assign half             = SumWidth'(1) << (shift - SWidth'(1));
  assign sum              = SumWidth'(e2) + half;
  assign spec_full        = sum >> shift;
  assign unused_spec_msbs = spec_full[SumWidth-1:OutWidth];
  assign spec_o = under ? '0 : spec_full[OutWidth-1:0];
endmodule
