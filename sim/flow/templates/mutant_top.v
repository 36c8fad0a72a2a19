// Written by brdfsim mutate (sim/flow/mutate.cpp): see write_wrapper().
module brdf_mutant_top(input clk_i, input rst_ni, input in_valid_i, output in_ready_o,
  input [@COS_MSB@:0] in_cos_i, input [@N_MSB@:0] in_n_i, output out_valid_o,
  input out_ready_i, output [@SPEC_MSB@:0] out_spec_o, output [@FLAGS_MSB@:0] out_flags_o, input [@SEL_MSB@:0] mutsel);
  reg in_valid_q, out_ready_q;
  reg [@COS_MSB@:0] in_cos_q;
  reg [@N_MSB@:0] in_n_q;
  reg [@SEL_MSB@:0] mutsel_q;
  always @(negedge clk_i) begin
    in_valid_q <= in_valid_i; out_ready_q <= out_ready_i;
    in_cos_q <= in_cos_i; in_n_q <= in_n_i; mutsel_q <= mutsel;
  end
  brdf_unit u_unit(.clk_i(clk_i), .rst_ni(rst_ni), .in_valid_i(in_valid_q), .in_ready_o(in_ready_o),
    .in_cos_i(in_cos_q), .in_n_i(in_n_q), .out_valid_o(out_valid_o), .out_ready_i(out_ready_q),
    .out_spec_o(out_spec_o), .out_flags_o(out_flags_o), .mutsel(mutsel_q));
endmodule
