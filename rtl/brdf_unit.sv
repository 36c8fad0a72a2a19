// brdf_unit: the brdfsim top, cos^n(psi) from cos psi (Q1.14) and n, as a valid/ready stream.
//
// Bit for bit brdf::eval() (model/golden.cpp). Input conditioning is combinational in front of
// brdf_acos stage 1 (this module adds no register stage of its own):
//   n    -> clamped to [1, 1000]; flags[0] = n was 0 or above 1000
//   cos  -> saturated to 16384 (1.0); flags[1] = cos was above 1.0
//   u    =  (1.0 - saturated cos) truncated to Q0.14 (only its low 14 bits are meaningful)
//   zero =  saturated cos <= 0: the output is forced to 0 (the flags still report)
// then psi = brdf_acos(u) (AcosStages = 2) and spec = brdf_core(psi, n, zero) (CoreStages = 3).
//
// Latency: LatencyCycles = AcosStages + CoreStages = 5. A transfer accepted in cycle c
// (in_valid_i && in_ready_o at the rising edge ending cycle c) leaves in cycle c + 5
// (out_valid_o high) when out_ready_i is held high. Fully pipelined: one result per clock.
// Flow control: one global enable, en = !out_valid_o || out_ready_i. The whole pipe, valid bits
// included, advances when en is high and holds while a result waits at the output, so nothing
// is lost, duplicated or reordered, and a held result stays stable. Bubbles inside the pipe
// are not squeezed out during a stall.
// Combinational paths: in_ready_o = en depends combinationally on out_valid_o (a register) and
// on out_ready_i. No other input reaches an output within the cycle; out_* come from registers.
// Reset: rst_ni clears every register, valid bits and data alike. out_spec_o and out_flags_o
// are 0 whenever out_valid_o is 0 (a bubble carries zero data), so a 4-state simulation shows
// no X on the outputs after reset even while the inputs are X and in_valid_i is low.
// Formats: in_cos_i Q1.14 two's complement; in_n_i unsigned integer (legal 1..1000);
// out_spec_o Q1.15 unsigned, 0..32768 (= 1.0); out_flags_o bit 0 n out of range, bit 1 cos
// above 1.0.
// Not guaranteed: parameter values other than the brdf_pkg defaults (the datapath widths are
// fixed in brdf_pkg; the parameters exist to name the port formats).
module brdf_unit #(
  parameter int CosWidth  = brdf_pkg::CosWidth,  /// cos port width (Q1.14, two's complement)
  parameter int OutWidth  = brdf_pkg::OutWidth,  /// spec port width (Q1.15, unsigned)
  parameter int FlagWidth = brdf_pkg::FlagWidth  /// flag port width (2)
) (
  input  logic                        clk_i,        /// clock, rising edge
  input  logic                        rst_ni,       /// asynchronous reset, active low
  input  logic                        in_valid_i,   /// input transfer offered
  output logic                        in_ready_o,   /// input accepted: comb. of out_ready_i
  input  logic [CosWidth-1:0]         in_cos_i,     /// cos psi, Q1.14 two's complement
  input  logic [brdf_pkg::NWidth-1:0] in_n_i,       /// specular exponent, legal 1..1000
  output logic                        out_valid_o,  /// result offered
  input  logic                        out_ready_i,  /// result taken
  output logic [OutWidth-1:0]         out_spec_o,   /// approximation of cos^n, Q1.15 unsigned
  output logic [FlagWidth-1:0]        out_flags_o   /// bit 0: n out of range, 1: cos above 1.0
);
  localparam int NWidth        = brdf_pkg::NWidth;
  localparam int UWidth        = brdf_pkg::UWidth;
  localparam int PsiWidth      = brdf_pkg::PsiWidth;
  localparam int AcosStages    = brdf_pkg::AcosStages;
  localparam int LatencyCycles = brdf_pkg::AcosStages + brdf_pkg::CoreStages;  // = 5

  localparam logic [NWidth-1:0]          NMinCode = NWidth'(brdf_pkg::NMin);
  localparam logic [NWidth-1:0]          NMaxCode = NWidth'(brdf_pkg::NMax);
  localparam logic signed [CosWidth-1:0] CosOne   = CosWidth'(2 ** brdf_pkg::CosFrac);  // 1.0

  // ---- Flow control ------------------------------------------------------------------------
  logic en;  // advance the whole pipeline this cycle

  assign en         = !out_valid_o || out_ready_i;
  assign in_ready_o = en;

  // ---- Input conditioning (combinational, in front of brdf_acos stage 1) ----------------------
  logic                        n_low, n_high;  // n below 1, above 1000
  logic [NWidth-1:0]           n_clamped;      // 1..1000
  logic                        cos_high;       // cos above 1.0
  logic signed [CosWidth-1:0]  cos_sat;        // Q1.14, -2..1.0
  logic                        cos_nonpos;     // saturated cos <= 0: force the output to 0
  logic [CosWidth-1:0]         u_full;         // 1.0 - cos_sat, modulo 2^CosWidth
  logic [UWidth-1:0]           u;              // Q0.14
  logic [CosWidth-UWidth-1:0]  unused_u_msbs;  // u >= 1.0 only for cos <= 0, which is forced 0
  logic [FlagWidth-1:0]        flags;
  logic [FlagWidth-1:0]        flags_in;       // flags of an accepted transfer, 0 in a bubble
  logic                        zero_in;        // output forced to 0: cos <= 0, or a bubble

  assign n_low     = in_n_i < NMinCode;
  assign n_high    = in_n_i > NMaxCode;
  assign n_clamped = n_low ? NMinCode : (n_high ? NMaxCode : in_n_i);

  assign cos_high   = $signed(in_cos_i) > CosOne;
  assign cos_sat    = cos_high ? CosOne : $signed(in_cos_i);
  assign cos_nonpos = cos_sat[CosWidth-1] || (cos_sat == '0);

  assign u_full        = CosOne - cos_sat;
  assign u             = u_full[UWidth-1:0];  // explicit truncation, as the model's mask
  assign unused_u_msbs = u_full[CosWidth-1:UWidth];

  always_comb begin
    flags    = '0;
    flags[0] = n_low || n_high;
    flags[1] = cos_high;
  end
  assign flags_in = in_valid_i ? flags : '0;
  assign zero_in  = !in_valid_i || cos_nonpos;

  // ---- Side-band delay lines, aligned with the data ------------------------------------------
  // Bit (or field) k of each line is the transfer in register stage k + 1. valid and flags run
  // the whole pipe; zero and n run alongside brdf_acos and then enter brdf_core. A bubble
  // (in_valid_i low) enters with zero = 1 and flags = 0, so it leaves as spec = 0, flags = 0.
  logic [LatencyCycles-1:0]           valid_d, valid_q;
  logic [LatencyCycles*FlagWidth-1:0] flags_d, flags_q;
  logic [AcosStages-1:0]              zero_d, zero_q;
  logic [AcosStages*NWidth-1:0]       n_d, n_q;

  // Shifted by one stage (the oldest entry drops out at the top) when en is high; held otherwise.
  assign valid_d = en ? {valid_q[LatencyCycles-2:0], in_valid_i} : valid_q;
  assign flags_d = en ? {flags_q[(LatencyCycles-1)*FlagWidth-1:0], flags_in} : flags_q;
  assign zero_d  = en ? {zero_q[AcosStages-2:0], zero_in} : zero_q;
  assign n_d     = en ? {n_q[(AcosStages-1)*NWidth-1:0], n_clamped} : n_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
      flags_q <= '0;
      zero_q  <= '1;  // reset contents are bubbles: forced to 0
      n_q     <= '0;
    end else begin
      valid_q <= valid_d;
      flags_q <= flags_d;
      zero_q  <= zero_d;
      n_q     <= n_d;
    end
  end

  // ---- Datapath --------------------------------------------------------------------------------
  logic [PsiWidth-1:0] psi;  // Q1.17, AcosStages after u

  brdf_acos u_acos (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (en),
    .u_i   (u),
    .psi_o (psi)
  );

  brdf_core u_core (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (en),
    .psi_i (psi),
    .n_i   (n_q[AcosStages*NWidth-1 -: NWidth]),
    .zero_i(zero_q[AcosStages-1]),
    .spec_o(out_spec_o)
  );

  assign out_valid_o = valid_q[LatencyCycles-1];
  assign out_flags_o = flags_q[LatencyCycles*FlagWidth-1 -: FlagWidth];
endmodule
