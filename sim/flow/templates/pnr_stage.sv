  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      in_q  <= '0;
      out_q <= '0;
    end else begin
      in_q  <= in_d;
      out_q <= out_d;
    end
  end

  @TOP@ @PARAMS@u_unit (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .in_valid_i (in_q[InBits-1]),
    .in_ready_o (u_in_ready),
    .in_cos_i   (in_q[@COS_HI@:@COS_LO@]),
    .in_n_i     (in_q[@N_MSB@:0]),
    .out_valid_o(u_out_valid),
    .out_ready_i(in_q[InBits-2]),
    .out_spec_o (u_spec),
    .out_flags_o(u_flags)
  );
endmodule
