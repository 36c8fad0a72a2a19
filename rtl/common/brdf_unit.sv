// brdf_unit: the brdfsim top, cos^n(psi) from cos psi and n as a valid/ready stream, for every
// architecture of the trade-off: one stream shell (flow control, input conditioning, side-band
// delay lines, output forcing) around the core the parameter Arch picks.
//
// The default (Arch = ArchPaper) is the unit of Romanyuk et al. (2022): brdf_acos, then the
// parabola (A(n) psi + B(n)) psi + C with the paper's fitted A(n), B(n) and C. The others are
// selected the way ibex selects its implementations: one parameter, one interface, a named
// generate branch each (model/arch_manifest.def lists the configurations; brdf::arch::all()
// holds their golden models):
//   ArchPaper, ArchCheb, ArchMinimax, ArchSegmented  brdf_horner_core with the family's
//                                  coefficient source (paper fits, eq. 3.5 ROM, minimax ROM,
//                                  segmented select)
//   ArchE2l      brdf_e2l_core, knobs CosWidth, LogBits, ExpBits, Frac
//   ArchFaithful brdf_faithful_core, the same knobs (LogBits: its g table)
//   ArchCorrect  brdf_correct_core, the same knobs (quadratic g and exp2 tables)
//   ArchPow      brdf_pow_core     ArchLyon  brdf_lyon_core     ArchSchlick  brdf_schlick_core
// Bit for bit the architecture's core behind brdf::shell_eval() (model/shell.hpp), which the
// shell here mirrors: the core sees only t and n,
//   n    -> clamped to [NMin, NMax]; flags[0] = n was out of range
//   cos  -> t saturated to 1.0 (2^(CosWidth-2)), unsigned; flags[1] = cos was above 1.0
//   zero =  saturated cos <= 0 (t is then meaningless) or a bubble: out_spec_o = 0.
//
// Latency: LatencyCycles = brdf_pkg::latency_cycles(Arch) (5 for the paper's unit), fully
// pipelined, one result per clock. A transfer accepted in cycle c (in_valid_i && in_ready_o at
// the rising edge ending cycle c) leaves in cycle c + LatencyCycles when out_ready_i is held.
// Flow control: one global enable, en = !out_valid_o || out_ready_i, which is also in_ready_o.
// The whole pipe, valid bits included, advances when en is high and holds while a result
// waits, so nothing is lost, duplicated or reordered and a waiting result stays stable.
// Bubbles inside the pipe are not squeezed out during a stall.
// Combinational paths: in_ready_o from out_ready_i (and out_valid_o, a register). out_valid_o
// and out_flags_o are registers; out_spec_o is the core's result (registered in the core, or
// one rounding adder after its last register) forced to 0 by a register: no input reaches an
// output within the cycle.
// Reset: rst_ni clears every register; the delay lines reset to bubbles, so out_spec_o and
// out_flags_o are 0 whenever out_valid_o is 0, from reset on (a 4-state simulation shows no X
// on the outputs after reset even while the inputs are X).
// Formats: in_cos_i Q1.(CosWidth - 2) two's complement (Q1.14 by default: 1.0 = 16384);
// in_n_i unsigned, legal NMin..NMax; out_spec_o Q1.15 unsigned, 0..32768 (= 1.0); out_flags_o
// bit 0 n out of range, bit 1 cos above 1.0.
// An Arch value brdf_pkg does not define is an elaboration $error (Yosys stops; Verilator warns,
// USERERROR, fatal in the lint; Icarus stops at time 0). Not guaranteed: CosWidth
// other than 16 except for ArchE2l, ArchFaithful and ArchCorrect; knobs without a table in
// brdf_rom_pkg (elaboration fails).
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
  localparam int NWidth        = brdf_pkg::NWidth;
  localparam int FlagWidth     = brdf_pkg::FlagWidth;
  localparam logic [NWidth-1:0]          NMinCode = NWidth'(brdf_pkg::NMin);
  localparam logic [NWidth-1:0]          NMaxCode = NWidth'(brdf_pkg::NMax);
  localparam logic signed [CosWidth-1:0] CosOne   = CosWidth'(2 ** (CosWidth - 2));  // 1.0

  logic [CosWidth-2:0] t;     // saturated cos, Q1.(CosWidth - 2) unsigned, > 0 unless zero
  brdf_pkg::n_t        n;     // clamped n
  brdf_pkg::spec_t     spec;  // the core's result, LatencyCycles after t and n

  // ---- Flow control: one global enable ---------------------------------------------------
  logic en;  // advance every stage of the core and of the delay lines
  assign en         = !out_valid_o || out_ready_i;
  assign in_ready_o = en;

  // ---- Input conditioning (combinational, in front of the core's first stage) -----------------
  logic                       n_low, n_high, cos_high, cos_nonpos;
  logic signed [CosWidth-1:0] cos_sat;   // Q1.(CosWidth - 2), -2..1.0
  logic [FlagWidth-1:0]       flags_in;  // flags of an accepted transfer, 0 in a bubble
  logic                       zero_in;   // output forced to 0: cos <= 0, or a bubble
  logic                       unused_cos_sign;  // cos_sat > 0 whenever t is used

  assign n_low           = in_n_i < NMinCode;
  assign n_high          = in_n_i > NMaxCode;
  assign n               = n_low ? NMinCode : (n_high ? NMaxCode : in_n_i);
  assign cos_high        = $signed(in_cos_i) > CosOne;
  assign cos_sat         = cos_high ? CosOne : $signed(in_cos_i);
  assign cos_nonpos      = cos_sat[CosWidth-1] || (cos_sat == '0);
  assign t               = cos_sat[CosWidth-2:0];
  assign unused_cos_sign = cos_sat[CosWidth-1];

  always_comb begin
    flags_in = '0;
    if (in_valid_i) begin
      flags_in[0] = n_low || n_high;
      flags_in[1] = cos_high;
    end
  end
  assign zero_in = !in_valid_i || cos_nonpos;

  // ---- Side-band delay lines, aligned with the core's stages ---------------------------------
  // Bit (field) k of each line is the transfer in register stage k + 1. A bubble enters with
  // zero = 1 and flags = 0, so it leaves as spec = 0, flags = 0.
  logic [LatencyCycles-1:0]           valid_d, valid_q, zero_d, zero_q;
  logic [LatencyCycles*FlagWidth-1:0] flags_d, flags_q;

  assign valid_d = en ? {valid_q[LatencyCycles-2:0], in_valid_i} : valid_q;
  assign zero_d  = en ? {zero_q[LatencyCycles-2:0], zero_in} : zero_q;
  assign flags_d = en ? {flags_q[(LatencyCycles-1)*FlagWidth-1:0], flags_in} : flags_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
      zero_q  <= '1;  // reset contents are bubbles: forced to 0
      flags_q <= '0;
    end else begin
      valid_q <= valid_d;
      zero_q  <= zero_d;
      flags_q <= flags_d;
    end
  end

  assign out_valid_o = valid_q[LatencyCycles-1];
  assign out_flags_o = flags_q[LatencyCycles*FlagWidth-1 -: FlagWidth];
  assign out_spec_o  = zero_q[LatencyCycles-1] ? '0 : spec;

  // ---- The core: LatencyCycles register stages, every one enabled by en --------------------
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
  end else if (Arch == brdf_pkg::ArchFaithful) begin : gen_faithful
    brdf_faithful_core #(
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
  end else if (Arch == brdf_pkg::ArchCorrect) begin : gen_correct
    brdf_correct_core #(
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
  end else if (Arch == brdf_pkg::ArchSchlick) begin : gen_schlick
    brdf_schlick_core u_core (
      .clk_i(clk_i), .rst_ni(rst_ni), .en_i(en), .t_i(t), .n_i(n), .spec_o(spec)
    );
  end else begin : gen_unknown
`ifdef __ICARUS__
    // Icarus 11 parses no elaboration-time $error: it stops at time 0 instead.
    initial $fatal(1, "brdf_unit: unknown Arch %0d (not one of brdf_pkg::Arch*)", Arch);
`else
    $error("brdf_unit: unknown Arch %0d (not one of brdf_pkg::Arch*)", Arch);
`endif
  end

`ifdef FORMAL
  // ---- Formal properties of the stream contract (read_verilog -formal; `brdfsim formal`) ----
  // Port-level properties P1..P5 plus the invariants that make k-induction go through. They
  // speak only of the shell and the core's enables, so the arithmetic may be cut (every $mul a
  // free value): the tag of P4 is the side band (flags, zero) the shell carries beside the core.
  logic f_past_valid = 1'b0;  // a clock edge has happened since the initial state
  always_ff @(posedge clk_i) f_past_valid <= 1'b1;
  always_comb if (!f_past_valid) assume (!rst_ni);

  // The transfer's side band, computed here from the ports, not by the shell's signals.
  logic [FlagWidth-1:0] f_flags_in;
  logic                 f_zero_in, f_accept, f_deliver;
  assign f_flags_in = {$signed(in_cos_i) > CosOne, (in_n_i < NMinCode) || (in_n_i > NMaxCode)};
  assign f_zero_in  = ($signed(in_cos_i) <= $signed(CosWidth'(0)));
  assign f_accept   = rst_ni && in_valid_i && in_ready_o;
  assign f_deliver  = rst_ni && out_valid_o && out_ready_i;

  // History: the previous cycle's outputs, a stall, and since how long reset is released.
  logic                 f_stall_q = 1'b0, f_rst_q = 1'b1;
  brdf_pkg::spec_t      f_spec_q;
  brdf_pkg::flags_t     f_flags_q;
  logic [7:0]           f_since_rst_q = 8'd0;  // cycles since reset was released, saturating
  // f_run_q[k]: a transfer accepted k + 1 cycles ago with out_ready_i high in every cycle since.
  logic [LatencyCycles-1:0] f_run_q = '0;
  always_ff @(posedge clk_i) begin
    f_stall_q     <= rst_ni && out_valid_o && !out_ready_i;
    f_rst_q       <= !rst_ni;
    f_spec_q      <= out_spec_o;
    f_flags_q     <= out_flags_o;
    f_since_rst_q <= !rst_ni ? 8'd0 : (f_since_rst_q == 8'hff ? 8'hff : f_since_rst_q + 8'd1);
    f_run_q       <= !rst_ni ? '0 : {f_run_q[LatencyCycles-2:0] & {(LatencyCycles-1){out_ready_i}},
                                     f_accept};
  end

  // P4's tracked transfer: the solver picks it (f_track_i high at its acceptance), one per trace.
  (* anyseq *) logic f_track_i;
  logic                 f_pend_q = 1'b0, f_done_q = 1'b0, f_tag_zero_q;
  logic [FlagWidth-1:0] f_tag_flags_q;
  logic [7:0]           f_pos_q;    // the register stage (index of valid_q) that holds it
  logic [7:0]           f_ahead_q;  // transfers that must leave before it
  logic [7:0]           f_in_pipe, f_in_front;
  logic                 f_mine;        // this delivery is the tracked transfer
  logic                 f_bad_bubble;  // a bubble in the pipe with flags or without zero
  logic                 f_at_valid, f_at_zero;  // the stage f_pos_q holds: its side band
  logic [FlagWidth-1:0] f_at_flags;
  always_comb begin
    f_in_pipe    = '0;
    f_in_front   = '0;
    f_bad_bubble = 1'b0;
    f_at_valid   = 1'b0;
    f_at_zero    = 1'b0;
    f_at_flags   = '0;
    for (int k = 0; k < LatencyCycles; k++) begin
      if (8'(k) == f_pos_q) begin
        f_at_valid = valid_q[k];
        f_at_zero  = zero_q[k];
        f_at_flags = flags_q[k*FlagWidth +: FlagWidth];
      end
      f_in_pipe = f_in_pipe + 8'(valid_q[k]);
      if (8'(k) > f_pos_q) f_in_front = f_in_front + 8'(valid_q[k]);
      if (!valid_q[k] && (!zero_q[k] || flags_q[k*FlagWidth +: FlagWidth] != '0)) begin
        f_bad_bubble = 1'b1;
      end
    end
  end
  assign f_mine = f_pend_q && f_deliver && (f_ahead_q == 8'd0);
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      f_pend_q <= 1'b0;  // a reset drops whatever is in flight, by design
    end else if (f_accept && f_track_i && !f_pend_q && !f_done_q) begin
      f_pend_q      <= 1'b1;
      f_pos_q       <= 8'd0;
      f_tag_flags_q <= f_flags_in;
      f_tag_zero_q  <= f_zero_in;
      f_ahead_q     <= f_in_pipe - 8'(f_deliver);
    end else if (f_pend_q) begin
      if (f_mine) begin
        f_pend_q <= 1'b0;
        f_done_q <= 1'b1;
      end else begin
        if (en) f_pos_q <= f_pos_q + 8'd1;
        if (f_deliver) f_ahead_q <= f_ahead_q - 8'd1;
      end
    end
  end

  always_comb begin
    // P2: in_ready_o is the global enable.
    p2_ready: assert (in_ready_o == (!out_valid_o || out_ready_i));
    // P5: during reset, and whenever no result is offered, the outputs are 0; no result before
    // an input can have crossed the pipe.
    if (!rst_ni) p5_reset: assert (!out_valid_o);
    if (!out_valid_o) p5_idle_zero: assert (out_spec_o == '0 && out_flags_o == '0);
    if (f_past_valid && f_since_rst_q < 8'(LatencyCycles)) p5_after_reset: assert (!out_valid_o);
    if (f_past_valid && rst_ni) begin
      // P1: a waiting result stays, unchanged, until it is taken.
      if (f_stall_q) p1_stable: assert (out_valid_o && out_spec_o == f_spec_q && out_flags_o == f_flags_q);
      // P3: with out_ready_i held, an accepted transfer leaves exactly LatencyCycles later.
      if (f_run_q[LatencyCycles-1]) p3_latency: assert (out_valid_o);
    end
    // P4: the tracked transfer leaves once, after all those before it, with its own tag.
    if (f_mine) begin
      p4_in_order: assert (f_pos_q == 8'(LatencyCycles - 1));
      p4_tag: assert (out_flags_o == f_tag_flags_q);
      if (f_tag_zero_q) p4_tag_zero: assert (out_spec_o == '0);
    end
    // Invariants tying the tracker to the pipe (k-induction needs them; each is true anyway).
    if (f_pend_q && rst_ni) begin  // a reset clears the pipe at once, the tracker at the edge
      p4_no_loss: assert (f_pos_q < 8'(LatencyCycles));
      inv_valid: assert (f_at_valid && f_at_zero == f_tag_zero_q);
      inv_flags: assert (f_at_flags == f_tag_flags_q);
      inv_ahead: assert (f_ahead_q == f_in_front);
    end
    inv_bubble: assert (!f_bad_bubble);
    // Covers: every trigger is reachable.
    c1_stall: cover (f_past_valid && rst_ni && f_stall_q);
    c3_latency: cover (f_past_valid && rst_ni && f_run_q[LatencyCycles-1] && out_flags_o != '0);
    c4_full_pipe: cover (f_mine && f_ahead_q == 8'd0 && f_in_pipe == 8'(LatencyCycles));
    c5_reset: cover (f_past_valid && f_rst_q && rst_ni);
  end
`endif
endmodule
