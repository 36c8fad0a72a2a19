// brdf_unit: the brdfsim top, cos^n(psi) from cos psi and n as a valid/ready stream, for every
// architecture of the trade-off: the parameter Arch picks the core behind one shell.
//
// The default (Arch = ArchPaper) is the unit of Romanyuk et al. (2022): brdf_acos, then the
// parabola (A(n) psi + B(n)) psi + C with the paper's fitted A(n), B(n) and C. The other
// architectures are selected the way ibex selects its implementations: one parameter, one
// interface, a named generate branch each (model/arch_manifest.def lists the configurations;
// brdf::arch::all() holds their golden models):
//   ArchPaper, ArchCheb, ArchMinimax, ArchSegmented  brdf_horner_core with the family's
//                                  coefficient source (paper fits, eq. 3.5 ROM, minimax ROM,
//                                  segmented select)
//   ArchE2l      brdf_e2l_core, knobs CosWidth, LogBits, ExpBits, Frac
//   ArchPow      brdf_pow_core     ArchLyon  brdf_lyon_core     ArchSchlick  brdf_schlick_core
// Bit for bit the architecture's golden model behind brdf::shell_eval() (model/shell.hpp).
//
// Latency: brdf_pkg::latency_cycles(Arch) (5 for the paper's unit), fully pipelined: a transfer
// accepted in cycle c leaves in cycle c + latency when out_ready_i is held high.
// Flow control, reset and combinational paths: brdf_shell (in_ready_o is combinational from
// out_ready_i; no other input reaches an output within the cycle; out_spec_o and out_flags_o
// are 0 whenever out_valid_o is 0).
// Formats: in_cos_i Q1.(CosWidth - 2) two's complement (Q1.14 by default: 1.0 = 16384; codes
// above 1.0 saturate, flag bit 1); in_n_i unsigned, legal NMin..NMax (others clamp, flag bit 0);
// out_spec_o Q1.15 unsigned, 0..32768 (= 1.0); cos <= 0 gives 0.
// Not guaranteed: Arch values brdf_pkg does not define; CosWidth other than 16 except for
// ArchE2l; exp2log2 knobs without a table in brdf_rom_pkg (elaboration fails).
module brdf_unit #(
  parameter int Arch     = brdf_pkg::ArchPaper,  /// architecture: one of brdf_pkg::Arch*
  parameter int CosWidth = brdf_pkg::CosWidth,   /// in_cos_i bits, Q1.(CosWidth - 2)
  parameter int LogBits  = 6,                    /// exp2log2: log2 table index bits
  parameter int ExpBits  = 6,                    /// exp2log2: exp2 table index bits
  parameter int Frac     = 20                    /// exp2log2: fraction bits of log2 t, n log2 t
) (
  input  logic                clk_i,        /// clock, rising edge
  input  logic                rst_ni,       /// asynchronous reset, active low
  input  logic                in_valid_i,   /// input transfer offered
  output logic                in_ready_o,   /// input accepted: comb. of out_ready_i
  input  logic [CosWidth-1:0] in_cos_i,     /// cos psi, Q1.(CosWidth - 2) two's complement
  input  brdf_pkg::n_t        in_n_i,       /// specular exponent, legal NMin..NMax
  output logic                out_valid_o,  /// result offered
  input  logic                out_ready_i,  /// result taken
  output brdf_pkg::spec_t     out_spec_o,   /// approximation of cos^n, Q1.15 unsigned
  output brdf_pkg::flags_t    out_flags_o   /// bit 0: n out of range, 1: cos above 1.0
);
  localparam int LatencyCycles = brdf_pkg::latency_cycles(Arch);

  logic                en;    // advance every stage of the core
  logic [CosWidth-2:0] t;     // saturated cos, Q1.(CosWidth - 2) unsigned
  brdf_pkg::n_t        n;     // clamped n
  brdf_pkg::spec_t     spec;  // the core's result, forced to 0 by the shell where cos <= 0

  brdf_shell #(
    .LatencyCycles(LatencyCycles),
    .CosWidth     (CosWidth)
  ) u_shell (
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

  if (Arch == brdf_pkg::ArchPaper || Arch == brdf_pkg::ArchCheb ||
      Arch == brdf_pkg::ArchMinimax || Arch == brdf_pkg::ArchSegmented) begin : gen_horner
    // The paper's datapath; the family chooses A, B, C and the Horner variable x in its
    // stage 3 from the n and psi the core hands out.
    brdf_pkg::n_t                   sel_n;
    brdf_pkg::psi_t                 sel_psi;
    logic [brdf_pkg::AWidth-1:0]    sel_a;  // Q.16 signed
    logic [brdf_pkg::BWidth-1:0]    sel_b;  // Q.16 signed
    logic [brdf_pkg::CWidth-1:0]    sel_c;  // Q.16 signed
    brdf_pkg::psi_t                 sel_x;  // Q1.17 unsigned

    if (Arch == brdf_pkg::ArchPaper) begin : gen_paper
      brdf_paper_coef u_coef (
        .n_i(sel_n),
        .a_o(sel_a),
        .b_o(sel_b),
        .c_o(sel_c)
      );
      assign sel_x = sel_psi;
    end else if (Arch == brdf_pkg::ArchSegmented) begin : gen_segmented
      brdf_seg_select u_select (
        .n_i  (sel_n),
        .psi_i(sel_psi),
        .a_o  (sel_a),
        .b_o  (sel_b),
        .c_o  (sel_c),
        .x_o  (sel_x)
      );
    end else begin : gen_coef_rom
      // cheb-rom and minimax: A, B, C of every n from a ROM, fields {C, B, A}.
      localparam int Table = (Arch == brdf_pkg::ArchCheb) ? brdf_rom_pkg::TabCheb
                                                          : brdf_rom_pkg::TabMinimax;
      brdf_rom #(.Table(Table)) u_rom (
        .addr_i(sel_n),
        .data_o({sel_c, sel_b, sel_a})
      );
      assign sel_x = sel_psi;
    end

    brdf_horner_core #(
      .ZeroPastVertex((Arch == brdf_pkg::ArchMinimax) ? 1 : 0)
    ) u_core (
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
  end else if (Arch == brdf_pkg::ArchE2l) begin : gen_e2l
    brdf_e2l_core #(
      .CosWidth(CosWidth),
      .LogBits (LogBits),
      .ExpBits (ExpBits),
      .Frac    (Frac)
    ) u_core (
      .clk_i (clk_i),
      .rst_ni(rst_ni),
      .en_i  (en),
      .t_i   (t),
      .n_i   (n),
      .spec_o(spec)
    );
  end else if (Arch == brdf_pkg::ArchPow) begin : gen_pow
    brdf_pow_core u_core (
      .clk_i(clk_i), .rst_ni(rst_ni), .en_i(en), .t_i(t), .n_i(n), .spec_o(spec)
    );
  end else if (Arch == brdf_pkg::ArchLyon) begin : gen_lyon
    brdf_lyon_core u_core (
      .clk_i(clk_i), .rst_ni(rst_ni), .en_i(en), .t_i(t), .n_i(n), .spec_o(spec)
    );
  end else begin : gen_schlick
    brdf_schlick_core u_core (
      .clk_i(clk_i), .rst_ni(rst_ni), .en_i(en), .t_i(t), .n_i(n), .spec_o(spec)
    );
  end
endmodule
