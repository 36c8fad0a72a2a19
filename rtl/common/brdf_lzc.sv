// brdf_lzc: the position of the leading one of a word; the one leading-one detector of every
// front end that normalises (brdf_acos for u = 1 - cos, brdf_e2l_core for t, brdf_faithful_core
// for t - 1), as PULP's cc_lzc serves its users.
//
// pos_o = the index of the highest set bit of in_i; 0 when in_i is 0, which the callers treat
// apart (a zero word has no leading one to normalise by).
// Latency: combinational (0 cycles), no state.
// Formats: in_i unsigned, any; pos_o unsigned, 0..Width-1.
// Not guaranteed: a separate zero flag (compare the input with 0 where it is needed).
module brdf_lzc #(
  parameter int Width    = 16,              /// input bits, >= 2
  parameter int PosWidth = $clog2(Width)    /// bits of the position
) (
  input  logic [Width-1:0]    in_i,  /// word to scan
  output logic [PosWidth-1:0] pos_o  /// index of its highest set bit, 0 for a zero word
);
  always_comb begin
    pos_o = '0;
    for (int i = 0; i < Width; i++) begin
      if (in_i[i]) pos_o = PosWidth'(i);  // the highest set bit is written last
    end
  end
endmodule
